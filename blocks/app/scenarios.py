"""The paper's scenarios: pairs of shipped diagrams, running and measuring one.


The scenarios are pairs of shipped diagrams, ``diagrams/fsmc_KEY.yaml`` and
``diagrams/anfsmc_KEY.yaml``, which differ only in their ``ctrl`` block, so
every number of the table can be re-run alone with ``divesim run``. The
signals used are the ones every scenario diagram names alike: ``ref.y``
(z_d), ``plant.z``, ``plant.theta``, ``plant.q``, ``plant.zdot``,
``stern.y`` (the stern-plane angle after the +-25 deg limit) and ``ctrl.*``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..core.errors import UserError
from ..auv import metrics as M


#: The shipped diagrams, next to the package.
DIAGRAMS = Path(__file__).resolve().parents[2] / "diagrams"
#: (file prefix, label) in table order.
CONTROLLERS = (("fsmc", "FSMC"), ("anfsmc", "ANFSMC"))
#: ANFSMC outputs that adapt or learn; they must stay finite and in their boxes.
ADAPTIVE = ("ctrl.K_p", "ctrl.K_i", "ctrl.K_d", "ctrl.alpha", "ctrl.u_eq")
QUICK_DT = 0.01  # s: the controllers' sample period (see docs/reproduction.md)


@dataclass(frozen=True)
class Scenario:
    """One row pair of the table: the diagrams ``{fsmc,anfsmc}_KEY.yaml``.

    ``kind`` is ``step`` (one set point from rest: overshoot, settling time
    and the physical bounds apply), ``staircase`` (piecewise-constant set
    points: overshoot and settling time are the worst over the steps) or
    ``tracking`` (a moving reference: only the integrals apply). ``paper``
    maps a controller prefix to the paper's Table 2 (ISE, IAE).
    """
    key: str
    title: str
    kind: str
    figure: str
    height: float | None = None
    paper: dict = field(default_factory=dict)


SCENARIOS = (
    Scenario("dive_2m", "2 m set point", "step", "5", 2.0,
             {"fsmc": (0.5243, 3.248), "anfsmc": (0.3425, 1.541)}),
    Scenario("dive_5m", "5 m set point", "step", "5", 5.0,
             {"fsmc": (0.4123, 2.832), "anfsmc": (0.2513, 1.216)}),
    Scenario("sine_paper", "z_d = 2 sin(pi t) as printed (infeasible)", "tracking", "6"),
    Scenario("sine_slow", "z_d = 2 sin(0.1 pi t)", "tracking", "6"),
    Scenario("sine_disturbed", "2 sin(0.1 pi t), d_q = 0.5 sin(pi t), +-20 % parameters",
             "tracking", "7"),
    Scenario("staircase", "set points 2, 5, 3, 6 m every 20 s", "staircase", "9"),
    Scenario("dive_5m_noise", "5 m set point, depth noise 0.1 m every 0.1 s", "step", "10",
             5.0, {"fsmc": (3.878, 5.875), "anfsmc": (1.985, 3.752)}),
)
BY_KEY = {s.key: s for s in SCENARIOS}

COLUMNS = ("scenario", "controller", "diagram", "ISE", "IAE", "ITAE", "overshoot_pct",
           "settling_2pct_s", "max_abs_delta_deg", "energy_delta2_rad2s", "tv_delta_rad",
           "paper_ISE", "paper_IAE", "ISE_lower_bound", "IAE_lower_bound",
           "ISE_optimum", "IAE_optimum", "ISE_ratio", "IAE_ratio")
ADAPTIVE_COLUMNS = ("scenario",) + tuple(f"{n.split('.')[1]}_{m}" for n in ADAPTIVE
                                          for m in ("min", "max")) + ("all_finite",)


# ---------------------------------------------------------------- running
def diagram_path(key: str, ctrl: str, diagrams: Path = DIAGRAMS) -> Path:
    return Path(diagrams) / f"{ctrl}_{key}.yaml"


def load_scenario(key: str, ctrl: str, diagrams: Path = DIAGRAMS, dt: float | None = None,
                  overrides: list[str] | None = None):
    """Load one scenario diagram; log at the controller's sample period.

    ``dt`` (optional) replaces the diagram's step. Logging every controller
    sample keeps the total variation of the stern plane exact (it changes
    only at those samples) whatever the step.
    """
    import blocks  # noqa: F401  (registers the block types)
    from ..core.load.loader import load
    path = diagram_path(key, ctrl, diagrams)
    if not path.is_file():
        raise UserError(f"scenario '{key}': no diagram {path}")
    ov = list(overrides or [])
    if dt is not None:
        ov.append(f"simulation.dt={dt!r}")
    df = load(path, ov)
    if "ctrl" not in df.diagram.blocks or "plant" not in df.diagram.blocks:
        raise UserError(f"{path}: a scenario diagram needs blocks named 'ctrl' and 'plant'")
    step = df.simulation["dt"]
    every = max(1, round(float(df.diagram.blocks["ctrl"].period) / step))
    if every != df.simulation["log_every"]:
        df = load(path, ov + [f"simulation.log_every={every}"])
    return df


def run_scenario(key: str, ctrl: str, diagrams: Path = DIAGRAMS, dt: float | None = None,
                 overrides: list[str] | None = None):
    """``(DiagramFile, Result)`` of one scenario diagram."""
    from .runner import simulator_for
    df = load_scenario(key, ctrl, diagrams, dt, overrides)
    result = simulator_for(df).run(seed=int(df.simulation["seed"]))
    return df, result


def scenario_metrics(scn: Scenario, df, result) -> dict:
    """The table's measures of one run.

    None where a measure does not apply (overshoot and settling time of a
    tracking run, bounds without a step from rest); a settling time is NaN
    if the run has not settled by its end.
    """
    t = result.t
    z_d, z, delta = result["ref.y"], result["plant.z"], result["stern.y"]
    e = M.tracking_error(z_d, z)
    row = {"ISE": M.ise(t, e), "IAE": M.iae(t, e), "ITAE": M.itae(t, e),
           "overshoot_pct": None, "settling_2pct_s": None,
           "max_abs_delta_deg": math.degrees(M.max_abs(t, delta)),
           "energy_delta2_rad2s": M.control_energy(t, delta),
           "tv_delta_rad": M.total_variation(t, delta),
           "paper_ISE": None, "paper_IAE": None,
           "ISE_lower_bound": None, "IAE_lower_bound": None}
    if scn.kind == "step":
        row["overshoot_pct"] = M.overshoot(t, z, scn.height, z[0])
        row["settling_2pct_s"] = M.settling_time(t, z, scn.height, z[0])
        bounds = M.step_bounds(scn.height, float(df.diagram.blocks["plant"].u0))
        row["ISE_lower_bound"], row["IAE_lower_bound"] = bounds["ISE"], bounds["IAE"]
    elif scn.kind == "staircase":
        over, settle = [], []
        for a, b in M.segments(t, z_d):
            over.append(M.overshoot(t[a:b], z[a:b], z_d[a], z[a]))
            settle.append(M.settling_time(t[a:b], z[a:b], z_d[a], z[a]))
        over = [v for v in over if not math.isnan(v)]
        row["overshoot_pct"] = max(over) if over else None
        row["settling_2pct_s"] = math.nan if any(map(math.isnan, settle)) else max(settle)
    return row


def adaptive_ranges(result) -> dict:
    """Min and max of each adaptive ANFSMC output, and whether all are finite."""
    out, finite = {}, True
    for name in ADAPTIVE:
        v = np.asarray(result[name], dtype=float)
        finite &= bool(np.all(np.isfinite(v)))
        short = name.split(".")[1]
        out[f"{short}_min"], out[f"{short}_max"] = float(np.min(v)), float(np.max(v))
    out["all_finite"] = finite
    return out


