"""Plots of a linearisation: Bode of a loop gain with its margins, and a step response."""
from __future__ import annotations

import io

import numpy as np

from ..core.io.plot import plain


def _png(fig) -> bytes:
    import matplotlib.pyplot as plt
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=100)
    plt.close(fig)
    return buf.getvalue()


def _frequencies(sys_) -> np.ndarray:
    poles = np.abs(np.concatenate([sys_.poles(), np.atleast_1d(sys_.zeros())]))
    poles = poles[poles > 1e-9]
    lo = 0.1 * poles.min() if poles.size else 1e-2
    hi = 10 * poles.max() if poles.size else 1e2
    return np.logspace(np.log10(min(lo, 1e-2)), np.log10(max(hi, 1e1)), 800)


def bode_png(sys_, title: str, channel: str, margins: dict | None = None) -> bytes:
    """A Bode plot of a SISO system; with ``margins`` (as :func:`blocks.core.analysis.stability.margins`)
    the gain and phase margins are drawn at their crossover frequencies."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    w = _frequencies(sys_)
    resp = np.asarray(sys_(1j * w)).reshape(-1)
    mag = 20 * np.log10(np.maximum(np.abs(resp), 1e-300))
    phase = np.degrees(np.unwrap(np.angle(resp)))
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(7.5, 6), sharex=True)
    ax1.semilogx(w, mag, label=plain(channel))
    ax2.semilogx(w, phase, label=plain(channel))
    ax1.set_ylabel("gain [dB]")
    ax2.set_ylabel("phase [deg]")
    ax2.set_xlabel("frequency ω [rad/s]")
    if margins:
        ax1.axhline(0.0, color="0.4", linestyle=":", linewidth=1)
        shift = 360.0 * np.round((phase[0] + 180.0) / 360.0)  # phase branch near -180
        ax2.axhline(-180.0 + shift, color="0.4", linestyle=":", linewidth=1)
        wgc, pm = margins.get("gain_crossover"), margins.get("phase_margin_deg")
        if wgc and np.isfinite(wgc) and np.isfinite(pm):
            p_at = float(np.interp(np.log(wgc), np.log(w), phase))
            ax2.vlines(wgc, -180.0 + shift, p_at, color="C2", linewidth=2,
                       label=f"phase margin {pm:.3g} deg at {wgc:.3g} rad/s")
            ax1.axvline(wgc, color="C2", linestyle="--", linewidth=1)
        wpc, gm = margins.get("phase_crossover"), margins.get("gain_margin_db")
        if wpc and np.isfinite(wpc) and np.isfinite(gm):
            m_at = float(np.interp(np.log(wpc), np.log(w), mag))
            ax1.vlines(wpc, m_at, 0.0, color="C3", linewidth=2,
                       label=f"gain margin {gm:.3g} dB at {wpc:.3g} rad/s")
            ax2.axvline(wpc, color="C3", linestyle="--", linewidth=1)
        elif not np.isfinite(margins.get("gain_margin_db", np.inf)):
            ax1.plot([], [], " ", label="gain margin inf (no -180 deg crossing)")
    for ax in (ax1, ax2):
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    fig.suptitle(plain(title), fontsize=11)
    fig.tight_layout()
    return _png(fig)


def step_png(sys_, title: str, ylabel: str) -> bytes:
    """The unit step response of a SISO system, over about five of its slowest time
    constants (20 s if it has no stable pole)."""
    import control
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    stable = [p for p in sys_.poles() if p.real < -1e-9]
    horizon = min(1e3, 5.0 / min(-p.real for p in stable)) if stable else 20.0
    if any(p.real > 1e-9 for p in sys_.poles()):
        horizon = min(horizon, 10.0)
    t = np.linspace(0.0, horizon, 1000)
    t, y = control.step_response(sys_, T=t)
    fig, ax = plt.subplots(figsize=(7.5, 3.8))
    ax.plot(t, np.asarray(y).reshape(-1))
    ax.set_xlabel("t [s]")
    ax.set_ylabel(plain(ylabel))
    ax.set_title(plain(title), fontsize=11)
    ax.grid(True, alpha=0.3)
    fig.tight_layout()
    return _png(fig)
