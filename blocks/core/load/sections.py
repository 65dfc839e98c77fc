"""The top-level sections of a diagram that belong to the layers above the core.

A library or application adds its section here, the way checks are added to
:data:`~blocks.core.analysis.check_table.CHECKS`: ``SECTIONS["sweep"] =
{"type": "object"}`` (``blocks.batch``). The loader's schema then accepts the
section (checked against that JSON schema), and
:attr:`DiagramFile.sections <blocks.core.load.loader.DiagramFile>` keeps its raw
data for the layer to read and check.
"""
from __future__ import annotations

__all__ = ["SECTIONS"]

#: section name -> the JSON schema of its value
SECTIONS: dict[str, dict] = {}
