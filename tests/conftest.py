"""Shared helpers for the divesim tests (kept small on purpose)."""
from __future__ import annotations

import os
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
# Test the tree these tests live in, whatever the editable install points at.
if str(REPO) not in sys.path:
    sys.path.insert(0, str(REPO))

# Runs in the suite do not share the user's check and fuzzy caches (a report
# cached by one test would change another's output); tests of the caches turn
# them on in a folder of their own.
os.environ["DIVESIM_CACHE"] = "off"

import blocks  # noqa: E402,F401  (registers every block type)


@pytest.fixture
def repo() -> Path:
    return REPO


@pytest.fixture
def cli(capsys):
    """Run ``blocks.cli.main(argv)``; return (exit code, stdout, stderr)."""
    from blocks.cli import main

    def run(*argv):
        try:
            code = main([str(a) for a in argv])
        except SystemExit as exc:  # argparse exits on a bad option
            code = exc.code
        out, err = capsys.readouterr()
        return code, out, err
    return run


# ---------------------------------------------------------------- exported FMUs
HOST_C = r"""
/* A bare FMI co-simulation host: dlopen the binary, hold inputs, step, print outputs.
 * Compiled for FMI 2.0, or for FMI 3.0 with -DFMI3. */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#ifdef FMI3
#include "fmi3FunctionTypes.h"
#else
#include "fmi2FunctionTypes.h"
#endif

#define LOAD(f) f##TYPE *f = (f##TYPE *)dlsym(lib, #f); \
    if (!f) { fprintf(stderr, "missing %s\n", #f); return 2; }

/* host SO TOKEN DT STEPS NIN VR VALUE ... NOUT VR ...: the outputs after the last step */
int main(int argc, char **argv) {
    unsigned int vr[64];
    double value[64], t = 0.0, dt;
    int nin, nout, k, steps, a = 6;
    void *lib;
    if (argc < 7) return 2;
    lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    dt = atof(argv[3]);
    steps = atoi(argv[4]);
    nin = atoi(argv[5]);
    for (k = 0; k < nin; k++) {
        vr[k] = (unsigned int)atol(argv[a++]);
        value[k] = atof(argv[a++]);
    }
    {
#ifdef FMI3
    fmi3Instance c;
    fmi3Boolean event, terminate, early;
    fmi3Float64 last;
    LOAD(fmi3InstantiateCoSimulation) LOAD(fmi3EnterInitializationMode)
    LOAD(fmi3ExitInitializationMode) LOAD(fmi3SetFloat64) LOAD(fmi3GetFloat64) LOAD(fmi3DoStep)
    LOAD(fmi3Terminate) LOAD(fmi3FreeInstance)
    c = fmi3InstantiateCoSimulation("host", argv[2], NULL, fmi3False, fmi3False, fmi3False,
                                    fmi3False, NULL, 0, NULL, NULL, NULL);
    if (!c) return 3;
    if (fmi3EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0) != fmi3OK) return 4;
    if (nin && fmi3SetFloat64(c, vr, (size_t)nin, value, (size_t)nin) != fmi3OK) return 4;
    if (fmi3ExitInitializationMode(c) != fmi3OK) return 4;
    for (k = 0; k < steps; k++) {
        if (fmi3DoStep(c, t, dt, fmi3True, &event, &terminate, &early, &last) != fmi3OK)
            return 5;
        t = (k + 1) * dt;
    }
    nout = atoi(argv[a++]);
    for (k = 0; k < nout; k++) vr[k] = (unsigned int)atol(argv[a++]);
    if (fmi3GetFloat64(c, vr, (size_t)nout, value, (size_t)nout) != fmi3OK) return 6;
    fmi3Terminate(c);
    fmi3FreeInstance(c);
#else
    fmi2CallbackFunctions cb = {NULL, calloc, free, NULL, NULL};
    fmi2Component c;
    LOAD(fmi2Instantiate) LOAD(fmi2SetupExperiment) LOAD(fmi2EnterInitializationMode)
    LOAD(fmi2ExitInitializationMode) LOAD(fmi2SetReal) LOAD(fmi2GetReal) LOAD(fmi2DoStep)
    LOAD(fmi2Terminate) LOAD(fmi2FreeInstance)
    c = fmi2Instantiate("host", fmi2CoSimulation, argv[2], "", &cb, fmi2False, fmi2False);
    if (!c) return 3;
    if (fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK) return 4;
    if (fmi2EnterInitializationMode(c) != fmi2OK) return 4;
    if (nin && fmi2SetReal(c, vr, (size_t)nin, value) != fmi2OK) return 4;
    if (fmi2ExitInitializationMode(c) != fmi2OK) return 4;
    for (k = 0; k < steps; k++) {
        if (fmi2DoStep(c, t, dt, fmi2True) != fmi2OK) return 5;
        t = (k + 1) * dt;
    }
    nout = atoi(argv[a++]);
    for (k = 0; k < nout; k++) vr[k] = (unsigned int)atol(argv[a++]);
    if (fmi2GetReal(c, vr, (size_t)nout, value) != fmi2OK) return 6;
    fmi2Terminate(c);
    fmi2FreeInstance(c);
#endif
    }
    for (k = 0; k < nout; k++) printf("%.17g\n", value[k]);
    dlclose(lib);
    return 0;
}
"""


@pytest.fixture(scope="module")
def private_c_cache(tmp_path_factory):
    """A module's own C cache folder (``DIVESIM_CACHE_DIR``), apart from the user's."""
    mp = pytest.MonkeyPatch()
    mp.setenv("DIVESIM_CACHE_DIR", str(tmp_path_factory.mktemp("ccache")))
    yield
    mp.undo()


@pytest.fixture(scope="session")
def c_host(tmp_path_factory):
    """Bare C hosts compiled with gcc (no Python at run time), by FMI version; see HOST_C."""
    import subprocess
    from fmu.package import fmi_headers_dir
    tmp = tmp_path_factory.mktemp("host")
    (tmp / "host.c").write_text(HOST_C)
    hosts = {}
    for version, flags in (("2.0", []), ("3.0", ["-DFMI3"])):
        exe = tmp / f"host{version[0]}"
        subprocess.run(["gcc", "-std=c99", "-Wall", "-Wextra", "-Werror", *flags, "-o", str(exe),
                        str(tmp / "host.c"), f"-I{fmi_headers_dir()}", "-ldl"],
                       check=True, capture_output=True, text=True)
        hosts[version] = exe
    return hosts


def check_exported_fmu(fmu, hosts, inputs: dict, outputs: list, steps: int, dt: float):
    """Every check an exported FMU must pass; returns fmpy's final outputs.

    ``fmpy validate`` and fmu-manipulation-toolbox's ``-check`` find nothing;
    held ``inputs`` over ``steps`` steps of ``dt``: libcosim (FMI 2.0 only:
    libcosimpy 0.0.6 crashes loading an FMI 3.0 FMU) and the bare C host
    give fmpy's outputs at the end to 1e-12 (relative).
    """
    import subprocess
    import tempfile
    import zipfile

    import numpy as np
    from fmpy import read_model_description, simulate_fmu
    from fmpy.validation import validate_fmu
    fmu = str(fmu)
    assert validate_fmu(fmu) == []
    check = subprocess.run(
        [sys.executable, "-c", "import sys; from fmu_manipulation_toolbox.cli.fmutool import "
         "fmutool; sys.argv[0] = 'fmutool'; fmutool()", "-input", fmu, "-check"],
        capture_output=True, text=True, timeout=120)
    assert check.returncode == 0, check.stdout + check.stderr
    assert "No semantic error" in check.stdout + check.stderr
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    ref = simulate_fmu(fmu, stop_time=steps * dt, step_size=dt, output_interval=dt,
                       start_values=inputs, output=outputs)
    want = np.array([ref[n][-1] for n in outputs])
    assert abs(ref["time"][-1] - steps * dt) < 1e-9
    version = md.fmiVersion
    if version == "2.0":
        _libcosim_check(fmu, vr, inputs, outputs, steps, dt, want)
    # the bare C host
    with tempfile.TemporaryDirectory() as unzip:
        zipfile.ZipFile(fmu).extractall(unzip)
        platform = "linux64" if version == "2.0" else "x86_64-linux"
        so = Path(unzip, "binaries", platform, md.coSimulation.modelIdentifier + ".so")
        token = md.guid if version == "2.0" else md.instantiationToken
        argv = [str(hosts[version]), str(so), token, repr(dt), str(steps), str(len(inputs))]
        for name, value in inputs.items():
            argv += [str(vr[name]), repr(float(value))]
        argv += [str(len(outputs))] + [str(vr[n]) for n in outputs]
        run = subprocess.run(argv, capture_output=True, text=True, timeout=60,
                             env={"PATH": "/usr/bin:/bin"})
    assert run.returncode == 0, run.stdout + run.stderr
    np.testing.assert_allclose([float(x) for x in run.stdout.split()], want, rtol=1e-12,
                               atol=1e-300)
    return want


def _libcosim_check(fmu, vr, inputs, outputs, steps, dt, want):
    import numpy as np
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave
    log_output_level(CosimLogLevel.ERROR)
    step_ns = round(dt * 1e9)
    ex = CosimExecution.from_step_size(step_size=step_ns)
    i = ex.add_local_slave(CosimLocalSlave(fmu_path=fmu, instance_name="x"))
    obs = CosimObserver.create_last_value()
    ex.add_observer(obs)
    for name, value in inputs.items():
        assert ex.real_initial_value(i, vr[name], value)
    assert ex.simulate_until(target_time=steps * step_ns)
    got = obs.last_real_values(i, [vr[n] for n in outputs])
    np.testing.assert_allclose(got, want, rtol=1e-12, atol=1e-300)


@pytest.fixture(scope="session")
def fmu_checks(c_host):
    """``fmu_checks(fmu, inputs, outputs, steps, dt)``: :func:`check_exported_fmu`."""
    def run(fmu, inputs, outputs, steps, dt):
        return check_exported_fmu(fmu, c_host, inputs, outputs, steps, dt)
    return run
