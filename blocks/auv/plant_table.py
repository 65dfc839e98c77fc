"""The one table of the AUV diving plant's parameters.

Both the native ``auv_plant`` block and the exported FMU (its
``modelDescription.xml`` and C header) are generated from this table, so the
two cannot drift apart.

The model is eqs (55)-(57) of Lakhekar, Waghmare & Vaidyanathan, with the
disturbance moment ``d_q`` of eq (7) added and a variation factor on every
coefficient::

    z'     = -u0 sin(theta)
    theta' = q
    q'     = (k_B B_zCB sin(theta) + k_Mq C_Mq u0 q + k_Mds C_Mds u0^2 delta + d_q)
             / (k_Iy I_y - k_Mqdot C_Mqdot)
"""
from __future__ import annotations

from dataclasses import dataclass

RHO = 1025.0  # sea water density, kg/m^3 (paper)
LENGTH = 1.8  # vehicle length, m (paper)
# Non-dimensional coefficients printed in the paper.
M_Q = -0.000641877
M_QDOT = -0.00190690
M_DS = -0.00786620


@dataclass(frozen=True)
class PlantParameter:
    name: str
    default: float
    unit: str
    description: str
    kind: str = "coefficient"  # "coefficient", "factor" or "initial"


PARAMETERS: tuple[PlantParameter, ...] = (
    PlantParameter("u0", 1.5, "m/s", "forward speed (must be > 0)"),
    PlantParameter("I_y", 9.921, "kg.m2", "pitch moment of inertia"),
    PlantParameter("B_zCB", -3.5942, "N.m", "restoring moment coefficient -(z_G - z_B) W"),
    PlantParameter("C_Mq", -34.5331, "kg.m", "pitch damping coefficient (paper's printed value)"),
    PlantParameter("C_Mqdot", -18.4665, "kg.m2", "pitch added-inertia coefficient"),
    PlantParameter("C_Mds", -23.5113, "kg", "stern-plane moment coefficient (paper's printed value)"),
    PlantParameter("k_B", 1.0, "1", "variation factor on B_zCB", "factor"),
    PlantParameter("k_Mq", 1.0, "1", "variation factor on C_Mq", "factor"),
    PlantParameter("k_Mqdot", 1.0, "1", "variation factor on C_Mqdot", "factor"),
    PlantParameter("k_Mds", 1.0, "1", "variation factor on C_Mds", "factor"),
    PlantParameter("k_Iy", 1.0, "1", "variation factor on I_y", "factor"),
    PlantParameter("z0", 0.0, "m", "initial depth (positive down)", "initial"),
    PlantParameter("theta0", 0.0, "rad", "initial pitch (positive nose-up)", "initial"),
    PlantParameter("q0", 0.0, "rad/s", "initial pitch rate", "initial"),
)

STATES = (("z", "m", "depth, positive down"),
          ("theta", "rad", "pitch angle, positive nose-up"),
          ("q", "rad/s", "pitch rate"))
INPUTS = (("delta", "rad", "stern-plane angle; positive pitches the nose down"),
          ("d_q", "N.m", "disturbance pitch moment"))
# Outputs of the native block; the FMU exposes the first three.
OUTPUTS = (("z", "m", "depth"), ("theta", "rad", "pitch angle"),
           ("q", "rad/s", "pitch rate"), ("zdot", "m/s", "depth rate"))

#: Named coefficient sets. ``printed`` is the paper's (default); ``recomputed``
#: follows the paper's own formulas (docs/paper-notes.md, errata); ``remus100`` is
#: Prestero's (2001) REMUS 100 vertical plane in the paper's form.
COEFFICIENT_SETS: dict[str, dict[str, float]] = {
    "printed": {},
    "recomputed": {
        "C_Mq": 0.5 * RHO * M_Q * LENGTH ** 4,
        "C_Mqdot": 0.5 * RHO * M_QDOT * LENGTH ** 5,
        "C_Mds": 0.5 * RHO * M_DS * LENGTH ** 5,
    },
    "remus100": {"I_y": 3.45, "C_Mqdot": -4.88, "B_zCB": -0.0196 * 299.0,
                 "C_Mq": -2.00, "C_Mds": -6.15},
}


def defaults(coefficients: str = "printed") -> dict[str, float]:
    """Parameter values of a named coefficient set, by name."""
    values = {p.name: p.default for p in PARAMETERS}
    values.update(COEFFICIENT_SETS[coefficients])
    return values
