"""Code generation: the Python and C loops, their passes and the tracer."""
