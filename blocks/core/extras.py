"""Optional dependencies: import them, or say which pip extra brings them."""
from __future__ import annotations

import importlib

from .errors import UserError


def require(module: str, extra: str, purpose: str):
    """Import ``module``, or raise a :class:`UserError` with the pip command.

    Parameters
    ----------
    module : str
        The module to import, e.g. ``"dask.distributed"``.
    extra : str
        The divesim extra that installs it, e.g. ``"cluster"``.
    purpose : str
        What needs it, for the message, e.g. ``"--scheduler local"``.
    """
    try:
        return importlib.import_module(module)
    except ImportError:
        raise UserError(f"{purpose} needs the optional package '{module.split('.')[0]}', "
                        f"which is not installed: pip install 'divesim[{extra}]'") from None
