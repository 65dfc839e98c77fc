"""One sample of the FSMC with integral action: its update reads the command of the
same sample (the output is not computed twice, and never taken from another input).

Reference: the conditional integration written out here,
xi' = xi + T e [|e| < e_int] [|u| < u_max].
"""
from __future__ import annotations

import blocks.std  # noqa: F401  (registers the std blocks)
from blocks.auv.controllers import FSMC


def _next_xi(blk, xi, e, u_cmd):
    runs = abs(e) < blk.e_int and abs(u_cmd) < blk.u_max
    return xi + blk.period * e * (1.0 if runs else 0.0)


def test_fsmc_update_gates_the_integral_on_the_command_of_its_own_input():
    e = 0.001  # inside the tuned preset's e_int
    calm = (0.0, e, 0.0, 0.0, 0.0, 0.0)      # a small command: the integral runs
    pitched = (0.0, e, 0.0, 1.0, 0.0, 0.0)   # q = 1 rad/s: a command beyond u_max
    fresh = FSMC("c")
    assert fresh.K_int > 0.0 and abs(e) < fresh.e_int
    x = (0.0,)
    u_calm = FSMC("c").output(0.0, x, calm)[0]
    u_pitched = FSMC("c").output(0.0, x, pitched)[0]
    assert abs(u_calm) < fresh.u_max < abs(u_pitched)

    blk = FSMC("c")
    assert blk.output(0.0, x, calm)[0] == u_calm
    # the same t and x but another input: the command of that input, not the last one
    assert blk.update(0.0, x, pitched) == (_next_xi(blk, x[0], e, u_pitched),)
    assert blk.update(0.0, x, pitched)[0] == x[0]  # beyond u_max: held
    blk.output(0.0, x, calm)
    assert blk.update(0.0, x, calm) == (_next_xi(blk, x[0], e, u_calm),)
    assert blk.update(0.0, x, calm)[0] != x[0]
