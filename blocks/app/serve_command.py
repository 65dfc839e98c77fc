"""``divesim serve FILE``: live tuning of a diagram in the browser (docs/serve.md)."""
from __future__ import annotations

import argparse
import errno
import sys
from pathlib import Path

from .commands import add_diagram_args, command, overrides
from ..core.errors import UserError

DEFAULT_PORT = 8642


@command("serve", "tune a diagram live in the browser: its picture, parameters, plots, "
         "metrics, margins and bands (docs/serve.md)")
def cmd_serve(argv) -> int:
    p = argparse.ArgumentParser(
        prog="divesim serve",
        description="Serve a page (on 127.0.0.1, with a one-time token in its address) to "
        "tune the diagram's parameters and watch its plots, metrics and loop margins. The "
        "diagram file is never changed: 'save' writes the changed values as a --set-file.")
    add_diagram_args(p)
    p.add_argument("--port", type=int, default=DEFAULT_PORT,
                   help=f"TCP port (default {DEFAULT_PORT}; 0: any free port)")
    p.add_argument("--backend", choices=("python", "c"), default=None,
                   help="python (default) or c, as in divesim run")
    p.add_argument("--out", default=None,
                   help="folder of the saved parameter files (default results/<name>_serve)")
    p.add_argument("--no-browser", action="store_true", help="do not open a browser")
    args = p.parse_args(argv)
    if not 0 <= args.port <= 65535:
        raise UserError(f"--port must be between 0 and 65535, got {args.port}")
    from .serve.server import App, make_server
    from .serve.session import Session
    sess = Session(args.diagram, overrides(args), args.backend)
    out = Path(args.out) if args.out else Path("results") / f"{sess.df.name}_serve"
    app = App(sess, out)
    try:
        server = make_server(app, "127.0.0.1", args.port)
    except OSError as exc:
        if exc.errno == errno.EADDRINUSE:
            raise UserError(f"port {args.port} on 127.0.0.1 is already in use (another "
                            "divesim serve?); choose another with --port N, or --port 0 "
                            "for any free one") from None
        raise UserError(f"cannot listen on 127.0.0.1:{args.port}: {exc.strerror or exc}") \
            from None
    url = f"http://127.0.0.1:{server.server_address[1]}/?token={app.token}"
    print(f"divesim serve: {sess.path} at\n    {url}\n(Ctrl-C stops the server)", flush=True)
    if not args.no_browser:
        import webbrowser
        webbrowser.open(url)
    try:
        server.serve_forever(poll_interval=0.2)
    except KeyboardInterrupt:
        print("divesim serve: stopped", file=sys.stderr)
    finally:
        server.server_close()
    return 0
