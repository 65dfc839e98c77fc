"""YAML loading: the diagram file, subsystems, user blocks.

:mod:`.loader` (``load``) is the entry point; below it :mod:`.yaml_source`
(YAML text as data with locations), :mod:`.schema`, :mod:`.overrides`
(``--set``), :mod:`.subsystems` (embedding and flattening, building the
blocks), :mod:`.user_blocks` (``imports:`` and entry points) and :mod:`.trust`
(whose ``imports:`` may run).
"""
