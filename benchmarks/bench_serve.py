"""divesim serve: the time from a slider change to the plots redrawn, in a real browser.

The 5 m dive (diagrams/anfsmc_dive_5m.yaml) is served in this process on the C
backend (``--backend python`` for the other), opened in headless Chromium
(Playwright, Debian's /usr/bin/chromium); the slider of ctrl.Kp is moved ``--changes``
times. Printed: the median and worst latency measured in the page (from the slider's
input event to the plots and metrics redrawn: the page's 30 ms debounce, the request,
the run, the JSON and the drawing), beside the run alone in this process
(:func:`blocks.app.serve.session.rerun`: the kept simulator's ``set_parameters``, run
and answer) and a new load, simulator and run of the same values (what ``rerun`` did
before it kept its simulator). Target: latency <= 0.3 s on the C backend.

    python benchmarks/bench_serve.py [--backend c|python] [--changes 10]
"""
from __future__ import annotations

import argparse
import shutil
import statistics
import tempfile
import threading
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DIVE = REPO / "diagrams" / "anfsmc_dive_5m.yaml"
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking",
         "--disable-component-update", "--disable-sync", "--no-first-run"]


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--backend", choices=("c", "python"), default="c")
    p.add_argument("--changes", type=int, default=10)
    args = p.parse_args()
    from playwright.sync_api import sync_playwright
    import blocks  # noqa: F401
    from blocks.app.runner import simulator_for
    from blocks.app.serve.server import App, make_server
    from blocks.app.serve.session import Session, rerun
    sess = Session(str(DIVE), backend=args.backend)
    app = App(sess, Path(tempfile.mkdtemp()))
    srv = make_server(app, "127.0.0.1", 0)
    threading.Thread(target=srv.serve_forever, daemon=True).start()
    url = f"http://127.0.0.1:{srv.server_address[1]}/?token={app.token}"
    # new values each time (a value run before may find its compiled C loop in the cache),
    # then the first two again, alternately (the cache warm: the server's own overhead)
    values = [f"{6 + 0.5 * i:g}" for i in range(args.changes)]
    latencies, alone, run_only, warm = [], [], [], []
    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=shutil.which("chromium"), args=FLAGS)
        page = browser.new_page()
        page.goto(url)
        page.wait_for_function("(+document.body.dataset.runs || 0) >= 1", timeout=120000)
        page.locator("#diagram .hit[data-block='ctrl']").click()
        slider = page.locator("input.slider[data-key='ctrl.Kp']")
        page.evaluate("document.getElementById('loop-panel').remove()")  # runs alone
        def move(v) -> tuple[float, str]:
            n = int(page.evaluate("+document.body.dataset.runs"))
            slider.fill(v)
            page.wait_for_function(f"+document.body.dataset.runs > {n}", timeout=120000)
            return page.evaluate("window.divesim.latency") / 1000, slider.input_value()
        for v in values:
            latency, taken = move(v)
            latencies.append(latency)
            fresh = f"ctrl.Kp={float(taken) + 1e-9!r}"  # a value not run yet, as the page's was
            t0 = time.perf_counter()
            rerun(sess, [fresh])  # the kept simulator: set_parameters + run + the answer
            alone.append(time.perf_counter() - t0)
            t0 = time.perf_counter()  # what rerun did before: load, a new simulator, run
            simulator_for(sess.load([fresh])).run(seed=0)
            run_only.append(time.perf_counter() - t0)
        for i in range(args.changes):
            warm.append(move(values[i % 2])[0])
        browser.close()
    srv.shutdown()
    med = statistics.median
    print(f"divesim serve, {DIVE.name}, backend {args.backend}, {len(values)} slider changes")
    print(f"  slider change -> plots redrawn (browser): median {med(latencies):.3f} s, "
          f"worst {max(latencies):.3f} s  (target <= 0.3 s)")
    print(f"  rerun alone, same kind of new value (kept simulator: set_parameters + run + "
          f"answer): median {med(alone):.3f} s")
    print(f"  baseline, a new load + simulator + run per change (serve before): median "
          f"{med(run_only):.3f} s; ratio baseline / rerun {med(run_only) / med(alone):.1f}")
    print(f"  ratio latency / rerun alone: {med(latencies) / med(alone):.2f}")
    print(f"  values run before (compiled loop cached): slider -> plots median "
          f"{med(warm):.3f} s, worst {max(warm):.3f} s")


if __name__ == "__main__":
    main()
