"""The model: blocks, diagrams, ops, the block expression language, parameter arithmetic and named parameters."""
