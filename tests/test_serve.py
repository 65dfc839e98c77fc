"""divesim serve (issue 25) without a browser: the command line (port taken, trust gate),
the token, and the server surviving bad requests. The page itself: test_serve_browser.py."""
from __future__ import annotations

import json
import os
import socket
import subprocess
import sys
import threading
import urllib.error
import urllib.request
from pathlib import Path

import numpy as np
import pytest

from blocks.app.serve.server import App, make_server
from blocks.app.serve.session import Session
from blocks.core.errors import UserError

REPO = Path(__file__).resolve().parents[1]
DIVE = REPO / "diagrams" / "anfsmc_dive_5m.yaml"


def divesim(*args, cwd):
    env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "PYTHONPATH": str(REPO),
           "HOME": str(cwd), "XDG_CONFIG_HOME": str(Path(cwd) / "cfg"), "DIVESIM_CACHE": "off"}
    return subprocess.run([sys.executable, "-m", "blocks", *map(str, args)], cwd=cwd, env=env,
                          capture_output=True, text=True, timeout=120)


def test_a_taken_port_is_a_clear_error_with_exit_2(tmp_path):
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        s.listen()
        port = s.getsockname()[1]
        r = divesim("serve", DIVE, "--port", port, "--no-browser", cwd=tmp_path)
    assert r.returncode == 2, r.stderr
    assert f"port {port} on 127.0.0.1 is already in use" in r.stderr and "--port" in r.stderr
    assert "Traceback" not in r.stderr


def test_imports_need_the_same_opt_in_as_run(tmp_path):
    (tmp_path / "mark.py").write_text("open(__file__ + '.ran', 'w').close()\n")
    (tmp_path / "d.yaml").write_text("imports: [mark.py]\nblocks:\n  s: {type: step}\n"
                                     "wires: []\nsimulation: {t_end: 0.1, dt: 0.01}\n")
    run = divesim("run", "d.yaml", cwd=tmp_path)
    serve = divesim("serve", "d.yaml", "--no-browser", "--port", "0", cwd=tmp_path)
    assert run.returncode == serve.returncode == 2
    assert serve.stderr == run.stderr and "--allow-imports" in serve.stderr
    assert not (tmp_path / "mark.py.ran").exists()


@pytest.fixture
def server(tmp_path):
    app = App(Session(str(DIVE)), tmp_path / "saved")
    srv = make_server(app, "127.0.0.1", 0)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    yield app, f"http://127.0.0.1:{srv.server_address[1]}"
    srv.shutdown()
    srv.server_close()


def _get(url):
    try:
        with urllib.request.urlopen(url, timeout=30) as r:
            return r.status, r.read()
    except urllib.error.HTTPError as exc:
        return exc.code, exc.read()


def _post(url, body: bytes):
    req = urllib.request.Request(url, data=body, method="POST")
    try:
        with urllib.request.urlopen(req, timeout=60) as r:
            return json.loads(r.read())
    except urllib.error.HTTPError as exc:
        assert exc.code == 400
        return json.loads(exc.read())


def test_every_address_needs_the_token(server):
    app, base = server
    for path in ("/", "/api/info", "/static/app.js", "/static/uPlot.iife.min.js"):
        assert _get(base + path)[0] == 403
        assert _get(base + path + "?token=wrong")[0] == 403
        assert _get(f"{base}{path}?token={app.token}")[0] == 200
    assert _get(f"{base}/static/..%2fserver.py?token={app.token}")[0] == 404


def test_bad_requests_are_answered_and_the_server_goes_on(server):
    app, base = server
    tok = f"?token={app.token}"
    assert "error" in _post(f"{base}/api/run{tok}", b"not json")
    assert "changes" in _post(f"{base}/api/run{tok}", b'{"changes": 5}')["error"]
    bad = _post(f"{base}/api/run{tok}", b'{"changes": ["nosuch.k=1"]}')
    assert bad["state"] == "error" and "no block named 'nosuch'" in bad["error"]
    assert "nothing to save" in _post(f"{base}/api/save{tok}", b'{"changes": []}')["error"]
    ok = _post(f"{base}/api/run{tok}", b'{"changes": []}')
    while ok["state"] == "running":
        ok = json.loads(_get(f"{base}/api/job{tok}&id={ok['job']}&wait=1")[1])
    assert ok["state"] == "done" and len(ok["result"]["t"]) == 3001


def test_a_newer_run_cancels_the_older_one(server):
    app, _ = server
    first = app.submit("run", {"changes": ["ctrl.Kp=45"]})
    second = app.submit("run", {"changes": ["ctrl.Kp=50"]})
    first.done.wait(60)
    second.done.wait(60)
    assert first.cancel.is_set() and first.state in ("cancelled", "done")
    assert second.state == "done" and not second.cancel.is_set()


def test_the_c_backend_gives_the_metrics_of_run_backend_c(tmp_path, capsys):
    from blocks.app.serve.session import rerun
    from blocks.cli import main as cli
    got = rerun(Session(str(DIVE), backend="c"), ["ctrl.Kp=45"])
    assert cli(["run", str(DIVE), "--backend", "c", "--set", "ctrl.Kp=45", "--out",
                str(tmp_path), "--no-progress"]) == 0
    expected = json.loads((tmp_path / "anfsmc_dive_5m.json").read_text())["metrics"]
    assert got["metrics"] == pytest.approx(expected, rel=1e-12, abs=0)


@pytest.mark.parametrize("backend", ["python", "c"])
def test_changes_keep_the_simulator_and_give_a_new_loads_values(backend, tmp_path):
    """A sequence of changes as the page sends them (every change from the file each
    time): the kept simulator's values equal a new load's with the same --set."""
    from blocks.app.runner import simulator_for
    from blocks.app.serve.session import rerun
    from blocks.core.load.loader import load
    base = ["simulation.t_end=3"]
    session = Session(str(DIVE), base=base, backend=backend)
    # Kp_min and Kp_max follow Kp unless given; Kp=25 is below the preset Kp's Kp_min
    steps = [["ctrl.Kp=45"], ["ctrl.Kp=45", "ctrl.d=0.3"], ["ctrl.d=0.3"], [],
             ["ctrl.Kd=14", "plant.u0=1.6"], ["ctrl.Kp_max=130"], ["ctrl.Kp=25"]]
    for changes in steps:
        got = rerun(session, changes)
        df = load(DIVE, base + changes)
        df.simulation["backend"] = backend
        ref = simulator_for(df).run(seed=int(df.simulation["seed"]))
        for name, values in got["signals"].items():
            np.testing.assert_array_equal(np.array(values, dtype=float), ref.signals[name])
    assert session.reloads == 1  # one simulator for all of them
    rerun(session, ["simulation.t_end=2"])
    assert session.reloads == 2  # not a block parameter: loaded again
    with pytest.raises(UserError) as err:
        rerun(session, ["ctrl.Kd=fast"])
    with pytest.raises(UserError) as cli_err:
        load(DIVE, base + ["ctrl.Kd=fast"])
    assert str(err.value) == str(cli_err.value)


def test_a_change_of_structure_loads_again():
    from blocks.app.serve.session import rerun
    from blocks.core.load.loader import load
    from blocks.core.run.simulator import Simulator
    small = Path(__file__).parent / "data" / "small.yaml"
    session = Session(str(small))
    rerun(session, ["k.k=3"])
    got = rerun(session, ["k.k=3", "g.den=[1, 2, 1]"])  # a second order: one state more
    assert session.reloads == 2
    df = load(small, ["k.k=3", "g.den=[1, 2, 1]"])
    ref = Simulator(df.diagram, 0.01, 1.0).run(seed=0)
    assert got["signals"]
    for name, values in got["signals"].items():
        np.testing.assert_array_equal(np.array(values, dtype=float), ref[name])


NAMED = """\
parameters: {K: 2.0, Ki: K/10, lim: 1.5}
blocks:
  r: {type: step, final: 1.0}
  e: {type: sum, signs: "+-"}
  pi: {type: pid, kp: K, ki: Ki}
  sat: {type: saturation, lower: -lim, upper: lim}
  g: {type: transfer_fcn, num: [1.0], den: [1.0, 1.0]}
wires: [r.y -> e.u1, g.y -> e.u2, e.y -> pi.e, pi.y -> sat.u, sat.y -> g.u]
simulation: {t_end: 2, dt: 0.01}
outputs:
  plot:
    - {title: loop, signals: [g.y, sat.y]}
"""


@pytest.mark.parametrize("backend", ["python", "c"])
def test_named_parameters_keep_the_simulator(backend, tmp_path):
    """params.NAME changes (with expressions of other parameters and of blocks using
    them) keep the simulator too; each answer equals a new load's with the same --set."""
    from blocks.app.runner import simulator_for
    from blocks.app.serve.session import rerun
    from blocks.core.load.loader import load
    f = tmp_path / "named.yaml"
    f.write_text(NAMED)
    session = Session(str(f), backend=backend)
    steps = [["params.K=3"], ["params.K=3", "sat.upper=1.8"], ["sat.upper=1.8"],
             ["params.lim=0.5", "g.num=[2.0]"], [], ["pi.kp=1"]]
    previous = None
    for changes in steps:
        got = rerun(session, changes)
        df = load(f, changes)
        df.simulation["backend"] = backend
        ref = simulator_for(df).run(seed=0)
        for name, values in got["signals"].items():
            np.testing.assert_array_equal(np.array(values, dtype=float), ref.signals[name])
        assert got["signals"] != previous
        previous = got["signals"]
    assert session.reloads == 1
    with pytest.raises(UserError) as err:
        rerun(session, ["params.K=fast"])
    with pytest.raises(UserError) as cli_err:
        load(f, ["params.K=fast"])
    assert str(err.value) == str(cli_err.value)


def test_the_printed_address_opens_the_page(tmp_path):
    env = {"PATH": os.environ.get("PATH", "/usr/bin:/bin"), "PYTHONPATH": str(REPO),
           "HOME": str(tmp_path), "XDG_CONFIG_HOME": str(tmp_path / "cfg")}
    proc = subprocess.Popen([sys.executable, "-m", "blocks", "serve", str(DIVE), "--port", "0",
                             "--no-browser"], cwd=tmp_path, env=env, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        lines = [proc.stdout.readline() for _ in range(2)]
        url = lines[1].strip()
        assert url.startswith("http://127.0.0.1:") and "/?token=" in url, lines
        status, page = _get(url)
        assert status == 200 and b"/static/app.js" in page
        assert _get(url.split("?")[0])[0] == 403
    finally:
        proc.terminate()
        proc.wait(timeout=30)


def test_a_variable_step_diagram_runs_a_change_as_a_new_load():
    """A variable-step simulator has no set_parameters: a change is a new load and run
    (it was an AttributeError, 'internal error')."""
    from blocks.app.runner import simulator_for
    from blocks.app.serve.session import rerun
    from blocks.core.load.loader import load
    thermostat = REPO / "examples" / "events" / "thermostat.yaml"
    session = Session(str(thermostat), base=["simulation.t_end=30"])
    for changes in ([], ["room.num=[25.0]"], []):
        got = rerun(session, changes)
        df = load(thermostat, ["simulation.t_end=30"] + changes)
        ref = simulator_for(df).run(seed=int(df.simulation["seed"]))
        assert got["signals"]
        for name, values in got["signals"].items():
            np.testing.assert_array_equal(np.array(values, dtype=float), ref.signals[name])
