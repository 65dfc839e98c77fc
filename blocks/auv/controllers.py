"""Sliding-mode diving autopilots: ANFSMC (the paper's) and a fixed FSMC.

Sign convention (both blocks) -- stable by construction
-------------------------------------------------------
The paper's eq (8), ``S = Kp (z - z_d) + Ki theta + Kd q`` with positive
gains, is unstable: on ``S = 0`` the linearised dynamics
(``z' = -u0 theta``, ``theta' = q``) have the characteristic polynomial
``s^2 + (Ki/Kd) s - u0 Kp/Kd``. We keep the paper's depth term and flip the
signs of the attitude terms::

    S = Kp (z - z_d) - Ki theta - Kd q,      Kp, Ki, Kd > 0.

On ``S = 0``: ``q = (Kp (z - z_d) - Ki theta)/Kd``, so with ``e = z - z_d``
(``e' = -u0 theta`` for constant z_d) the sliding dynamics are
``s^2 + (Ki/Kd) s + u0 Kp/Kd``: Hurwitz for every positive gain triple, so
the projection of the adapted gains onto positive boxes keeps the surface
stable. Physically: too shallow (``z < z_d``) makes ``S < 0``.

Control direction: ``S' = f(theta, q) + B0 delta`` with
``B0 = dS'/d delta = -Kd u0^2 C_Mds / (I_y - C_Mqdot)``, which is > 0
because ``C_Mds < 0`` (positive delta pitches the nose down). Table 1 maps
``S < 0`` to a positive ``u_f`` and ``S > 0`` to a negative one, so
``S * B0 * u_fe < 0``: the switching term always drives S towards 0 (eq 52).
Example: too shallow -> S < 0 -> u_f > 0 -> stern plane down -> dive.

Neural equivalent control: eqs (29)-(30) put S in place of
``u_eq - u_hat``. That substitution points the right way only if
``B0 < 0``: with ``u = u_hat + ...``, ``S' = B0 (u_hat - u_eq) + ...``, so
``S`` grows like ``-B0 (u_eq - u_hat)``. Table 1 (kept as printed) needs
``B0 > 0``, so the two are inconsistent in the paper. We train with
``err = -S`` (parameter ``nn_error``; ``"S"`` is the literal, destabilising
choice under this convention).

Timing: discrete blocks with sample period ``period``. The outputs are
computed at a sample hit from the inputs at that instant (direct
feedthrough) and held; the state update (gains, ``int e dt``, NN weights)
uses the same sample.

Presets: ``preset: paper`` is the paper's form as reproduced in
docs/reproduction.md (no reference feed-forward, the S^2 descent of eqs
(9)-(11), a fixed k_f in the FSMC); ``preset: tuned`` (the default) is the
design of docs/controllers.md: reference feed-forward, one surface form (with a
depth-error limit ``e_max``) and reaching-gain policy shared by both blocks (each block its
own stage-3 gains), the surface adaptation off
(eta = 0; the tracking law, frozen outside a boundary layer and never below
its initial gains, is switched on by its rates), and a network that learns
outside a dead zone. A parameter given explicitly overrides the
preset's value.

Reference feed-forward (``feedforward: true``): with the optional inputs
``z_d_dot`` and ``z_d_ddot`` (0 if unwired) the reference pitch and its
rate are ``theta_d = -asin(sat(z_d_dot/u0))`` and
``q_d = -z_d_ddot/(u0 cos theta_d)`` (0 while the ratio is saturated), and
``S = Kp (z - z_d) - Ki (theta - theta_d) - Kd (q - q_d)``.

Across the envelope (docs/controllers.md, "Beyond the paper"): the depth term is
``Kp sat(g(e), e_limit)`` with the braking curve ``g(e) = 2 e / (1 + sqrt(1 + 2 |e| /
e_knee))`` (``g(e) = e`` while ``e_knee`` is inf) and ``e_limit = min(e_max, Ki theta_max /
Kp)``, so that the glide far from the set point stays within the pitch limit
``theta_max``; ``K_int > 0`` adds ``K_int xi`` to S, ``xi' = e`` only while ``|e| < e_int``
and ``|u| < u_max`` (conditional integration, the anti-windup).
"""
from __future__ import annotations

import math

import numpy as np

from ..core.model.block import Block, Param, register
from ..core.errors import DiagramError
from . import envelope as _envelope
from . import fuzzy as _fuzzy
from . import neural as _nn
from . import plant_table as _table

CONVENTION = "S = Kp*(z - z_d) - Ki*theta - Kd*q"
PAPER_CONVENTION = "S = Kp*(z - z_d) + Ki*theta + Kd*q"
_PLANT = _table.defaults("printed")


#: Largest |z_d_dot/u0| the reference pitch follows (theta_d within +-64 deg).
FF_SAT = 0.9

#: Parameter values of each preset, by block type. A parameter whose value
#: is not given takes its preset's value; ``tuned`` values come from the
#: ``divesim optimize`` command of docs/controllers.md.
_PAPER_SHARED = {"Kp": 1.0, "Ki": 7.5, "Kd": 9.375, "e_max": float("inf"), "a": 1.0, "d": 0.5,
                 "feedforward": False, "k1": 0.5, "p": 5.0, "theta_max": float("inf"),
                 "K_int": 0.0, "e_int": 0.05, "e_knee": float("inf")}
_TUNED_SHARED = {"Kp": 60.366, "Ki": 47.082, "Kd": 11.962, "e_max": float("inf"),
                 "a": 1.0, "d": 0.63632,
                 "feedforward": True, "k1": 0.84802, "p": 1.6819, "reaching": "eq17",
                 "k_f": 0.5, "theta_max": _envelope.THETA_MAX, "K_int": 15.0, "e_int": 0.01,
                 "e_knee": 0.10706}
PRESETS: dict[str, dict[str, dict]] = {
    "anfsmc": {
        "paper": {**_PAPER_SHARED, "reaching": "eq17", "k_f": 0.5, "adapt_law": "paper",
                  "eta1": 0.001, "eta2": 0.0001, "eta3": 0.001, "sigma": 0.0,
                  "phi": float("inf"), "nn_inputs": "e_edot", "k_eq": 0.3, "mu": 0.002,
                  "dead_zone": 0.0},
        # the shallow-step re-tune of docs/controllers.md (issue 24): each controller its own
        # Kp, Ki, Kd, e_knee, k1 (and p), the rest shared
        "tuned": {**_TUNED_SHARED, "Kp": 74.574, "Ki": 48.050, "Kd": 13.228,
                  "e_knee": 0.071545, "k1": 0.79102, "adapt_law": "tracking",
                  "eta1": 0.0, "eta2": 0.0, "eta3": 0.0, "sigma": 0.1, "phi": 0.1,
                  "nn_inputs": "reference", "k_eq": 0.3, "mu": 0.002, "dead_zone": 0.05},
    },
    "fsmc": {
        "paper": {**_PAPER_SHARED, "reaching": "fixed", "k_f": 0.5},
        "tuned": {**_TUNED_SHARED, "Kp": 72.092, "Ki": 42.047, "Kd": 12.727,
                  "e_knee": 0.061043, "k1": 2.0383, "p": 2.1454},
    },
}
PRESET_NAMES = ("tuned", "paper")
DEFAULT_PRESET = "tuned"


def _preset_param() -> dict[str, Param]:
    return {"preset": Param(DEFAULT_PRESET, "named parameter set: tuned (docs/controllers.md, from "
                            "its `divesim optimize` runs) or paper (the paper's form, "
                            "docs/reproduction.md); explicit parameters override it",
                            kind="str", choices=PRESET_NAMES)}


def _fuzzy_params() -> dict[str, Param]:
    return {
        "a": Param(None, "output universe [-a, a] of the fuzzy switching term (before the "
                   "gain k_f; preset: 1)", min=0.0, open_min=True),
        "d": Param(None, "dead band: base [-d, d] of the output set Z; N and P start at -d "
                   "and +d (0 < d < a; Sect. 4.1 starts at a/2; preset: 0.5)",
                   min=0.0, open_min=True),
        "breakpoints": Param(_fuzzy.DEFAULT_PEAKS, "peaks of the input sets NL, NS, ZE, PS, "
                             "PL on S (increasing; NL and PL saturate outside)",
                             kind="floats"),
    }


def _surface_params() -> dict[str, Param]:
    return {
        "Kp": Param(None, "depth coefficient of S (initial value for anfsmc; preset)", "1/m",
                    min=0.0, open_min=True),
        "Ki": Param(None, "pitch coefficient of S (initial value for anfsmc; preset)",
                    "1/rad", min=0.0, open_min=True),
        "Kd": Param(None, "pitch-rate coefficient of S (initial value for anfsmc; preset)",
                    "s/rad", min=0.0, open_min=True),
        "surface": Param("stable", "sign convention of S: stable (S = Kp(z - z_d) - Ki theta "
                         "- Kd q) or paper (eq (8) as printed, + Ki theta + Kd q: unstable, "
                         "kept so that `divesim check` can show it)", kind="str",
                         choices=("stable", "paper")),
        "e_max": Param(None, "depth-error limit of S: Kp sat(z - z_d, e_max), so that a far "
                       "set point is approached at a bounded pitch (inf: linear, the "
                       "paper's; preset)", "m", min=0.0, open_min=True, allow_inf=True),
        "e_knee": Param(None, "knee of the braking curve: the depth term of S is Kp g(e), "
                        "g(e) = 2 e / (1 + sqrt(1 + 2 |e| / e_knee)), = e for |e| << e_knee "
                        "and sqrt(2 e_knee |e|) beyond: the pitch asked for grows like the "
                        "square root of the depth error, as a braking distance does (inf: "
                        "g(e) = e, linear; preset)", "m", min=0.0, open_min=True,
                        allow_inf=True),
        "theta_max": Param(None, "pitch limit of the glide: the depth-error limit is "
                           "min(e_max, Ki theta_max / Kp), so that S = 0 far from the set "
                           "point glides at |theta| <= theta_max (preset: tuned the "
                           "envelope's 50 deg, paper inf)", "rad", min=0.0, open_min=True,
                           allow_inf=True),
        "K_int": Param(None, "integral gain: S gains K_int int(z - z_d) dt, so that a constant "
                       "disturbance leaves no steady depth error (0: none; preset)", "1/(m.s)",
                       min=0.0),
        "e_int": Param(None, "anti-windup: the integral runs only while |z - z_d| < e_int "
                       "and the command is inside +-u_max (preset 0.05)", "m", min=0.0,
                       open_min=True),
        "u_max": Param(_envelope.DELTA_MAX, "stern-plane limit the anti-windup assumes (the "
                       "envelope's 25 deg)", "rad", min=0.0, open_min=True),
        "feedforward": Param(None, "use the inputs z_d_dot, z_d_ddot: reference pitch "
                             "theta_d = -asin(sat(z_d_dot/u0)) and its rate in S and in "
                             "u_eq (preset: tuned true, paper false)", kind="bool"),
    }


def _reaching_params() -> dict[str, Param]:
    return {
        "reaching": Param(None, "gain of the fuzzy term: eq17 (k_f = k1 (1/p + |S|)) or "
                          "fixed (k_f); preset: shared eq17, paper fsmc fixed", kind="str",
                          choices=("eq17", "fixed")),
        "k1": Param(None, "gain of k_f = k1 (1/p + |S|), eq (17) (preset)", "rad", min=0.0),
        "p": Param(None, "number of fuzzy partitions of S in eq (17) (preset: 5)",
                   min=0.0, open_min=True),
        "k_f": Param(None, "fixed gain of the fuzzy term, reaching = fixed (preset: 0.5)",
                     "rad", min=0.0),
    }


class _SlidingBase(Block):
    """Shared ports, presets, reference feed-forward, surface and reaching law."""

    def _apply_preset(self):
        """Give every parameter left unset its preset's value."""
        for name, value in PRESETS[self.type_name][self.preset].items():
            if getattr(self, name) is None:
                value = self.params[name].coerce(value, f"preset '{self.preset}' {name}")
                setattr(self, name, value)
                self.param_values[name] = value

    def _declare_inputs(self):
        self.declare_input("z_d", "m", "reference depth (positive down)")
        self.declare_input("z", "m", "depth (positive down)")
        self.declare_input("theta", "rad", "pitch (positive nose-up)")
        self.declare_input("q", "rad/s", "pitch rate")
        self.declare_input("z_d_dot", "m/s", "reference depth rate (0 if unwired; used "
                           "with feedforward)", default=0.0)
        self.declare_input("z_d_ddot", "m/s2", "reference depth acceleration (0 if "
                           "unwired; used with feedforward)", default=0.0)

    def _build_switch(self):
        try:
            peaks = _fuzzy.check_peaks(self.breakpoints)
            self.switch = _fuzzy.DeadbandSwitch(peaks, self.a, self.d)
        except ValueError as exc:
            raise DiagramError(f"block '{self.name}': {exc}") from None

    def _cache_hit(self, t, x, u):
        c = self._cache
        if c is not None and (c[0] is t or (isinstance(t, float) and c[0] == t)) and c[1] is x and len(c[2]) == len(u) \
                and all(a is b for a, b in zip(c[2], u)):
            return c[3]
        return None

    def _reference(self, u):
        """``(z_d_dot, sin theta_d, theta_d, q_d)`` of the reference (zeros without
        feed-forward)."""
        if not self.feedforward:
            return 0.0, 0.0, 0.0, 0.0
        ops = self.ops
        v, acc = u[4], u[5]
        ratio = v / self.u0
        sd = ops.clip(-ratio, -FF_SAT, FF_SAT)
        cd = ops.sqrt(1.0 - sd * sd)
        q_d = ops.where(ops.abs(ratio) < FF_SAT, -acc / (self.u0 * cd), 0.0 * acc)
        return v, sd, ops.asin(sd), q_d

    def _surface(self, kp, ki, kd, u, xi=None):
        """``(S, e, e_dot, theta_d, q_d)`` on the tracking errors (``xi``: the integral)."""
        z_d, z, theta, q = u[0], u[1], u[2], u[3]
        v, _, theta_d, q_d = self._reference(u)
        e = z - z_d
        s = kp * self._limited(e) + self._sigma * (ki * (theta - theta_d) + kd * (q - q_d))
        if self._integral:
            s = s + self.K_int * xi
        e_dot = -self.u0 * self.ops.sin(theta) - v
        return s, e, e_dot, theta_d, q_d

    def _setup_limits(self):
        """The integral's switch (a Python branch on a parameter only)."""
        self._integral = not (isinstance(self.K_int, float) and self.K_int == 0.0)

    @property
    def e_limit(self):
        """The depth-error limit ``min(e_max, Ki theta_max / Kp)``, computed where it is
        used (not in setup, so that Kp and Ki stay parameters of an exported FMU)."""
        if isinstance(self.theta_max, float) and math.isinf(self.theta_max):
            return self.e_max
        glide = self.Ki * self.theta_max / self.Kp
        if isinstance(self.e_max, float) and math.isinf(self.e_max):
            return glide
        if isinstance(glide, float) and isinstance(self.e_max, float):
            return min(self.e_max, glide)
        return self.ops.clip(glide, 0.0 * glide, self.e_max)

    def _integral_gate(self, e, u_cmd=None):
        """1 where the integral runs: |e| < e_int (and |u| < u_max, anti-windup)."""
        ops = self.ops
        g = ops.where(ops.abs(e) < self.e_int, 1.0, 0.0)
        if u_cmd is not None:
            g = g * ops.where(ops.abs(u_cmd) < self.u_max, 1.0, 0.0)
        return g

    def _depth_limit(self):
        """``(e_limit, linear)``: the limit, evaluated once per use, and True when it is a
        plain infinite value and there is no braking curve (the expressions stay as they
        were; a lane constant of a batch is always limited)."""
        lim = self.e_limit
        return lim, isinstance(lim, float) and math.isinf(lim) and not self._curved

    @property
    def _linear(self) -> bool:
        """True when the depth term is plain ``e`` (see :meth:`_depth_limit`)."""
        return self._depth_limit()[1]

    @property
    def _curved(self) -> bool:
        """True when the depth term follows the braking curve (``e_knee`` finite)."""
        return not (isinstance(self.e_knee, float) and math.isinf(self.e_knee))

    def _root(self, e):
        """``sqrt(1 + 2 |e| / e_knee)`` of the braking curve."""
        return self.ops.sqrt(1.0 + 2.0 * self.ops.abs(e) / self.e_knee)

    def _limited(self, e):
        """``sat(g(e), e_limit)``, the depth-error term of S (``g(e) = e`` unless curved)."""
        lim, linear = self._depth_limit()
        if linear:
            return e
        g = 2.0 * e / (1.0 + self._root(e)) if self._curved else e
        return self.ops.clip(g, -lim, lim)

    def _limited_rate(self, e, e_dot):
        """Time derivative of ``sat(g(e), e_limit)``: ``g'(e) e_dot`` inside the limit,
        0 outside (``g' = 1 / sqrt(1 + 2 |e| / e_knee)``)."""
        lim, linear = self._depth_limit()
        if linear:
            return e_dot
        if not self._curved:
            return self.ops.where(self.ops.abs(e) < lim, e_dot, 0.0 * e_dot)
        r = self._root(e)
        g = 2.0 * e / (1.0 + r)
        return self.ops.where(self.ops.abs(g) < lim, e_dot / r, 0.0 * e_dot)

    def _reaching_gain(self, s):
        if self.reaching == "eq17":
            return self.k1 * (1.0 / self.p + self.ops.abs(s))
        return self.k_f + 0.0 * s

    def sliding_surface(self) -> dict:
        """The surface's linear coefficients in plant states (for ``check``).

        ``S = c_z (z - z_d) + c_theta theta + c_q q`` with ``c_z = Kp``,
        ``c_theta = -Ki``, ``c_q = -Kd`` (for a constant reference). With
        ``z' = -u0 theta`` the sliding dynamics are ``c_q s^2 + c_theta s -
        u0 c_z`` (Hurwitz iff the three coefficients have one sign, here all
        negative). ``b0_sign`` is the sign of ``B0 = dS'/d delta`` the
        switching term assumes (Table 1 pushes S to 0 only if B0 > 0). For
        anfsmc the gains are the initial ones; the adapted gains stay in their
        positive boxes (``gain_bounds``).

        Near the set point the braking curve's slope is 1 (``c_z = Kp`` holds) and the
        integral runs: ``c_xi = K_int`` is the coefficient of ``xi = int (z - z_d) dt``,
        which makes the sliding dynamics ``c_q s^3 + c_theta s^2 - u0 c_z s - u0 c_xi``
        (Hurwitz, with all gains positive, iff ``Ki Kp > Kd K_int``).
        """
        kp, ki, kd, sg = self.Kp, self.Ki, self.Kd, self._sigma
        return {"Kp": kp, "Ki": ki, "Kd": kd,
                "convention": CONVENTION if sg < 0 else PAPER_CONVENTION,
                "c_z": kp, "c_theta": sg * ki, "c_q": sg * kd,
                "c_xi": float(self.K_int) if self._integral else 0.0, "b0_sign": 1.0}

    @property
    def _sigma(self) -> float:
        """Sign of the attitude terms of S: -1 (stable) or +1 (the paper's eq 8)."""
        return -1.0 if self.surface == "stable" else 1.0


def _bound_params() -> dict[str, Param]:
    out = {}
    for name, unit in (("Kp", "1/m"), ("Ki", ""), ("Kd", "s")):
        out[f"{name}_min"] = Param(None, f"lower bound of the adapted {name} (default "
                                   f"{name}/2)", unit, min=0.0, open_min=True)
        out[f"{name}_max"] = Param(None, f"upper bound of the adapted {name} (default "
                                   f"2 {name})", unit, min=0.0, open_min=True)
    return out


@register
class ANFSMC(_SlidingBase):
    """Adaptive neuro-fuzzy sliding-mode diving autopilot (Sect. 3-4).

    ``u = u_eq + u_fe``: ``u_eq`` from the 2-4-1 network trained online
    with ``err = -S`` (eqs 18-30, learning rate fixed or eq 44; no learning
    while ``|S| <= dead_zone``); ``u_fe = k_f * fuzzy(S)`` with Table 1 and
    the reaching gain shared with the FSMC (``k_f = k1 (1/p + |S|)``, eq 17);
    ``S = Kp (z - z_d) - Ki (theta - theta_d) - Kd (q - q_d)`` with gains
    adapted by ``adapt_law`` (eqs 9-11 or the tracking law) and projected
    onto [K_min, K_max]. See the module docstring for the sign convention
    and its proof.
    """
    type_name = "anfsmc"
    params = {
        **_preset_param(),
        "period": Param(0.01, "sample period", "s", min=0.0, open_min=True),
        **_surface_params(),
        **_bound_params(),
        "adapt_law": Param(None, "surface adaptation: paper (eqs 9-11, K' = -eta S (e, "
                           "int e dt, e')), gradient (-eta S dS/dK), tracking (K' = eta r^2 "
                           "- sigma (K - K(0)) with r = (e, theta - theta_d, q - q_d)); all "
                           "frozen while |S| > phi (preset)", kind="str",
                           choices=("paper", "gradient", "tracking")),
        "eta1": Param(None, "adaptation rate of Kp (preset)", min=0.0),
        "eta2": Param(None, "adaptation rate of Ki (preset)", min=0.0),
        "eta3": Param(None, "adaptation rate of Kd (preset)", min=0.0),
        "sigma": Param(None, "sigma-modification rate of the tracking law: pulls the gains "
                       "back to their initial values (preset)", "1/s", min=0.0),
        "phi": Param(None, "boundary layer: the gains adapt only while |S| <= phi (preset: "
                     "paper inf)", min=0.0, allow_inf=True),
        "u0": Param(1.5, "nominal forward speed, for e' = -u0 sin(theta) and theta_d", "m/s",
                    min=0.0, open_min=True),
        **_fuzzy_params(),
        **_reaching_params(),
        "k_eq": Param(None, "output scale of the network, eq (23) (bounds |u_eq|; preset: "
                      "0.3; 0 switches the network off)", "rad", min=0.0),
        "nn_inputs": Param(None, "network inputs: e_edot (z - z_d, -u0 sin theta - "
                           "z_d_dot), reference (theta_d, q_d: learns the reference's "
                           "equivalent control), S_Sdot (S and its backward difference), "
                           "theta_q (preset)", kind="str",
                           choices=("e_edot", "reference", "S_Sdot", "theta_q")),
        "nn_bias": Param(False, "add biases to the network (the paper has none)",
                         kind="bool"),
        "nn_error": Param("-S", "signal replacing u_eq - u_hat in eqs (29)-(30): -S is "
                          "consistent with Table 1 (B0 > 0); S is the paper's literal one",
                          kind="str", choices=("-S", "S")),
        "dead_zone": Param(None, "no learning while |S| <= dead_zone (size it to the noise "
                           "on S; preset)", min=0.0),
        "learning": Param("adaptive", "learning rate: fixed (alpha) or adaptive (eq 44)",
                          kind="str", choices=("fixed", "adaptive")),
        "alpha": Param(0.5, "fixed learning rate", min=0.0),
        "mu": Param(None, "mu of eq (44): output change per step is mu*err (preset)",
                    min=0.0),
        "alpha_max": Param(5.0, "upper bound of the adaptive learning rate", min=0.0),
        "w_max": Param(20.0, "projection bound |w| <= w_max of every weight",
                       min=0.0, open_min=True),
        "w_init": Param("pattern", "initial weights: pattern (fixed) or random (seeded)",
                        kind="str", choices=("pattern", "random")),
        "w_scale": Param(0.5, "scale of the initial input-to-hidden weights", min=0.0),
        "v_scale": Param(0.05, "scale of the initial hidden-to-output weights", min=0.0),
        "seed": Param(0, "seed of w_init = random", kind="int"),
    }

    def setup(self):
        self._apply_preset()
        for name in ("Kp", "Ki", "Kd"):
            v = getattr(self, name)
            for end, factor in (("min", 0.5), ("max", 2.0)):
                if getattr(self, f"{name}_{end}") is None:
                    setattr(self, f"{name}_{end}", factor * v)
                    self.param_values[f"{name}_{end}"] = factor * v
            lo, hi = (np.asarray(getattr(self, f"{name}_min")),
                      np.asarray(getattr(self, f"{name}_max")))
            if np.any(lo > v) or np.any(v > hi):
                raise DiagramError(f"block '{self.name}': need {name}_min <= {name} <= "
                                   f"{name}_max, got {lo} <= {np.asarray(v)} <= {hi}")
        self._declare_inputs()
        for name, unit, doc in (
                ("u", "rad", "stern-plane command u_eq + u_fe"),
                ("S", "", "sliding variable"),
                ("K_p", "1/m", "adapted Kp"), ("K_i", "", "adapted Ki"),
                ("K_d", "s", "adapted Kd"),
                ("k_f", "rad", "output scaling factor of the fuzzy term, eq (17)"),
                ("u_eq", "rad", "equivalent control (network output)"),
                ("u_fe", "rad", "corrective (fuzzy) control"),
                ("alpha", "", "learning rate used at this sample")):
            # the gains are state: no direct dependence on the inputs
            self.declare_output(name, unit, doc, feedthrough=not name.startswith("K_"))
        self._build_switch()
        self._setup_limits()
        W = _nn.initial_weights(self.w_init, self.w_scale, self.v_scale, self.seed)
        names = ("K_p", "K_i", "K_d", "int_e", "S_prev", "started") + _nn.WEIGHT_NAMES
        x0 = (self.Kp, self.Ki, self.Kd, 0.0, 0.0, 0.0) + W
        if self._integral:   # the integral of S, last (absent while K_int = 0)
            names, x0 = names + ("xi",), x0 + (0.0,)
        self.declare_discrete_state(x0, self.period, names=names)
        self._sign = -1.0 if self.nn_error == "-S" else 1.0
        self._cache = None

    def initialize(self, context):
        self._cache = None

    def gain_bounds(self) -> dict:
        """Projection boxes of the adapted gains (all strictly positive)."""
        return {"Kp": (self.Kp_min, self.Kp_max), "Ki": (self.Ki_min, self.Ki_max),
                "Kd": (self.Kd_min, self.Kd_max)}

    def _law(self, t, x, u):
        hit = self._cache_hit(t, x, u)
        if hit is not None:
            return hit
        ops = self.ops
        kp, ki, kd, s_prev, started = x[0], x[1], x[2], x[4], x[5]
        W = x[6:6 + len(_nn.WEIGHT_NAMES)]
        s, e, e_dot, theta_d, q_d = self._surface(kp, ki, kd, u,
                                                  x[-1] if self._integral else None)
        k_f = self._reaching_gain(s)
        u_fe = k_f * self.switch(s, ops)
        if self.nn_inputs == "e_edot":
            x1, x2 = e, e_dot
        elif self.nn_inputs == "reference":
            x1, x2 = theta_d + 0.0 * s, q_d + 0.0 * s
        elif self.nn_inputs == "S_Sdot":
            x1, x2 = s, started * (s - s_prev) / self.period
        else:
            x1, x2 = u[2], u[3]
        u_eq, hidden, o = _nn.forward(ops, W, x1, x2, self.k_eq)
        J = _nn.jacobian(ops, W, x1, x2, self.k_eq, hidden, o, self.nn_bias)
        alpha = _nn.learning_rate(ops, J, self.learning, self.alpha, self.mu, self.alpha_max)
        out = (u_eq + u_fe, s, kp, ki, kd, k_f, u_eq, u_fe, alpha)
        res = (out, e, s, J, alpha, theta_d, q_d)
        self._cache = (t, x, tuple(u), res)
        return res

    def output(self, t, x, u):
        return self._law(t, x, u)[0]

    def _adapted_gains(self, x, u, e, s, theta_d, q_d):
        """The gains after one sample of ``adapt_law`` (frozen while |S| > phi)."""
        ops = self.ops
        T = self.period
        kp, ki, kd, int_e = x[0], x[1], x[2], x[3]
        theta, q = u[2], u[3]
        gate = ops.where(ops.abs(s) <= self.phi, 1.0, 0.0)
        if self.adapt_law == "tracking":
            e_th, e_q = theta - theta_d, q - q_d
            dk = (self.eta1 * e * e - self.sigma * (kp - self.Kp),
                  self.eta2 * e_th * e_th - self.sigma * (ki - self.Ki),
                  self.eta3 * e_q * e_q - self.sigma * (kd - self.Kd))
        else:
            if self.adapt_law == "paper":
                r = (e, int_e, -self.u0 * ops.sin(theta))
            else:
                r = (e, -theta, -q)
            dk = (-self.eta1 * s * r[0], -self.eta2 * s * r[1], -self.eta3 * s * r[2])
        return (ops.clip(kp + T * gate * dk[0], self.Kp_min, self.Kp_max),
                ops.clip(ki + T * gate * dk[1], self.Ki_min, self.Ki_max),
                ops.clip(kd + T * gate * dk[2], self.Kd_min, self.Kd_max))

    def update(self, t, x, u):
        ops = self.ops
        _, e, s, J, alpha, theta_d, q_d = self._law(t, x, u)
        kp, ki, kd = self._adapted_gains(x, u, e, s, theta_d, q_d)
        learn = ops.where(ops.abs(s) > self.dead_zone, 1.0, 0.0)
        step = alpha * (self._sign * s) * learn
        w_max = self.w_max
        W = tuple(ops.clip(w + step * g, -w_max, w_max)
                  for w, g in zip(x[6:6 + len(_nn.WEIGHT_NAMES)], J))
        out = (kp, ki, kd, x[3] + self.period * e, s, 1.0 + 0.0 * s) + W
        if self._integral:
            u_cmd = self._law(t, x, u)[0][0]
            out = out + (x[-1] + self.period * self._integral_gate(e, u_cmd) * e,)
        return out


@register
class FSMC(_SlidingBase):
    """Fuzzy sliding-mode autopilot with a fixed surface and a model-based u_eq.

    ``S = Kp (z - z_d) - Ki (theta - theta_d) - Kd (q - q_d)`` (fixed gains;
    theta_d = q_d = 0 without feed-forward). ``u_eq`` solves ``S' = 0`` on
    the nominal model, with ``e' = -u0 sin(theta) - z_d_dot`` and the
    reference pitch acceleration ``q_d'`` taken as 0::

        q' = a sin(theta) + b q + c delta,   a = B_zCB/m, b = C_Mq u0/m,
        c = C_Mds u0^2/m,  m = I_y - C_Mqdot
        u_eq = (Kp e' - Ki (q - q_d) - Kd (a sin(theta) + b q)) / (Kd c)

    (for a constant reference: ``-(m (Kp u0 sin(theta) + Ki q) + Kd (B_zCB
    sin(theta) + C_Mq u0 q)) / (Kd u0^2 C_Mds)``), and ``u_fe = k_f *
    fuzzy(S)`` with the same Table-1 inference and the reaching gain policy
    shared with the ANFSMC (``reaching``). No adaptation, no state.
    """
    type_name = "fsmc"
    params = {
        **_preset_param(),
        "period": Param(0.01, "sample period", "s", min=0.0, open_min=True),
        **_surface_params(),
        **_fuzzy_params(),
        **_reaching_params(),
        "u0": Param(_PLANT["u0"], "nominal forward speed", "m/s", min=0.0, open_min=True),
        "I_y": Param(_PLANT["I_y"], "nominal pitch inertia", "kg.m2"),
        "B_zCB": Param(_PLANT["B_zCB"], "nominal restoring coefficient", "N.m"),
        "C_Mq": Param(_PLANT["C_Mq"], "nominal pitch damping coefficient", "kg.m"),
        "C_Mqdot": Param(_PLANT["C_Mqdot"], "nominal added inertia", "kg.m2"),
        "C_Mds": Param(_PLANT["C_Mds"], "nominal stern-plane coefficient (< 0)", "kg"),
    }

    def setup(self):
        self._apply_preset()
        m = np.asarray(self.I_y - self.C_Mqdot)
        if np.any(m <= 0):
            raise DiagramError(f"block '{self.name}': I_y - C_Mqdot must be > 0, got {m}")
        if np.any(np.asarray(self.C_Mds) >= 0):
            raise DiagramError(f"block '{self.name}': C_Mds must be < 0 (positive delta "
                               f"pitches the nose down), got {self.C_Mds}")
        self._declare_inputs()
        self.declare_output("u", "rad", "stern-plane command u_eq + u_fe")
        self.declare_output("S", "", "sliding variable")
        self.declare_output("u_eq", "rad", "model-based equivalent control")
        self.declare_output("u_fe", "rad", "corrective (fuzzy) control")
        self._build_switch()
        self._setup_limits()
        if self._integral:
            self.declare_discrete_state((0.0,), self.period, names=("xi",))
        else:
            self.declare_discrete_state((), self.period)
        self._m = self.I_y - self.C_Mqdot
        self._cache = None

    def B0(self):
        """``dS'/d delta`` of the nominal model (> 0)."""
        return self._sigma * self.Kd * self.u0 ** 2 * self.C_Mds / self._m

    def initialize(self, context):
        self._cache = None

    def output(self, t, x, u):
        hit = self._cache_hit(t, x, u)
        if hit is not None:
            return hit
        res = self._command(x, u)
        if self._integral:  # update() reads the command of the same sample
            self._cache = (t, x, tuple(u), res)
        return res

    def _command(self, x, u):
        ops = self.ops
        theta, q = u[2], u[3]
        sg = self._sigma
        s, e, e_dot, _, q_d = self._surface(self.Kp, self.Ki, self.Kd, u,
                                            x[0] if self._integral else None)
        sn = ops.sin(theta)
        # S' = 0 solved for delta with the nominal model (sg = -1 gives the docstring's form)
        if self.feedforward:
            rate = self.Kp * self._limited_rate(e, e_dot)
            if self._integral:   # the integral's rate, gated on |e| < e_int
                rate = rate + self.K_int * self._integral_gate(e) * e
            u_eq = -(self._m * (rate + sg * self.Ki * (q - q_d))
                     + sg * self.Kd * (self.B_zCB * sn + self.C_Mq * self.u0 * q)) \
                / (sg * self.Kd * self.u0 ** 2 * self.C_Mds)
        else:   # the paper preset's expression, unchanged while e_max is inf
            kp_rate = self.Kp * self.u0 * sn if self._linear else \
                -self.Kp * self._limited_rate(e, -self.u0 * sn)
            if self._integral:
                kp_rate = kp_rate - self.K_int * self._integral_gate(e) * e
            u_eq = (self._m * (kp_rate - sg * self.Ki * q)
                    - sg * self.Kd * (self.B_zCB * sn + self.C_Mq * self.u0 * q)) \
                / (sg * self.Kd * self.u0 ** 2 * self.C_Mds)
        u_fe = self._reaching_gain(s) * self.switch(s, ops)
        return (u_eq + u_fe, s, u_eq, u_fe)

    def update(self, t, x, u):
        if not self._integral:
            return ()
        e = u[1] - u[0]
        return (x[0] + self.period * self._integral_gate(e, self.output(t, x, u)[0]) * e,)


__all__ = ["ANFSMC", "FSMC", "CONVENTION", "PAPER_CONVENTION", "PRESETS"]
