"""Figs. 5-10 of the paper, redrawn from the runs (for ``divesim compare``)."""
from __future__ import annotations

import io
import math

import numpy as np

from ..auv import metrics as M
from .scenarios import CONTROLLERS

# ---------------------------------------------------------------- figures
DEG = 180.0 / math.pi
STYLE = {"fsmc": dict(color="tab:orange", lw=1.2), "anfsmc": dict(color="tab:blue", lw=1.2)}
LABEL = dict(CONTROLLERS)


def _png(fig) -> bytes:
    import matplotlib.pyplot as plt
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=72)
    plt.close(fig)
    # a 64-colour palette keeps the committed figures small (about a third)
    from PIL import Image
    small = io.BytesIO()
    Image.open(io.BytesIO(buf.getvalue())).convert("RGB").quantize(64).save(
        small, format="png", optimize=True)
    return small.getvalue()


def _axes(rows, cols, title, height=1.9, width=8.0):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(rows, cols, figsize=(width, height * rows + 0.7),
                             sharex="col", squeeze=False)
    fig.suptitle(title, fontsize=10)
    for ax in axes.flat:
        ax.grid(True, alpha=0.3)
        ax.tick_params(labelsize=8)
    return fig, axes


def _time_panels(axes_col, runs: dict, panels, ref=True):
    """``panels``: (title, signal, scale); ``runs``: ctrl -> Result."""
    for ax, (title, name, scale) in zip(axes_col, panels):
        first = None
        for ctrl, res in runs.items():
            first = first or res
            if name in SHARED:  # the same for both controllers: drawn once
                ax.plot(res.t, scale * np.asarray(res[name]), color="k", lw=0.9, label=name)
                break
            if name == "error":
                y = M.tracking_error(res["ref.y"], res["plant.z"])
            else:
                y = scale * np.asarray(res[name])
            ax.plot(res.t, y, label=LABEL[ctrl], **STYLE[ctrl])
        if ref and name == "plant.z" and first is not None:
            ax.plot(first.t, first["ref.y"], "k--", lw=0.9, label="z_d")
        if name == "plant.z":
            ax.invert_yaxis()  # depth positive down, drawn downwards
        ax.set_title(title, fontsize=9)
        ax.legend(fontsize=7, loc="best")
    axes_col[-1].set_xlabel("t [s]", fontsize=8)


SHARED = ("dq.y",)  # signals that do not depend on the controller
SETPOINT_PANELS = (("depth z (m, down)", "plant.z", 1.0), ("pitch θ (deg)", "plant.theta", DEG),
                   ("pitch rate q (deg/s)", "plant.q", DEG),
                   ("stern plane δ (deg)", "stern.y", DEG))
TRACK_PANELS = (("depth z (m, down)", "plant.z", 1.0), ("error e = z_d - z (m)", "error", 1.0),
                ("stern plane δ (deg)", "stern.y", DEG))


def figures(runs: dict) -> dict[str, bytes]:
    """PNG analogues of Figs. 5-10 from ``runs[(key, ctrl)] = Result``; a figure
    whose scenarios were not run is skipped."""
    def have(*keys):
        return all((k, c) in runs for k in keys for c, _ in CONTROLLERS)

    def pair(key):
        return {c: runs[(key, c)] for c, _ in CONTROLLERS}

    out = {}
    if have("dive_2m", "dive_5m"):
        fig, ax = _axes(4, 2, "Fig. 5 analogue: set-point dives, 2 m and 5 m")
        _time_panels(ax[:, 0], pair("dive_2m"), SETPOINT_PANELS)
        _time_panels(ax[:, 1], pair("dive_5m"), SETPOINT_PANELS)
        out["fig5_setpoint.png"] = _png(fig)
    if have("sine_paper", "sine_slow"):
        fig, ax = _axes(3, 2, "Fig. 6 analogue: sinusoid tracking. Left: 2 sin(πt) as printed "
                        "(infeasible, needs 6.3 m/s); right: 2 sin(0.1πt)")
        _time_panels(ax[:, 0], pair("sine_paper"), TRACK_PANELS)
        _time_panels(ax[:, 1], pair("sine_slow"), TRACK_PANELS)
        out["fig6_sine.png"] = _png(fig)
    if have("sine_disturbed"):
        fig, ax = _axes(4, 1, "Fig. 7 analogue: 2 sin(0.1πt) with d_q = 0.5 sin(πt) N·m and "
                        "±20 % parameter variation")
        _time_panels(ax[:, 0], pair("sine_disturbed"),
                     TRACK_PANELS + (("disturbance d_q (N·m)", "dq.y", 1.0),))
        out["fig7_disturbed.png"] = _png(fig)
    if have("dive_5m"):
        fig, ax = _axes(1, 3, "Fig. 8 analogue: phase portraits of the 5 m dive", 3.0, 10.0)
        for c, res in pair("dive_5m").items():
            e = M.tracking_error(res["ref.y"], res["plant.z"])
            edot = -np.asarray(res["plant.zdot"])  # z_d constant after t = 0
            S = np.asarray(res["ctrl.S"])
            Sdot = np.gradient(S, res.t)
            ax[0, 0].plot(e, edot, label=LABEL[c], **STYLE[c])
            ax[0, 1].plot(S[1:], Sdot[1:], label=LABEL[c], **STYLE[c])
            ax[0, 2].plot(DEG * res["plant.theta"], DEG * res["plant.q"], label=LABEL[c],
                          **STYLE[c])
        for a, (xl, yl) in zip(ax[0], (("e (m)", "de/dt (m/s)"), ("S", "dS/dt (1/s)"),
                                       ("θ (deg)", "q (deg/s)"))):
            a.set_xlabel(xl, fontsize=8)
            a.set_ylabel(yl, fontsize=8)
            a.plot([0], [0], "k+", ms=8)
            a.legend(fontsize=7)
        out["fig8_phase.png"] = _png(fig)
    if have("staircase"):
        fig, ax = _axes(2, 1, "Fig. 9 analogue: set-point variation 2, 5, 3, 6 m")
        _time_panels(ax[:, 0], pair("staircase"), (SETPOINT_PANELS[0], SETPOINT_PANELS[3]))
        out["fig9_staircase.png"] = _png(fig)
    if have("dive_5m_noise"):
        fig, ax = _axes(3, 1, "Fig. 10 analogue: 5 m dive, sampled Gaussian depth noise "
                        "(std 0.1 m, every 0.1 s)")
        runs_n = pair("dive_5m_noise")
        _time_panels(ax[:, 0], runs_n, (SETPOINT_PANELS[0], SETPOINT_PANELS[3]))
        res = runs_n["anfsmc"]
        ax[2, 0].plot(res.t, res["zmeas.y"], color="0.6", lw=0.8, label="measured (fed back)")
        ax[2, 0].plot(res.t, res["plant.z"], color="tab:blue", lw=1.2, label="true z (ANFSMC)")
        ax[2, 0].invert_yaxis()
        ax[2, 0].set_title("measured against true depth (m)", fontsize=9)
        ax[2, 0].legend(fontsize=7)
        ax[2, 0].set_xlabel("t [s]", fontsize=8)
        out["fig10_noise.png"] = _png(fig)
    return out


