"""Gain sanity checks for AUV diagrams, run by ``divesim check`` and before ``run``.

* sliding surface: the linearised dynamics on S = 0 (the zeros from the stern
  plane to S, computed by python-control) must be stable;
* control direction: the sign of B0 = dS'/d delta against the controller's;
* surface: a coarse run keeps the vehicle below the surface (z >= 0);
* reference feasibility: a reference's largest rate against |z'| <= u0;
* actuator authority: the steady pitch rate reachable at the stern-plane limit.

The closed-loop stability of every loop is the framework's generic check
(:mod:`blocks.core.analysis.stability`), not an AUV one.
"""
from __future__ import annotations

import numpy as np

from ..core.errors import UserError
from ..core.analysis.check_table import CHECKS
from .plant import AUVPlant


def _plants(df):
    return [b for b in df.diagram.blocks.values() if isinstance(b, AUVPlant)]


def _driver_of(df, block_name: str, port: str):
    """The block whose output is wired to ``block_name.port``."""
    for w in df.diagram.wires:
        if w.dst == (block_name, port):
            return df.diagram.blocks[w.src[0]]
    return None


def sliding_zeros(plant: AUVPlant, c_z: float, c_theta: float, c_q: float,
                  c_xi: float = 0.0) -> np.ndarray:
    """Poles of the sliding dynamics on S = c_z (z - z_d) + c_theta theta + c_q q
    + c_xi xi = 0 (xi' = z - z_d, the surface's integral): the transmission zeros from
    delta to S of the plant linearised at rest, with xi appended as a state when
    c_xi != 0 (numpy, sorted by real part; python-control agrees, tested)."""
    from ..core.analysis import linearization as lin, siso
    A, B, _, _ = lin.block_jacobian(plant, (0.0, 0.0, 0.0), (0.0, 0.0))
    B, C = B[:, :1], [[c_z, c_theta, c_q]]
    if c_xi:
        n = A.shape[0]
        A = np.block([[A, np.zeros((n, 1))], [np.eye(1, n), np.zeros((1, 1))]])  # xi' = z
        B, C = np.vstack([B, [[0.0]]]), [[c_z, c_theta, c_q, c_xi]]
    return siso.zeros(siso.ss(A, B, C, 0.0))


def check_sliding(df, report) -> None:
    out = report.warnings
    plants = _plants(df)
    for blk in df.diagram.blocks.values():
        surface = getattr(blk, "sliding_surface", None)
        if surface is None or not plants:
            continue
        s = surface()
        plant = plants[0]
        c_xi = s.get("c_xi", 0.0)
        zeros = sliding_zeros(plant, s["c_z"], s["c_theta"], s["c_q"], c_xi)
        fix = ("set its parameter surface: stable" if "surface" in blk.params else
               "flip the sign of the depth term (z_d - z) or of the attitude terms")
        if np.any(zeros.real > 1e-9) and c_xi and np.all(
                sliding_zeros(plant, s["c_z"], s["c_theta"], s["c_q"]).real <= 1e-9):
            out.append(
                f"block '{blk.name}': the sliding dynamics on S = 0 are UNSTABLE with the "
                f"surface's integral (poles {', '.join(f'{z:.4g}' for z in zeros)}): with S = "
                f"{s['c_z']:g}(z - z_d) + {s['c_theta']:g} theta + {s['c_q']:g} q + {c_xi:g} "
                f"int(z - z_d) dt and z' = -u0 theta they are c_q s^3 + c_theta s^2 - c_z u0 s "
                f"- c_xi u0, stable only if Ki Kp > Kd K_int: lower K_int below "
                f"{abs(s['c_theta'] * s['c_z'] / s['c_q']):.4g} (or 0 for no integral)")
        elif np.any(zeros.real > 1e-9):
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


def check_surface(df, report) -> None:
    """A coarse run (10 ms steps where the sample periods allow) must keep every plant
    below the surface (z >= 0): a vehicle above it is out of its model. A depth
    reference that itself goes above the surface is named as the cause."""
    from ..core.errors import DiagramError
    from ..core.run.simulator import Simulator
    plants = _plants(df)
    if not plants:
        return
    refs = {p.name: [f"{r.name}.{r.outputs[0].name}" for r in depth_references(df, p)]
            for p in plants}
    log = [f"{p.name}.z" for p in plants] + [s for v in refs.values() for s in v]
    dt, t_end = float(df.simulation["dt"]), float(df.simulation["t_end"])
    for step in (max(dt, 0.01), dt):
        try:
            sim = Simulator(df.diagram, step, step * max(1, round(t_end / step)), "rk4",
                            log=list(dict.fromkeys(log)))
            res = sim.run(seed=int(df.simulation["seed"]))
            break
        except DiagramError:
            continue
        except Exception:  # noqa: BLE001 - a run that fails is reported by divesim run
            return
    else:
        return
    for plant in plants:
        z = np.asarray(res[f"{plant.name}.z"])
        if not z.size or not np.nanmin(z) < -0.01:
            continue
        k = int(np.nanargmin(z))
        where = (f"plant '{plant.name}' rises {-z[k]:.3g} m above the surface (z = {z[k]:.3g} m "
                 f"at t = {res.t[k]:.3g} s, coarse run): the model is not valid there")
        above = [r for r in refs[plant.name] if np.nanmin(res[r]) < 0.0]
        if above:
            report.warnings.append(
                f"{where}; the depth reference {above[0]} asks for it (z_d down to "
                f"{np.nanmin(res[above[0]]):.3g} m, above the surface): keep z_d >= 0")
        else:
            report.warnings.append(f"{where}; check the sign of the depth loop's gains")


CHECKS.extend([check_sliding, check_references, check_authority, check_surface])
