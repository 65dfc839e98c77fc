"""Plots of logged signals as PNG bytes: one subplot per panel of signals.

A panel is a dict as in a diagram's ``outputs.plot``: ``signals`` (names, or
``{signal: NAME, label: TEXT}``), and optionally ``title``, ``ylabel``,
``scale`` (a factor applied to every signal), ``invert`` (the y axis grows
downwards, e.g. a depth) and ``limits`` (``[lo, hi]`` in the plotted units,
drawn as dashed lines, e.g. an actuator's range).

Every text handed to matplotlib goes through :func:`plain` first: a ``$``
in a name or a title would otherwise start mathtext, and an unbalanced or
malformed one makes matplotlib fail when the figure is drawn.
"""
from __future__ import annotations

import io

__all__ = ["plain", "pyplot", "panel_signals", "default_panels", "draw_panel", "figure_png"]


def plain(text) -> str:
    r"""``text`` escaped so that matplotlib shows it as typed, never as mathtext.

    Examples
    --------
    >>> print(plain("p$x^$"))
    p\$x^\$
    """
    return str(text).replace("$", r"\$")


def pyplot():
    """``matplotlib.pyplot`` on the Agg backend (files only, never a window), imported
    on first use: it costs about half a second, and most runs draw nothing."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def panel_signals(panel: dict) -> list[tuple[str, str]]:
    """``(name, label)`` of every signal of a panel; the label defaults to the name."""
    out = []
    for item in panel["signals"]:
        if isinstance(item, dict):
            out.append((item["signal"], item.get("label", item["signal"])))
        else:
            out.append((item, item))
    return out


def default_panels(names: list[str], limit: int = 6) -> list[dict]:
    """One panel per signal (at most ``limit``) when the diagram names none."""
    return [{"title": n, "signals": [n]} for n in names[:limit]]


def draw_panel(ax, t, signals: dict, panel: dict) -> None:
    """Draw one panel into a matplotlib axes."""
    scale = panel.get("scale", 1.0)
    for name, label in panel_signals(panel):
        values = signals[name]
        if values.ndim == 2:  # a batch: mean and a band of one sigma
            mean, std = values.mean(axis=0), values.std(axis=0)
            ax.plot(t, scale * mean, label=plain(f"{label} (mean)"))
            ax.fill_between(t, scale * (mean - std), scale * (mean + std), alpha=0.3)
        else:
            ax.plot(t, scale * values, label=plain(label))
    for i, bound in enumerate(panel.get("limits") or []):
        ax.axhline(bound, color="0.35", linestyle="--", linewidth=1,
                   label="limits" if i == 0 else None)
    if panel.get("invert"):
        ax.invert_yaxis()
    ax.set_title(plain(panel.get("title", "")), fontsize=10)
    ax.set_ylabel(plain(panel.get("ylabel", "")))
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8, loc="best")


def figure_png(t, signals: dict, panels: list[dict], title: str = "") -> bytes:
    """Render ``panels`` to PNG bytes, one subplot each, sharing the time axis."""
    plt = pyplot()
    fig, axes = plt.subplots(len(panels), 1, figsize=(8, 2.2 * len(panels) + 0.6),
                             sharex=True, squeeze=False)
    for ax, panel in zip(axes[:, 0], panels):
        draw_panel(ax, t, signals, panel)
    axes[-1, 0].set_xlabel("t [s]")
    if title:
        fig.suptitle(plain(title))
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    plt.close(fig)
    return buf.getvalue()
