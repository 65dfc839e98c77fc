"""Linear analysis: trim, linearisation, loops, stability, the check and metric tables."""
