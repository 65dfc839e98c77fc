"""Fault suite, values: NaN, inf and overflowing numbers for every parameter kind and setting."""
from __future__ import annotations

import math
import re
from pathlib import Path

import numpy as np
import pytest

from blocks.core.model.block import REGISTRY
from blocks.core.errors import ParamError, UserError
from blocks.app.runner import CHECKS, run_checks
from blocks.core.load.loader import load

REPO = Path(__file__).resolve().parents[1]
DIVE = REPO / "diagrams" / "anfsmc_dive_5m.yaml"
SMALL = REPO / "tests" / "data" / "small.yaml"
NUMERIC = ("float", "int", "floats", "matrix")
BAD = {"nan": math.nan, "inf": math.inf, "-inf": -math.inf}


def numeric_params():
    """(type, parameter) for every numeric parameter of every block that builds by default."""
    out = []
    for name, cls in sorted(REGISTRY.items()):
        try:
            cls("x")
        except UserError:  # needs a parameter to be built (an FMU path)
            continue
        out.extend((name, key) for key, spec in cls.params.items() if spec.kind in NUMERIC)
    return out


def value_for(kind: str, v: float):
    return {"float": v, "int": v, "floats": [v], "matrix": [[v]]}[kind]


def test_every_numeric_parameter_rejects_nan_and_inf_unless_declared():
    """Every numeric parameter of every block type, three bad values each."""
    trials = accepted = 0
    for type_name, key in numeric_params():
        cls = REGISTRY[type_name]
        spec = cls.params[key]
        for label, v in BAD.items():
            trials += 1
            value = value_for(spec.kind, v)
            if spec.allow_inf and spec.kind == "float" and label != "nan":
                try:  # declared: inf is a missing bound (it may still violate the range)
                    cls("x", **{key: value})
                    accepted += 1
                except UserError as exc:  # e.g. lower = inf > upper
                    assert "must be finite" not in str(exc)
                continue
            with pytest.raises(ParamError) as info:
                cls("x", **{key: value})
            text = str(info.value)
            assert f"'{key}'" in text and ("finite" in text or "NaN" in text
                                           or "integer" in text), text
    print(f"{trials} parameter/value trials over {len(numeric_params())} numeric parameters; "
          f"{accepted} inf values accepted where declared")
    assert trials > 200 and accepted >= 4


def test_the_bounds_that_may_be_absent_are_the_limits():
    declared = sorted(f"{t}.{k}" for t, cls in REGISTRY.items()
                      for k, spec in cls.params.items() if spec.allow_inf)
    # e_max: the depth-error limit of the sliding surface (inf: the paper's linear surface);
    # e_knee, theta_max: the braking curve's knee and the glide-pitch limit (inf: none)
    assert declared == ["anfsmc.e_knee", "anfsmc.e_max", "anfsmc.phi", "anfsmc.theta_max",
                        "discrete_pid.lower", "discrete_pid.upper",
                        "fsmc.e_knee", "fsmc.e_max", "fsmc.theta_max",
                        "rate_limiter.falling", "rate_limiter.rising",
                        "reference_model.accel_max", "reference_model.rate_max",
                        "saturation.lower", "saturation.upper"]


def test_every_default_is_accepted():
    for name, cls in REGISTRY.items():
        for key, spec in cls.params.items():
            if isinstance(spec.default, float) and math.isinf(spec.default):
                assert spec.allow_inf, f"{name}.{key}: an inf default must be declared"


def test_batch_variants_with_inf_are_rejected():
    gain = REGISTRY["gain"]
    with pytest.raises(ParamError, match="must be finite"):
        gain("g", k=np.array([1.0, math.inf]))


@pytest.mark.parametrize("text", [".inf", "-.inf", ".nan", "1e400", "-1e400", "inf",
                                  "10" * 200])
def test_yaml_and_set_values_name_the_file_line(cli, text, tmp_path):
    code, _, err = cli("run", DIVE, "--set", f"plant.k_B={text}", "--out", tmp_path / "o")
    assert code == 2 and "Traceback" not in err
    assert (f"{DIVE}:" in err or "--set 'plant.k_B=" in err) and "'k_B'" in err
    assert not (tmp_path / "o").exists()


@pytest.mark.parametrize("key,text", [
    ("t_end", ".inf"), ("t_end", ".nan"), ("t_end", "1e400"), ("dt", "1e-400"),
    ("dt", ".nan"), ("dt", "-.inf"), ("log_every", ".inf"), ("seed", ".inf"),
    ("seed", "1e400"), ("seed", "-1"), ("dt", "1e-300"), ("t_end", "1e300"),
])
def test_simulation_settings(cli, key, text, tmp_path):
    code, _, err = cli("run", SMALL, "--set", f"simulation.{key}={text}", "--out", tmp_path / "o")
    assert code == 2 and "Traceback" not in err, err
    assert key in err or "steps" in err
    assert not list(tmp_path.rglob("*.json"))


@pytest.mark.parametrize("text", [".inf", "1e400", "1e13", "1e-9"])
def test_sample_periods_in_steps_are_guarded(cli, text, tmp_path):
    """inf and 1e400 used to end in OverflowError; a period of 1e13 s is 1e16 steps."""
    code, _, err = cli("check", DIVE, "--set", f"ctrl.period={text}")
    assert code == 2 and "Traceback" not in err and "period" in err, err


def test_an_initial_depth_of_1e308_names_the_block_and_port_at_t0(cli, tmp_path):
    # the linear surface: Kp (z - z_d) overflows (the tuned e_max limits the depth error,
    # so that a vehicle at 1e308 m just glides up at a finite pitch)
    code, _, err = cli("run", DIVE, "--set", "plant.z0=1e308", "--set", "ctrl.e_max=inf",
                       "--out", tmp_path / "o", "--no-progress")
    assert code == 1 and "Traceback" not in err
    # the first bad value is named: the plant's depth itself, or what it makes of ctrl.u
    assert "at t = 0 s" in err and re.search(r"'(plant\.z|ctrl\.\w+)'", err), err
    assert not list(tmp_path.rglob("*.json"))


def test_a_saturation_without_an_upper_bound_runs(cli, tmp_path):
    code, _, err = cli("run", DIVE, "--set", "stern.upper=.inf", "--set", "stern.lower=-inf",
                       "--set", "simulation.t_end=1", "--out", tmp_path / "o", "--no-progress")
    assert code == 0, err
    code, text, _ = cli("blocks", "saturation")
    assert "inf allowed" in text


@pytest.mark.parametrize("setting", ["plant.k_B=1e300", "plant.theta0=1e300",
                                     "plant.k_Mq=1e-300", "plant.k_Mds=0", "plant.z0=1e300"])
def test_checks_survive_strange_values(cli, setting):
    code, text, err = cli("check", DIVE, "--set", setting)
    assert code == 0 and "Traceback" not in err + text


def test_a_check_that_crashes_reports_cannot_check_and_the_others_go_on(monkeypatch):
    def exploding(df, report):
        """the exploding check."""
        raise OverflowError("math range error")
    monkeypatch.setattr("blocks.app.runner.CHECKS", [exploding] + list(CHECKS))
    report = run_checks(load(DIVE))
    assert "cannot check: the exploding check: OverflowError: math range error" in \
        report.warnings
    assert report.notes  # the real checks still ran


@pytest.mark.parametrize("args", [["--block", "plant", "--at", "theta=inf"],
                                  ["--block", "plant", "--at", "theta=1e308,z=1e308"],
                                  ["--set", "plant.k_B=1e300"],
                                  ["--block", "plant", "--at", "q=1e300"]])
def test_linearize_never_crashes(cli, args):
    code, _, err = cli("linearize", DIVE, *args)
    assert code in (0, 2) and "Traceback" not in err, err


@pytest.mark.parametrize("text", ["u0=inf", "u0=1e400", "h_int=-inf", {"u0": math.nan}])
def test_fmu_start_values_must_be_finite(text):
    from fmu.start_values import parse_start_values
    with pytest.raises(ValueError, match="must be finite"):
        parse_start_values(text)
    assert parse_start_values("u0=1.8, flag=true") == {"u0": 1.8, "flag": True}
