"""Process utilities: interrupts and signals, optional dependencies, timing phases, the GC pause, the user cache."""
