"""Blocks with C functions of their own (blocks/core/compile/c_extern.py), FMU-free.

A first-order lag written twice: in Python (the Python backend, and the C
backend's callback) and as two C functions the C loop calls. References: the
Python backend and the closed form of the lag's step response.
"""
from __future__ import annotations

import ctypes

import numpy as np
import pytest

from blocks.core import Diagram, Simulator
from blocks.core.compile import c_compiler
from blocks.core.compile.c_extern import CExtern
from blocks.core.model.block import Block
from blocks.std.sources import Constant
from blocks.std.math import Gain

SOURCE = r"""
#include <stdint.h>
/* ctx: k, then 1 if the block has its echo output */
int lag_der(void *ctx, int64_t lane, double t, const double *x, const double *u, double *dx) {
  const double *c = (const double *)ctx; (void)t; (void)lane;
  dx[0] = c[0] * (u[0] - x[0]);
  return 0;
}
int lag_out(void *ctx, int64_t lane, double t, const double *x, const double *u, double *y) {
  const double *c = (const double *)ctx; (void)lane; (void)t;
  y[0] = x[0];
  if (c[1] != 0.0) y[1] = u[0];
  return x[0] > 0.9;  /* a failure, to be reported */
}
"""


@pytest.fixture(autouse=True)
def cache(tmp_path, monkeypatch):
    monkeypatch.setenv("DIVESIM_CACHE_DIR", str(tmp_path / "cache"))


class Lag(Block):
    """dx/dt = k (u - x); outputs x and, with ``echo``, u (direct feedthrough from u)."""
    type_name = "test_c_lag"
    params = {}
    c_form = False  # Python-only unless its C functions are used

    def __init__(self, name, k=2.0, echo=False):
        self.k, self.echo = k, echo
        super().__init__(name)

    def setup(self):
        self.declare_input("u")
        self.declare_input("v")
        self.declare_output("x", feedthrough=False)
        if self.echo:
            self.declare_output("echo", feedthrough=("u",))
        self.declare_continuous_state(("x",), (0.0,))

    def derivatives(self, t, x, u):
        return (self.k * (u[0] - x[0]),)

    def output(self, t, x, u):
        return (x[0], u[0]) if self.echo else (x[0],)

    def c_extern(self):
        lib, _ = c_compiler.load(SOURCE)
        k = (ctypes.c_double * 2)(self.k, 1.0 if self.echo else 0.0)

        def error():
            return RuntimeError(f"block '{self.name}': past 0.9")
        addr = [ctypes.cast(f, ctypes.c_void_p).value for f in (lib.lag_der, lib.lag_out)]
        return CExtern(addr[0], ctypes.addressof(k), error, keep=(lib, k), output=addr[1])


def diagram(lag, feedback=False, v_from_u=False):
    d = Diagram("lag")
    d.add(Constant("one", value=1.0))
    d.add(lag)
    d.connect("one.y", "lag.u")
    if feedback:  # v is computed from the lag's own output, after it
        d.add(Gain("g", k=0.5))
        d.connect("lag.x", "g.u")
        d.connect("g.y", "lag.v")
    elif v_from_u:
        d.connect("one.y", "lag.v")
    else:
        d.add(Constant("zero", value=0.0))
        d.connect("zero.y", "lag.v")
    return d


def both(d, t_end=1.0):
    out = []
    for backend in ("python", "c"):
        sim = Simulator(d, 0.01, t_end, "rk4", backend=backend)
        out.append(sim.run())
    return out, sim


def test_the_c_functions_are_called_and_agree():
    (py, c), sim = both(diagram(Lag("lag")))
    assert sim.c_python_only == {}
    np.testing.assert_array_equal(c["lag.x"], py["lag.x"])  # the same arithmetic
    np.testing.assert_allclose(c["lag.x"], 1 - np.exp(-2.0 * c.t), atol=1e-8)  # RK4, h = 0.01
    # with an output that needs its input u: u is passed where it is computed
    (py, c), sim = both(diagram(Lag("lag", echo=True), v_from_u=True))
    assert sim.c_python_only == {}, sim.c_python_only
    np.testing.assert_array_equal(c["lag.echo"], np.ones_like(c.t))
    np.testing.assert_array_equal(c["lag.x"], py["lag.x"])


def test_a_failing_c_function_raises_its_error():
    with pytest.raises(RuntimeError, match="block 'lag': past 0.9"):
        Simulator(diagram(Lag("lag")), 0.01, 3.0, "rk4", backend="c").run()


def test_inputs_computed_after_the_outputs_fall_back_to_the_callback():
    (py, c), sim = both(diagram(Lag("lag", echo=True), feedback=True))
    assert "not computed where its outputs are" in sim.c_python_only["lag"]
    np.testing.assert_array_equal(c["lag.x"], py["lag.x"])


def test_a_block_called_back_gets_no_c_function_slot():
    (py, c), sim = both(diagram(Lag("lag", echo=True), feedback=True))
    gen = sim._c_prepared.gen
    assert gen.externs == [] and "lag" in sim.c_python_only
    assert "EXF[" not in gen.source  # its own C functions are not called: the callback is
