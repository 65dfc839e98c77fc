"""The HTTP server of ``divesim serve``: the standard library's threading server, a
one-time token, the page's static files (``static/``: the page, its script, and the
plotting library uPlot, MIT licence, vendored), and JSON endpoints that run jobs.

A job (a run, a linearisation, a band of variants) runs in a thread of its own; a
newer job of the same kind cancels the older one (at its next progress report).
``POST /api/run`` waits up to :data:`WAIT` s for its job, so a fast run answers at
once; a longer one answers with its id, which the page polls for progress.
"""
from __future__ import annotations

import http.cookies
import itertools
import json
import mimetypes
import secrets
import sys
import threading
import traceback
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer
from importlib import resources
from pathlib import Path
from urllib.parse import parse_qs, urlsplit

from ...core.errors import SimulationError, UserError
from . import session as work

__all__ = ["WAIT", "App", "Job", "make_server"]

WAIT = 0.4  # s a request waits for its job before answering with the job's id
COOKIE = "divesim_token"


def error_text(exc: BaseException) -> str:
    """What the command line prints for ``exc`` (blocks.cli), or a bug's traceback."""
    if isinstance(exc, UserError):
        return f"error: {exc}"
    if isinstance(exc, SimulationError):
        return f"run failed: {exc}"
    if isinstance(exc, OSError):  # the file system refused something (as blocks.cli says it)
        return f"error: {exc.strerror or exc}" + (f" ({exc.filename})" if exc.filename else "")
    return "internal error (a bug in divesim; please report it):\n" + "".join(
        traceback.format_exception(type(exc), exc, exc.__traceback__))


class Job:
    """A function run in a thread, with its progress, cancel flag and outcome."""

    def __init__(self, ident: str, kind: str, fn):
        self.id, self.kind, self.fn = ident, kind, fn
        self.progress = 0.0
        self.cancel = threading.Event()
        self.done = threading.Event()
        self.state, self.result, self.error = "running", None, None
        threading.Thread(target=self._run, daemon=True, name=f"divesim-{kind}").start()

    def _run(self):
        try:
            self.result = self.fn(self)
            self.state = "done"
        except work.Cancelled:
            self.state = "cancelled"
        except (Exception, SystemExit) as exc:  # the server never dies of a user mistake
            self.state, self.error = "error", error_text(exc)
            if not isinstance(exc, (UserError, SimulationError, OSError)):
                print(self.error, file=sys.stderr)
        finally:
            self.done.set()

    def status(self) -> dict:
        out = {"job": self.id, "kind": self.kind, "state": self.state,
               "progress": round(self.progress, 4)}
        if self.state == "done":
            out["result"] = self.result
        elif self.state == "error":
            out["error"] = self.error
        return out


class App:
    """The state behind the server: the session, the token, the jobs."""

    def __init__(self, sess: work.Session, out: Path, token: str | None = None):
        self.session, self.out = sess, Path(out)
        self.token = token or secrets.token_urlsafe(24)
        self.jobs: dict[str, Job] = {}
        self.latest: dict[str, Job] = {}
        self.counter = itertools.count(1)
        self.lock = threading.Lock()
        self.saves = itertools.count(1)

    def start(self, kind: str, fn) -> Job:
        with self.lock:
            old = self.latest.get(kind)
            if old is not None:
                old.cancel.set()  # a newer change cancels an older run
            job = Job(str(next(self.counter)), kind, fn)
            self.jobs[job.id] = job
            self.latest[kind] = job
            for key in list(self.jobs)[:-50]:
                del self.jobs[key]
            return job

    def submit(self, kind: str, body: dict) -> Job:
        changes = _changes(body)
        s = self.session
        if kind == "run":
            def fn(job):
                return work.rerun(s, changes, lambda f: setattr(job, "progress", f),
                                  job.cancel.is_set)
        elif kind == "linearize":
            opening = body.get("open") or None
            if opening is not None and not isinstance(opening, str):
                raise UserError("open: a BLOCK.PORT")

            def fn(job):
                return work.linearize(s, changes, opening)
        elif kind == "band":
            target, spread, samples = body.get("target"), body.get("spread"), body.get("samples")
            if not isinstance(target, str) or not isinstance(spread, (int, float)) or \
                    not isinstance(samples, int):
                raise UserError("band: give target (BLOCK.PARAM), spread (a fraction) and "
                                "samples (a whole number)")

            def fn(job):
                return work.band(s, changes, target, float(spread), samples,
                                 lambda f: setattr(job, "progress", f), job.cancel.is_set)
        else:
            raise UserError(f"no job kind '{kind}'")
        return self.start(kind, fn)

    def save(self, body: dict) -> dict:
        name = self.session.df.name
        path = self.out / f"{name}_serve_{next(self.saves)}.yaml"
        while path.exists():
            path = self.out / f"{name}_serve_{next(self.saves)}.yaml"
        text, command = work.save_text(self.session, _changes(body), str(path))
        from ...core.io.results import write_bytes
        write_bytes(path, text.encode())
        return {"path": str(path), "yaml": text, "command": command}


def _clean(value):
    """``value`` for JSON: non-finite floats (inf margins, NaN) as None, tuples as lists."""
    if isinstance(value, float):
        return value if value == value and abs(value) != float("inf") else None
    if isinstance(value, dict):
        return {k: _clean(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_clean(v) for v in value]
    return value


def _changes(body: dict) -> list[str]:
    changes = body.get("changes", [])
    if not isinstance(changes, list) or not all(isinstance(c, str) for c in changes):
        raise UserError("changes: a list of BLOCK.PARAM=VALUE")
    return changes


class Handler(BaseHTTPRequestHandler):
    """Requests: the page and its files (GET), the JSON endpoints (GET/POST /api/...)."""

    server_version = "divesim-serve"
    app: App  # set on the subclass made by make_server

    def log_message(self, fmt, *args):  # quiet: no line per request
        pass

    def _authorised(self, query: dict) -> bool:
        token = self.app.token
        given = (query.get("token") or [""])[0]
        if given and secrets.compare_digest(given, token):
            return True
        cookie = http.cookies.SimpleCookie(self.headers.get("Cookie", ""))
        c = cookie.get(self._cookie())
        return c is not None and secrets.compare_digest(c.value, token)

    def _cookie(self) -> str:
        """The cookie's name: one per port (a browser shares cookies across ports)."""
        return f"{COOKIE}_{self.server.server_address[1]}"

    def _send(self, code: int, body: bytes, ctype: str, extra: dict | None = None):
        self.send_response(code)
        self.send_header("Content-Type", ctype)
        self.send_header("Content-Length", str(len(body)))
        self.send_header("Cache-Control", "no-store")
        for k, v in (extra or {}).items():
            self.send_header(k, v)
        self.end_headers()
        self.wfile.write(body)

    def _json(self, code: int, data) -> None:
        try:  # the signals come without NaN and inf (session._finite): the fast way first
            body = json.dumps(data, allow_nan=False)
        except ValueError:
            body = json.dumps(_clean(data), allow_nan=False)
        self._send(code, body.encode(), "application/json")

    def do_GET(self):
        url = urlsplit(self.path)
        query = parse_qs(url.query)
        if not self._authorised(query):
            return self._send(403, b"divesim serve: open the address with its token, as "
                              b"printed when the server started\n", "text/plain")
        try:
            if url.path == "/":
                page = resources.files(__package__).joinpath("static/index.html").read_bytes()
                cookie = f"{self._cookie()}={self.app.token}; HttpOnly; SameSite=Strict; Path=/"
                return self._send(200, page, "text/html; charset=utf-8", {"Set-Cookie": cookie})
            if url.path.startswith("/static/"):
                return self._static(url.path[len("/static/"):])
            if url.path == "/api/info":
                return self._json(200, self.app.session.info())
            if url.path == "/api/job":
                job = self.app.jobs.get((query.get("id") or [""])[0])
                if job is None:
                    return self._json(404, {"error": "error: no such job"})
                job.done.wait(float((query.get("wait") or ["0"])[0]) if
                              (query.get("wait") or ["0"])[0].replace(".", "").isdigit() else 0)
                return self._json(200, job.status())
            return self._send(404, b"not found\n", "text/plain")
        except Exception as exc:
            return self._json(500, {"error": error_text(exc)})

    def _static(self, name: str):
        if "/" in name or name.startswith("."):
            return self._send(404, b"not found\n", "text/plain")
        try:
            body = resources.files(__package__).joinpath("static", name).read_bytes()
        except (FileNotFoundError, IsADirectoryError):
            return self._send(404, b"not found\n", "text/plain")
        ctype = mimetypes.guess_type(name)[0] or "application/octet-stream"
        return self._send(200, body, ctype)

    def do_POST(self):
        url = urlsplit(self.path)
        if not self._authorised(parse_qs(url.query)):
            return self._json(403, {"error": "error: no valid token"})
        try:
            n = int(self.headers.get("Content-Length", "0"))
            body = json.loads(self.rfile.read(n) or b"{}") if n <= 1_000_000 else None
            if not isinstance(body, dict):
                raise UserError("the request must be a JSON object")
        except (ValueError, UserError) as exc:
            return self._json(400, {"error": f"error: bad request: {exc}"})
        try:
            if url.path == "/api/save":
                return self._json(200, self.app.save(body))
            if url.path == "/api/cancel":
                job = self.app.jobs.get(str(body.get("job")))
                if job is not None:
                    job.cancel.set()
                return self._json(200, {"ok": job is not None})
            if url.path.startswith("/api/"):
                job = self.app.submit(url.path[len("/api/"):], body)
                job.done.wait(WAIT)
                return self._json(200, job.status())
            return self._json(404, {"error": "not found"})
        except Exception as exc:
            return self._json(200, {"state": "error", "error": error_text(exc)})


class _Server(ThreadingHTTPServer):
    daemon_threads = True

    def handle_error(self, request, client_address):
        if isinstance(sys.exc_info()[1], (BrokenPipeError, ConnectionResetError)):
            return  # the page went away (reloaded, closed) while it was answered
        super().handle_error(request, client_address)


def make_server(app: App, host: str, port: int) -> ThreadingHTTPServer:
    """The server bound to ``host:port`` (an OSError if the port is taken)."""
    handler = type("AppHandler", (Handler,), {"app": app})
    server = _Server((host, port), handler)
    server.daemon_threads = True
    return server
