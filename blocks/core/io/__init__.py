"""Result I/O: result files, the atomic result folder, plots."""
