"""divesim serve (issue 25) in a real browser: Debian's headless Chromium driven by
Playwright. The page's values are checked against the command line's (divesim run,
divesim linearize) and a closed form (the band); the screenshots of docs/serve.md are
taken here (``DIVESIM_SCREENSHOTS=docs/img python -m pytest tests/test_serve_browser.py``).
"""
from __future__ import annotations

import json
import math
import os
import re
import shutil
import threading
from pathlib import Path

import numpy as np
import pytest

from blocks.app.serve.server import App, make_server
from blocks.app.serve.session import Session
from blocks.cli import main as cli

REPO = Path(__file__).resolve().parents[1]
DIVE = REPO / "diagrams" / "anfsmc_dive_5m.yaml"
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run"]
GROW = """\
name: grow
parameters: {k: -1.0}
blocks:
  x: {type: integrator, initial: 1.0}
  g: {type: gain, k: k}
wires:
  - x.y -> g.u
  - g.y -> x.u
simulation: {t_end: 4, dt: 0.01, solver: rk4}
outputs:
  metrics:
    - {metric: iae, signal: x.y}
  plot:
    - {title: "x' = k x", signals: [x.y]}
"""


def chromium_path() -> str | None:
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    return None


@pytest.fixture(scope="module")
def browser():
    sync_api = pytest.importorskip("playwright.sync_api",
                                   reason="the browser tests need playwright (the test extra)")
    exe = chromium_path()
    if exe is None:
        reason = ("no chromium: install Debian's (apt-get install -y chromium; .ci/run does) "
                  "to run the browser tests")
        if os.environ.get("CI"):
            pytest.fail(reason)
        pytest.skip(reason)
    with sync_api.sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=exe, args=FLAGS)
        yield b
        b.close()


class Served:
    """A server of one diagram in this process, and a page of it."""

    def __init__(self, browser, path, tmp, backend=None, wait=True, out=None):
        self.app = App(Session(str(path), backend=backend), out or Path(tmp) / "saved")
        self.srv = make_server(self.app, "127.0.0.1", 0)
        threading.Thread(target=self.srv.serve_forever, daemon=True).start()
        self.url = f"http://127.0.0.1:{self.srv.server_address[1]}/?token={self.app.token}"
        self.page = browser.new_page(viewport={"width": 1400, "height": 1000})
        self.errors = []
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.goto(self.url)
        if wait:
            self.wait_runs(1)

    def runs(self) -> int:
        return int(self.page.evaluate("document.body.dataset.runs || 0"))

    def wait_runs(self, n):
        self.page.wait_for_function(f"(+document.body.dataset.runs || 0) >= {n}", timeout=60000)

    def metrics(self) -> dict:
        return self.page.evaluate("""() => Object.fromEntries([...document.querySelectorAll(
            '#metrics td[data-metric]')].map(td => [td.dataset.metric, Number(td.dataset.value)]))""")

    def plotted(self, panel: int, signal: str):
        """(x, y) of the current trace of ``signal`` in plot panel ``panel``, as drawn."""
        xy = self.page.evaluate(f"""() => {{ const u = window.divesim.plots['p{panel}'];
            const k = u._meta.indexOf({json.dumps(signal)}); return [u.data[0], u.data[k + 1]]; }}""")
        return np.array(xy[0], dtype=float), np.array(xy[1], dtype=float)

    def set_slider(self, key: str, value: str) -> str:
        """Move the slider of ``key`` to about ``value``; the value it took (its text)."""
        n = self.runs()
        slider = self.page.locator(f"input.slider[data-key='{key}']")
        slider.fill(value)
        self.wait_runs(n + 1)
        return slider.input_value()

    def close(self):
        self.page.close()
        self.srv.shutdown()
        self.srv.server_close()


def shoot(page, name: str, tmp: Path, selector: str | None = None) -> Path:
    """A screenshot (of ``selector``, or the page) into tmp, and into the folder
    ``DIVESIM_SCREENSHOTS`` names (docs/img for docs/serve.md)."""
    out = tmp / f"{name}.png"
    (page.locator(selector) if selector else page).screenshot(path=str(out))
    folder = os.environ.get("DIVESIM_SCREENSHOTS")
    if folder:
        Path(folder).mkdir(parents=True, exist_ok=True)
        shutil.copy(out, Path(folder) / out.name)
    assert out.stat().st_size > 1000
    return out


def cli_run(tmp: Path, path, *args) -> tuple[dict, dict]:
    """``divesim run PATH ARGS``: its metrics (JSON) and logged signals (NPZ)."""
    out = tmp / f"cli{len(list(tmp.glob('cli*')))}"
    assert cli(["run", str(path), "--out", str(out), "--no-progress", *args]) == 0
    meta = json.loads(next(out.glob("*.json")).read_text())
    with np.load(next(out.glob("*.npz"))) as z:
        return meta["metrics"], {k: z[k] for k in z.files}


@pytest.fixture(scope="module")
def dive(browser, tmp_path_factory):
    """The 5 m dive served as ``divesim serve diagrams/anfsmc_dive_5m.yaml`` would serve it
    from a folder holding a copy (relative paths, as the screenshots show them)."""
    here = tmp_path_factory.mktemp("dive")
    (here / "diagrams").mkdir()
    shutil.copy(DIVE, here / "diagrams")
    old = os.getcwd()
    os.chdir(here)
    try:
        s = Served(browser, "diagrams/anfsmc_dive_5m.yaml", here,
                   out=Path("results") / "anfsmc_dive_5m_serve")
        yield s
        s.close()
    finally:
        os.chdir(old)


def test_the_page_shows_the_diagram_plots_and_the_metrics_of_divesim_run(dive, tmp_path):
    page = dive.page
    assert page.title() == "divesim serve: anfsmc_dive_5m"
    assert page.locator("#diagram svg .hit").count() == 5
    assert page.locator("#plots .plot").count() == 5
    metrics, log = cli_run(tmp_path, DIVE)
    assert dive.metrics() == pytest.approx(metrics, rel=1e-12, abs=0)
    t, z = dive.plotted(0, "plant.z")
    np.testing.assert_array_equal(t, log["t"])
    np.testing.assert_array_equal(z, log["plant.z"])
    _, theta = dive.plotted(1, "plant.theta")  # panel 2 is drawn in degrees (scale)
    np.testing.assert_allclose(theta, 57.29577951308232 * log["plant.theta"], rtol=1e-15)
    shoot(page, "serve_page", tmp_path)
    assert not dive.errors


def test_a_slider_move_gives_the_signal_and_metrics_of_run_set(dive, tmp_path):
    page = dive.page
    page.locator("#diagram .hit[data-block='ctrl']").click()
    assert page.locator("#block-panel h2").inner_text().startswith("ctrl")
    before = dive.metrics()
    value = dive.set_slider("ctrl.Kp", "45")
    assert abs(float(value) - 45) < 0.5 and page.locator(".param.changed").count() == 1
    metrics, log = cli_run(tmp_path, DIVE, "--set", f"ctrl.Kp={value}")
    got = dive.metrics()
    assert got == pytest.approx(metrics, rel=1e-12, abs=0) and got != before
    _, z = dive.plotted(0, "plant.z")
    np.testing.assert_array_equal(z, log["plant.z"])
    prev = page.evaluate("window.divesim.plots.p0._meta.filter(m => m === 'previous').length")
    assert prev == 2  # the run before, as faint traces
    shoot(page, "serve_slider", tmp_path)


def test_a_zoom_is_kept_across_runs(dive):
    page = dive.page
    over = page.locator("#plot0 .u-over")
    box = over.bounding_box()
    y = box["y"] + box["height"] / 2
    page.mouse.move(box["x"] + 0.1 * box["width"], y)
    page.mouse.down()
    page.mouse.move(box["x"] + 0.4 * box["width"], y + 20, steps=5)
    page.mouse.up()
    x_scale = "[window.divesim.plots.p0.scales.x.min, window.divesim.plots.p0.scales.x.max]"
    lo, hi = page.evaluate(x_scale)
    assert 1 < lo < hi < 15  # of 0...30 s
    value = page.locator("input.value[data-key='ctrl.Kp']").input_value()
    dive.set_slider("ctrl.Kp", str(float(value) + 0.5))
    assert page.evaluate(x_scale) == [lo, hi]
    over.dblclick()
    dive.set_slider("ctrl.Kp", value)
    lo2, hi2 = page.evaluate(x_scale)
    assert lo2 <= 0.01 and hi2 >= 29.99


def test_the_margins_are_those_of_divesim_linearize(dive, tmp_path, capsys):
    page = dive.page
    changes = page.evaluate("window.divesim ? Object.entries(window.divesim.changes)"
                            ".map(([k, v]) => k + '=' + v) : []")
    page.wait_for_function(f"document.getElementById('margins').dataset.changes === "
                           f"{json.dumps(' '.join(changes))} || "
                           "document.getElementById('margins').dataset.error", timeout=90000)
    assert page.locator("#margins").get_attribute("data-error") is None, \
        page.locator("#margins").get_attribute("data-error")
    shown = page.locator("#margins")
    out = tmp_path / "lin.json"
    sets = [a for c in changes for a in ("--set", c)]
    assert cli(["linearize", str(DIVE), *sets, "--json", str(out)]) == 0
    lg = json.loads(out.read_text())["loop_gain"]
    assert float(shown.get_attribute("data-gm")) == pytest.approx(lg["gain_margin_db"], rel=1e-9)
    assert float(shown.get_attribute("data-pm")) == pytest.approx(lg["phase_margin_deg"], rel=1e-9)
    assert shown.get_attribute("data-open") == lg["open"]
    # another opening point, as --input of divesim linearize
    point = page.evaluate("document.querySelectorAll('#open option')[1].value")
    old = shown.get_attribute("data-gm")
    page.select_option("#open", point)
    page.wait_for_function(f"document.getElementById('margins').dataset.open === '{point}'",
                           timeout=90000)
    assert shown.get_attribute("data-error") is None, shown.get_attribute("data-error")
    capsys.readouterr()
    assert cli(["linearize", str(DIVE), *sets, "--input", point, "--json", str(out)]) == 0
    lg2 = json.loads(out.read_text()).get("loop_gain") or {}
    if "gain_margin_db" in lg2:
        assert float(shown.get_attribute("data-gm")) == pytest.approx(lg2["gain_margin_db"],
                                                                      rel=1e-9)
    else:
        assert shown.get_attribute("data-gm") in (None, "undefined") or old != ""
    assert page.evaluate("window.divesim.plots.bm.data[0].length") > 100
    shoot(page, "serve_margins", tmp_path, "#loop-panel")


def test_the_c_backend_slider_gives_the_values_of_run_backend_c(browser, tmp_path):
    """``divesim serve --backend c``: after slider moves (a float the compiled loop reads,
    then one the controller derives its fuzzy switch from) the plotted depth and the
    metrics equal ``divesim run --backend c --set``'s, from one kept simulator."""
    served = Served(browser, DIVE, tmp_path, backend="c")
    try:
        page = served.page
        page.locator("#diagram .hit[data-block='ctrl']").click()
        kp = served.set_slider("ctrl.Kp", "50")
        sets = ["--set", f"ctrl.Kp={kp}"]
        metrics, log = cli_run(tmp_path, DIVE, "--backend", "c", *sets)
        assert served.metrics() == pytest.approx(metrics, rel=1e-12, abs=0)
        np.testing.assert_array_equal(served.plotted(0, "plant.z")[1], log["plant.z"])
        before = log["plant.z"]
        d = served.set_slider("ctrl.d", "0.5")
        metrics, log = cli_run(tmp_path, DIVE, "--backend", "c", *sets, "--set", f"ctrl.d={d}")
        assert served.metrics() == pytest.approx(metrics, rel=1e-12, abs=0)
        np.testing.assert_array_equal(served.plotted(0, "plant.z")[1], log["plant.z"])
        assert not np.array_equal(before, log["plant.z"])
        assert served.app.session.reloads == 1 and not served.errors
    finally:
        served.close()


def test_a_bad_value_shows_the_cli_message(dive, capsys):
    page = dive.page
    page.locator("#diagram .hit[data-block='ctrl']").click()
    field = page.locator("input.value[data-key='ctrl.Kd']")
    n = int(page.evaluate("+document.body.dataset.errors || 0"))
    original = field.input_value()
    field.fill("fast")
    field.press("Enter")
    page.wait_for_function(f"(+document.body.dataset.errors || 0) > {n}", timeout=60000)
    capsys.readouterr()
    changes = page.evaluate("Object.entries(window.divesim.changes).map(([k, v]) => k + '=' + v)")
    assert cli(["run", str(DIVE), *[a for c in changes for a in ("--set", c)],
                "--out", "unused"]) == 2
    expected = capsys.readouterr().err.strip()
    assert "ctrl.Kd=fast" in expected
    assert page.locator("#error").inner_text().strip() == expected
    field.fill(original)  # back to a valid value: the error goes
    field.press("Enter")
    page.wait_for_function("document.getElementById('error').hidden", timeout=60000)


def test_the_saved_yaml_reproduces_the_run(dive, tmp_path):
    page = dive.page
    page.locator("#save").click()
    page.wait_for_function("!document.getElementById('saved').hidden", timeout=30000)
    saved = page.locator("#saved-path").inner_text()
    command = page.locator("#saved-command").inner_text()
    assert saved == "results/anfsmc_dive_5m_serve/anfsmc_dive_5m_serve_1.yaml"
    assert command == f"divesim run diagrams/anfsmc_dive_5m.yaml --set-file {saved}"
    assert Path("diagrams/anfsmc_dive_5m.yaml").read_text() == DIVE.read_text()  # unchanged
    metrics, log = cli_run(tmp_path, DIVE, "--set-file", saved)
    assert dive.metrics() == pytest.approx(metrics, rel=1e-12, abs=0)
    np.testing.assert_array_equal(dive.plotted(0, "plant.z")[1], log["plant.z"])
    shoot(page, "serve_save", tmp_path, "#changes-panel")


def test_the_band_of_the_dive(dive, tmp_path):
    page = dive.page
    page.select_option("#band-target", "plant.u0")
    page.fill("#band-spread", "10")
    page.fill("#band-samples", "8")
    page.evaluate("delete window.divesim.band")
    page.locator("#band-run").click()
    page.wait_for_function("window.divesim.band !== undefined", timeout=90000)
    band = page.evaluate("window.divesim.band")
    assert band["target"] == "plant.u0" and band["value"] == 1.5 and len(band["values"]) == 8
    b = {k: np.array(v, dtype=float) for k, v in band["bands"]["plant.z"].items()}
    assert np.all(b["min"] <= b["mean"] + 1e-12) and np.all(b["mean"] <= b["max"] + 1e-12)
    assert np.ptp(b["max"] - b["min"]) > 0.01  # the speed changes the dive
    shoot(page, "serve_band", tmp_path, "#band-panel")


def test_a_failing_run_names_the_port_and_time_and_the_band_follows_the_closed_form(
        browser, tmp_path, capsys):
    path = tmp_path / "grow.yaml"
    path.write_text(GROW)
    s = Served(browser, path, tmp_path)
    try:
        page = s.page
        assert page.locator("#named-panel").is_visible()
        metrics, _ = cli_run(tmp_path, path)
        assert s.metrics() == pytest.approx(metrics, rel=1e-12)
        # closed form; the trapezoid rule on 0.01 s samples errs by h^2/12 int|x''| ~ 8e-6
        assert metrics["iae"] == pytest.approx(1 - math.exp(-4), abs=1e-5)
        field = page.locator("input.value[data-key='params.k']")
        n = int(page.evaluate("+document.body.dataset.errors || 0"))
        field.fill("300")
        field.press("Enter")
        page.wait_for_function(f"(+document.body.dataset.errors || 0) > {n}", timeout=60000)
        capsys.readouterr()
        assert cli(["run", str(path), "--set", "params.k=300", "--out", str(tmp_path / "f")]) == 1
        expected = capsys.readouterr().err.strip()
        shown = page.locator("#error").inner_text().strip()
        assert shown == expected
        assert re.search(r"output '[gx]\.y' is (inf|nan) at t = [0-9.]+ s", shown), shown
        field.fill("-1")
        field.press("Enter")
        page.wait_for_function("document.getElementById('error').hidden", timeout=60000)
        # the band: k ~ normal(-1, 0.1), 12 variants; x(t) = exp(k t) for each
        page.select_option("#band-target", "params.k")
        page.fill("#band-spread", "10")
        page.fill("#band-samples", "12")
        page.locator("#band-run").click()
        page.wait_for_function("window.divesim.band !== undefined", timeout=60000)
        band = page.evaluate("window.divesim.band")
        k = np.array(band["values"])
        assert k.size == 12 and len(set(k)) == 12 and abs(k.mean() + 1) < 0.1
        t = np.array(band["t"])
        exact = np.exp(np.outer(k, t))
        b = band["bands"]["x.y"]
        np.testing.assert_allclose(b["min"], exact.min(axis=0), rtol=1e-8)
        np.testing.assert_allclose(b["max"], exact.max(axis=0), rtol=1e-8)
        np.testing.assert_allclose(b["mean"], exact.mean(axis=0), rtol=1e-8)
        assert not s.errors
    finally:
        s.close()


def test_a_long_run_shows_its_progress_and_can_be_cancelled(browser, tmp_path):
    path = tmp_path / "long.yaml"  # 6e6 steps: many seconds on the Python backend
    path.write_text(GROW.replace("t_end: 4, dt: 0.01", "t_end: 600, dt: 0.0001, log_every: 100"))
    s = Served(browser, path, tmp_path, wait=False)
    try:
        page = s.page
        page.wait_for_selector("#progress", state="visible", timeout=30000)
        page.wait_for_function("document.getElementById('progress').value > 0", timeout=30000)
        assert page.locator("#status").inner_text().startswith("running")
        page.locator("#cancel").click()
        page.wait_for_function("document.getElementById('status').textContent === 'cancelled'",
                               timeout=30000)
        job = s.app.latest["run"]
        assert job.state == "cancelled" and 0 < job.progress < 1
        assert page.locator("#progress").is_hidden() and not s.errors
    finally:
        s.close()
