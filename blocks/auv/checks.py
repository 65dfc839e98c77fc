"""Gain sanity checks for AUV diagrams, run by ``divesim check`` and before ``run``.

* sliding surface: the linearised dynamics on S = 0 (the zeros from the stern
  plane to S, computed by python-control) must be stable;
* control direction: the sign of B0 = dS'/d delta against the controller's;
* whole loop: the frozen-gain closed loop at trim is stable, with margins at
  the stern-plane input;
* reference feasibility: a reference's largest rate against |z'| <= u0;
* actuator authority: the steady pitch rate reachable at the stern-plane limit.
"""
from __future__ import annotations

import numpy as np

from ..core.errors import UserError
from ..core.runner import CHECKS
from .plant import AUVPlant


def _plants(df):
    return [b for b in df.diagram.blocks.values() if isinstance(b, AUVPlant)]


def _driver_of(df, block_name: str, port: str):
    """The block whose output is wired to ``block_name.port``."""
    for w in df.diagram.wires:
        if w.dst == (block_name, port):
            return df.diagram.blocks[w.src[0]]
    return None


def sliding_zeros(plant: AUVPlant, c_z: float, c_theta: float, c_q: float) -> np.ndarray:
    """Poles of the sliding dynamics on S = c_z (z - z_d) + c_theta theta + c_q q = 0."""
    import control  # python-control is slow to import: only checks pay for it

    from ..core import linearize as lin
    ss = lin.linearize_block(plant, x=(0.0, 0.0, 0.0), u=(0.0, 0.0))
    siso = control.ss(ss.A, ss.B[:, :1], np.array([[c_z, c_theta, c_q]]), 0.0)
    return np.atleast_1d(control.zeros(siso))


def check_sliding(df, report) -> None:
    out = report.warnings
    plants = _plants(df)
    for blk in df.diagram.blocks.values():
        surface = getattr(blk, "sliding_surface", None)
        if surface is None or not plants:
            continue
        s = surface()
        plant = plants[0]
        zeros = sliding_zeros(plant, s["c_z"], s["c_theta"], s["c_q"])
        fix = ("set its parameter surface: stable" if "surface" in blk.params else
               "flip the sign of the depth term (z_d - z) or of the attitude terms")
        if np.any(zeros.real > 1e-9):
            out.append(
                f"block '{blk.name}': the sliding dynamics on S = 0 are UNSTABLE "
                f"(poles {', '.join(f'{z:.4g}' for z in zeros)}); with S = "
                f"{s['c_z']:g}(z - z_d) + {s['c_theta']:g} theta + {s['c_q']:g} q and "
                f"z' = -u0 theta the surface gives c_q s^2 + c_theta s - c_z u0, stable only "
                f"if c_q, c_theta and -c_z have one sign: {fix}")
        b0 = s["c_q"] * float(np.max(plant.c))
        assumed = s.get("b0_sign")
        if assumed is not None and np.sign(b0) != np.sign(assumed):
            out.append(f"block '{blk.name}': control direction B0 = dS'/d delta = {b0:.4g} but "
                       f"the controller assumes sign {assumed:+g}: its switching term will push "
                       f"S away from 0: {fix}")


def depth_references(df, plant) -> list:
    """Sources that act as depth references: downstream they reach a
    controller's ``z_d`` input or a block that also takes the plant's depth
    (an error sum). A disturbance into ``d_q`` is not a reference. A block
    with a finite ``max_rate`` on the way (a rate-limited reference model)
    is the reference instead of what feeds it; one without a finite bound
    (an unlimited reference model) passes its input's rate on."""
    depth = (plant.name, "z")
    takes_depth = {w.dst[0] for w in df.diagram.wires if w.src == depth}
    blocks = df.diagram.blocks

    def bounded(name):
        rate = getattr(blocks[name], "max_rate", None)
        return rate is not None and np.isfinite(rate())

    refs = []
    for name, blk in blocks.items():
        if not bounded(name):
            continue
        seen, todo = set(), [name]
        while todo:
            b = todo.pop()
            for w in df.diagram.wires:
                if w.src[0] != b or w.dst in seen:
                    continue
                seen.add(w.dst)
                if w.dst[1] == "z_d" or (w.dst[0] in takes_depth and w.src != depth):
                    refs.append(blk)
                    todo = []
                    break
                if w.dst[0] != plant.name and not bounded(w.dst[0]):
                    todo.append(w.dst[0])
    return list(dict.fromkeys(refs))


def check_references(df, report) -> None:
    for plant in _plants(df):
        limit = plant.max_depth_rate()
        for blk in depth_references(df, plant):
            r = blk.max_rate()
            if r > limit:
                report.warnings.append(
                    f"reference '{blk.name}' asks for a depth rate of up to {r:.3g} m/s, "
                    f"{r / limit:.2g}x what the vehicle can do (|z'| <= u0 = {limit:g} "
                    "m/s): it cannot be tracked; slow it down or lower its amplitude")


def check_authority(df, report) -> None:
    out = report.warnings
    for plant in _plants(df):
        sat = _driver_of(df, plant.name, "delta")
        limit = getattr(sat, "upper", None)
        if limit is None or type(sat).__name__ != "Saturation":
            out.append(f"plant '{plant.name}': no saturation block drives its stern plane; "
                       "practice limits it to +-15..30 deg")
            continue
        q_ss = abs(float(np.max(plant.c)) * float(np.max(limit)) / float(np.max(plant.b)))
        report.notes.append(
            f"actuator authority: at the stern-plane limit {np.degrees(float(np.max(limit))):.3g} deg "
            f"the steady pitch rate is {q_ss:.3g} rad/s ({np.degrees(q_ss):.3g} deg/s)")


def loop_system(df):
    """The closed loop at trim, from an input point at the plant's stern plane to
    the signal arriving there, and to the plant's depth. References are taken
    at their values at t_end."""
    from ..core import linearize as lin

    plants = _plants(df)
    if len(plants) != 1:
        raise UserError("the diagram needs exactly one auv_plant; use --block to linearise "
                        "a single block")
    plant = plants[0]
    t = float(df.simulation["t_end"])
    trim = lin.trim_diagram(df.diagram, t, guess=_settled_state(df))
    T = lin.linearize_diagram(df.diagram, [f"{plant.name}.delta"],
                              [_signal_into(df, plant.name, "delta"), f"{plant.name}.z"],
                              list(trim.values()), t)
    return T, trim


def check_loop(df, report) -> None:
    import control
    if len(_plants(df)) != 1:
        return
    plant = _plants(df)[0]
    try:
        T2, trim = loop_system(df)
    except UserError as exc:
        report.warnings.append(f"could not linearise the loop at trim ({exc}); the loop may "
                               "be unstable or may not settle within t_end")
        return
    T = T2[0, 0]
    poles = T.poles()
    if np.any(poles.real > 1e-7):
        report.warnings.append(f"the frozen-gain closed loop at trim is UNSTABLE: poles "
                               f"{', '.join(f'{p:.4g}' for p in poles if p.real > 1e-7)}")
    report.notes.append("trim at t_end: " + ", ".join(f"{k} = {v:.4g}" for k, v in trim.items()))
    gm, pm, _, _ = control.margin(-T * control.feedback(1, T))
    report.notes.append(f"loop broken at {plant.name}.delta: gain margin {_db(gm)}, phase "
                        f"margin {pm:.3g} deg; closed-loop poles "
                        f"{', '.join(f'{p:.3g}' for p in poles)}")


def _settled_state(df):
    """Where a coarse run ends: a starting guess for the trim (saturations may
    make the plain initial state a flat spot for the solver)."""
    from ..core.simulate import Simulator
    dt = max(df.simulation["dt"], 0.01)
    t_end = dt * round(df.simulation["t_end"] / dt)
    return list(Simulator(df.diagram, dt, t_end, "rk4", log=[]).final_state())


def _db(gm) -> str:
    # python-control reports a meaningless gm ~ 1e-15 when the phase only grazes -180 deg
    if gm is None or not np.isfinite(gm) or not 1e-6 < gm < 1e6:
        return "inf (no -180 deg crossing)"
    return f"{20 * np.log10(gm):.3g} dB"


def _signal_into(df, block: str, port: str) -> str:
    for w in df.diagram.wires:
        if w.dst == (block, port):
            return f"{w.src[0]}.{w.src[1]}"
    raise ValueError(f"{block}.{port} is not wired")


CHECKS.extend([check_sliding, check_references, check_authority, check_loop])
