"""Optional dependencies: import them, or say which pip extra brings them."""
from __future__ import annotations

import importlib

from ..errors import UserError

__all__ = ["require"]


def require(module: str, extra: str | None, purpose: str):
    """Import ``module``, or raise a :class:`UserError` with the pip command.

    Parameters
    ----------
    module : str
        The module to import, e.g. ``"dask.distributed"``.
    extra : str or None
        The divesim extra that installs it, e.g. ``"cluster"``; None for a
        base dependency (the install is broken: the hint names the package).
    purpose : str
        What needs it, for the message, e.g. ``"--scheduler local"``.
    """
    try:
        return importlib.import_module(module)
    except ImportError:
        package = module.split('.')[0]
        if extra is None:
            raise UserError(f"{purpose} needs '{package}', a dependency of divesim that is "
                            f"not installed: pip install {package}") from None
        raise UserError(f"{purpose} needs the optional package '{package}', "
                        f"which is not installed: pip install 'divesim[{extra}]'") from None
