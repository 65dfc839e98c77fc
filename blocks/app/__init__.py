"""The application layer: commands and reports built on the libraries.

Nothing below (``blocks.core``, ``blocks.std``, ``blocks.auv``, ``blocks.batch``)
imports from here. Each module registers its commands with
:func:`blocks.cli.command`; :data:`blocks.cli.COMMAND_MODULES` lists them.
"""
