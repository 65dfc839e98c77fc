"""The simulator: the fixed-step run, the C runtime, the log buffers."""
