#!/usr/bin/env python3
"""Serves the page (www/) on http://127.0.0.1:8080 — a static file server, nothing more.

The page needs no bundler and no server logic; any static server works if it sends `.wasm` as
`application/wasm` (README "Web tool" says what else makes it fast). This one:

- compresses the wasm module, JavaScript, CSS, HTML, SVG and JSON when the request accepts it:
  brotli (quality 11 for small files, 9 for the module unless the build precompressed it; when
  the `brotli` module is installed, scripts/serve.sh installs it) or
  gzip (level 9), with `Content-Encoding` and `Vary: Accept-Encoding`; each file is compressed
  once per version (kept in memory, keyed by its path, size and modification time; the wasm
  module is compressed in the background at start, so the first load does not wait for it);
- lets a reload revalidate instead of downloading again: `ETag` (of the file version and the
  encoding) and `Last-Modified`, `Cache-Control: no-cache` (always revalidated, so a rebuilt
  module is never stale), `304 Not Modified` for a matching `If-None-Match`;
- binds to loopback only, and stops cleanly on Ctrl-C or SIGTERM.

    python3 scripts/serve.py [--port 8080] [--dir www]
"""

import argparse
import email.utils
import functools
import gzip
import hashlib
import http.server
import io
import os
import signal
import sys
import threading
from pathlib import Path

try:
    import brotli  # PyPI `brotli` (or Debian python3-brotli); optional
except ImportError:  # pragma: no cover - depends on the machine
    brotli = None

# Brotli quality: 9 compresses the 2 MB module in seconds (11 takes a minute for 6 % less; the
# build writes the module's quality-11 `.br` beside it, which is sent when it is current); files
# up to SMALL_BYTES (the page's scripts, styles) take quality 11 in milliseconds (8 % smaller).
BROTLI_QUALITY = 9
BROTLI_QUALITY_SMALL = 11
SMALL_BYTES = 256 * 1024
COMPRESSIBLE = {".wasm", ".js", ".mjs", ".css", ".html", ".svg", ".json", ".csv", ".txt", ".ts"}


def _accepts(header: str, coding: str) -> bool:
    """Whether an Accept-Encoding header accepts `coding` (q=0 refuses it)."""
    for part in header.split(","):
        name, _, params = part.strip().partition(";")
        if name.strip().lower() == coding:
            q = params.strip()
            return not (q.startswith("q=") and float(q[2:] or 0) == 0)
    return False


# (path, size, mtime_ns, coding) → compressed bytes; the lock of each key being computed.
_cache: dict = {}
_computing: dict = {}
_lock = threading.Lock()


def encoded(path: str, st: os.stat_result, coding: str) -> bytes:
    """The file's bytes in `coding` ("br", "gzip" or "identity"), compressed once per version;
    concurrent requests for a version being compressed wait for it."""
    key = (path, st.st_size, st.st_mtime_ns, coding)
    with _lock:
        hit = _cache.get(key)
        if hit is not None:
            return hit
        busy = _computing.setdefault(key, threading.Lock())
    with busy:
        with _lock:
            hit = _cache.get(key)
        if hit is not None:
            return hit
        data = Path(path).read_bytes()
        pre = Path(path + ".br")
        if coding == "br" and pre.is_file() and pre.stat().st_mtime_ns >= st.st_mtime_ns:
            # Precompressed at the highest quality by the build (scripts/build-wasm.sh).
            out = pre.read_bytes()
        elif coding == "br":
            small = len(data) <= SMALL_BYTES
            out = brotli.compress(data, quality=BROTLI_QUALITY_SMALL if small else BROTLI_QUALITY)
        elif coding == "gzip":
            out = gzip.compress(data, compresslevel=9, mtime=0)
        else:
            out = data
        with _lock:
            # Older versions of the same file are dropped.
            for k in [k for k in _cache if k[0] == path and k[1:3] != key[1:3]]:
                del _cache[k]
            _cache[key] = out
            _computing.pop(key, None)
        return out


def warm_up(root: Path) -> None:
    """Compresses the wasm module(s) ahead of the first request."""
    for f in sorted(root.glob("pkg/*.wasm")):
        st = f.stat()
        for coding in (["br"] if brotli is not None else []) + ["gzip"]:
            encoded(str(f), st, coding)


class Handler(http.server.SimpleHTTPRequestHandler):
    protocol_version = "HTTP/1.1"  # keep-alive: the page loads some thirty files
    extensions_map = {
        **http.server.SimpleHTTPRequestHandler.extensions_map,
        ".wasm": "application/wasm",
        ".js": "text/javascript",
        ".mjs": "text/javascript",
        ".json": "application/json",
        ".svg": "image/svg+xml",
        ".csv": "text/csv",
        ".ts": "text/plain",
    }
    def _encoded(self, path: str, st: os.stat_result, coding: str) -> bytes:
        return encoded(path, st, coding)

    def send_head(self):  # noqa: C901 - one request, in the order the headers need
        path = self.translate_path(self.path)
        if os.path.isdir(path):
            index = os.path.join(path, "index.html")
            if not self.path.split("?")[0].endswith("/") or not os.path.isfile(index):
                return super().send_head()  # the redirect to "dir/", or the listing
            path = index
        try:
            st = os.stat(path)
        except OSError:
            self.send_error(404, "File not found")
            return None
        ext = os.path.splitext(path)[1].lower()
        coding = "identity"
        if ext in COMPRESSIBLE:
            accept = self.headers.get("Accept-Encoding", "")
            if brotli is not None and _accepts(accept, "br"):
                coding = "br"
            elif _accepts(accept, "gzip"):
                coding = "gzip"
        tag = hashlib.sha1(f"{st.st_size}:{st.st_mtime_ns}:{coding}".encode()).hexdigest()[:20]
        etag = f'"{tag}"'
        if etag in [t.strip() for t in self.headers.get("If-None-Match", "").split(",")]:
            self.send_response(304)
            self._cache_headers(etag, st, ext)
            self.end_headers()
            return None
        body = self._encoded(path, st, coding)
        self._sent = (len(body), coding)
        self.send_response(200)
        self.send_header("Content-Type", self.guess_type(path))
        self.send_header("Content-Length", str(len(body)))
        if coding != "identity":
            self.send_header("Content-Encoding", coding)
        self._cache_headers(etag, st, ext)
        self.end_headers()
        return io.BytesIO(body)

    def _cache_headers(self, etag: str, st: os.stat_result, ext: str) -> None:
        self.send_header("ETag", etag)
        self.send_header("Last-Modified", email.utils.formatdate(st.st_mtime, usegmt=True))
        self.send_header("Cache-Control", "no-cache")
        if ext in COMPRESSIBLE:
            self.send_header("Vary", "Accept-Encoding")

    def log_request(self, code="-", size="-"):
        # One line per request with the bytes of the body sent and their coding (the browser
        # tests add them up for the first-load transfer).
        sent, coding = getattr(self, "_sent", (0, "identity"))
        self.log_message('"%s" %s %s %s', self.requestline, str(code), sent if code == 200 else 0, coding)

    def log_message(self, fmt, *args):  # quieter: one line per request on stderr
        sys.stderr.write("serve: " + (fmt % args) + "\n")


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--port", type=int, default=8080)
    ap.add_argument("--dir", default=str(Path(__file__).resolve().parent.parent / "www"))
    args = ap.parse_args()
    root = Path(args.dir)
    if not (root / "pkg" / "pads_web_bg.wasm").exists():
        print(f"serve: {root}/pkg/ is missing: run `make wasm` (or `make serve`) first", file=sys.stderr)
        return 1
    handler = functools.partial(Handler, directory=str(root))
    http.server.ThreadingHTTPServer.allow_reuse_address = True
    server = http.server.ThreadingHTTPServer(("127.0.0.1", args.port), handler)
    signal.signal(signal.SIGTERM, lambda *_: (_ for _ in ()).throw(KeyboardInterrupt()))
    threading.Thread(target=warm_up, args=(root,), daemon=True).start()
    port = server.server_address[1]  # the real port when --port 0 asked for a free one
    codings = "brotli or gzip" if brotli is not None else "gzip (no brotli module)"
    print(f"serving {root} on http://127.0.0.1:{port}/ (compressed: {codings}; Ctrl-C stops)", file=sys.stderr, flush=True)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.server_close()
    print("serve: stopped", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
