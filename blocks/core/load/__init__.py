"""YAML loading: the diagram file, subsystems, user blocks."""
