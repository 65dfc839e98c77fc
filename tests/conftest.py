"""Shared helpers for the divesim tests (kept small on purpose)."""
from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
# Test the tree these tests live in, whatever the editable install points at.
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

# Runs in the suite do not share the user's check and fuzzy caches (a report
# cached by one test would change another's output); tests of the caches turn
# them on in a folder of their own.
os.environ["DIVESIM_CACHE"] = "off"

import blocks  # noqa: E402,F401  (registers every block type)


@pytest.fixture
def repo() -> Path:
    return REPO


@pytest.fixture
def cli(capsys):
    """Run ``blocks.cli.main(argv)``; return (exit code, stdout, stderr)."""
    from blocks.cli import main

    def run(*argv):
        try:
            code = main([str(a) for a in argv])
        except SystemExit as exc:  # argparse exits on a bad option
            code = exc.code
        out, err = capsys.readouterr()
        return code, out, err
    return run
