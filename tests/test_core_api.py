"""The Python API builds the same diagram as the YAML file and gives the same log."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from blocks.auv.plant import AUVPlant
from blocks.core import Diagram, simulate
from blocks.core.load.loader import load
from blocks.std.math import Gain, Saturation, Sum
from blocks.std.sources import Constant, Step

DIVE = Path(__file__).resolve().parents[1] / "diagrams" / "pid_dive_5m.yaml"


def dive_in_code() -> Diagram:
    d = Diagram("pid_dive_5m")
    deg = math.pi / 180
    # added in a different order from the file: the result must not depend on it
    d.add(AUVPlant("plant", coefficients="printed"))
    d.add(Constant("dq", value=0.0))
    d.add(Saturation("stern", lower=-25 * deg, upper=25 * deg))
    d.add(Sum("cmd", signs="++"))
    d.add(Gain("rate_fb", k=0.5))
    d.add(Gain("pitch_ctrl", k=-2.0))
    d.add(Sum("pitch_err", signs="+-"))
    d.add(Saturation("pitch_limit", lower=-30 * deg, upper=30 * deg))
    d.add(Gain("depth_ctrl", k=-0.25))
    d.add(Sum("depth_err", signs="+-"))
    d.add(Step("ref", t_step=0.0, initial=0.0, final=5.0))
    for wire in ["ref.y -> depth_err.u1", "plant.z -> depth_err.u2", "depth_err.y -> depth_ctrl.u",
                 "depth_ctrl.y -> pitch_limit.u", "pitch_limit.y -> pitch_err.u1",
                 "plant.theta -> pitch_err.u2", "pitch_err.y -> pitch_ctrl.u",
                 "plant.q -> rate_fb.u", "pitch_ctrl.y -> cmd.u1", "rate_fb.y -> cmd.u2",
                 "cmd.y -> stern.u", "stern.y -> plant.delta", "dq.y -> plant.d_q"]:
        d.connect(*wire.split(" -> "))
    return d


def test_code_and_yaml_give_the_same_log():
    df = load(DIVE)
    sim = df.simulation
    assert (sim["t_end"], sim["dt"], sim["solver"], sim["log_every"]) == (40.0, 0.001, "rk4", 10)
    from_yaml = simulate(df.diagram, sim["t_end"], sim["dt"], sim["solver"],
                         log_every=sim["log_every"], seed=sim["seed"])
    from_code = simulate(dive_in_code(), 40.0, 0.001, "rk4", log_every=10, seed=0)
    assert sorted(from_code.names) == sorted(from_yaml.names)
    np.testing.assert_array_equal(from_code.t, from_yaml.t)
    for name in from_yaml.names:
        np.testing.assert_array_equal(from_code[name], from_yaml[name], err_msg=name)
    for name, block in df.diagram.blocks.items():
        assert block.param_values == dive_in_code().blocks[name].param_values, name
