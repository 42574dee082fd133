#!/usr/bin/env python3
"""Opens every HTML page of the given folders in headless Chromium (Debian package `chromium`)
from `file://`, as a modelling tool opens an FMU's documentation, and fails on any console
error, uncaught exception or failed load (a missing image, style sheet or script, or anything
fetched from the network). Talks to the browser over the DevTools protocol (`websockets`).

    python scripts/docs_browser.py FOLDER [FOLDER ...] [--screenshot PAGE=OUT.png ...]

`PAGE` is a path relative to its folder (e.g. `index.html`); the screenshot is of a 1280x900
window. The browser runs with a new, empty profile and without background networking.
"""

import argparse
import base64
import json
import pathlib
import shutil
import subprocess
import sys
import tempfile
import time
import urllib.request
from typing import Any

from websockets.sync.client import connect

FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--disable-extensions",
    "--remote-debugging-port=0",
]
#: Time given to a page after its load event for late errors (s).
SETTLE_S = 0.3
#: Longest wait for one page (s).
PAGE_TIMEOUT_S = 30.0


def chromium() -> str:
    for name in ("chromium", "chromium-browser"):
        path = shutil.which(name)
        if path:
            return path
    sys.exit("no chromium on PATH (Debian package `chromium`; scripts/setup_venv.sh installs it)")


class Browser:
    """One headless Chromium with one page, driven over the DevTools protocol."""

    def __init__(self) -> None:
        self.profile = tempfile.mkdtemp(prefix="docs-browser-")
        self.proc = subprocess.Popen(
            [chromium(), *FLAGS, f"--user-data-dir={self.profile}", "about:blank"],
            stdout=subprocess.DEVNULL,
            stderr=subprocess.DEVNULL,
        )
        port_file = pathlib.Path(self.profile) / "DevToolsActivePort"
        deadline = time.monotonic() + 30
        while not port_file.exists() or not port_file.read_text().strip():
            if time.monotonic() > deadline or self.proc.poll() is not None:
                self.close()
                sys.exit("chromium did not start its DevTools endpoint")
            time.sleep(0.05)
        port = port_file.read_text().split()[0]
        with urllib.request.urlopen(f"http://127.0.0.1:{port}/json/list") as r:
            page = next(t for t in json.load(r) if t["type"] == "page")
        self._connection = connect(page["webSocketDebuggerUrl"], max_size=None)
        self.ws = self._connection.__enter__()
        self.next_id = 0
        #: DevTools messages received while waiting for a reply (JSON objects).
        self.events: list[dict[str, Any]] = []
        for domain in ("Page", "Runtime", "Log", "Network"):
            self.call(f"{domain}.enable")
        self.call("Emulation.setDeviceMetricsOverride", width=1280, height=900, deviceScaleFactor=1, mobile=False)

    def call(self, method: str, **params: object) -> dict[str, Any]:
        """Sends the DevTools command `method`; returns its result (events meanwhile kept)."""
        self.next_id += 1
        my_id = self.next_id
        self.ws.send(json.dumps({"id": my_id, "method": method, "params": params}))
        while True:
            msg = json.loads(self.ws.recv(timeout=PAGE_TIMEOUT_S))
            if msg.get("id") == my_id:
                if "error" in msg:
                    raise RuntimeError(f"{method}: {msg['error']}")
                return msg.get("result", {})
            self.events.append(msg)

    def drain(self, until_event: str | None = None, settle: float = SETTLE_S) -> bool:
        """Collects events until `until_event` arrives (then `settle` more seconds)."""
        deadline = time.monotonic() + PAGE_TIMEOUT_S
        seen = until_event is None or any(e.get("method") == until_event for e in self.events)
        settle_end = time.monotonic() + settle if seen else None
        while True:
            now = time.monotonic()
            end = settle_end if settle_end is not None else deadline
            if now >= end:
                return seen
            try:
                msg = json.loads(self.ws.recv(timeout=end - now))
            except TimeoutError:
                return seen
            self.events.append(msg)
            if not seen and msg.get("method") == until_event:
                seen = True
                settle_end = time.monotonic() + settle

    def open(self, url: str) -> list[str]:
        """Loads `url`; returns the problems it showed."""
        self.events = []
        result = self.call("Page.navigate", url=url)
        problems: list[str] = []
        if result.get("errorText"):
            problems.append(f"navigation failed: {result['errorText']}")
        if not self.drain("Page.loadEventFired"):
            problems.append("no load event")
        for e in self.events:
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.exceptionThrown":
                d = p["exceptionDetails"]
                problems.append(f"exception: {d.get('exception', {}).get('description') or d.get('text')}")
            elif m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                text = " ".join(str(a.get("value", a.get("description", ""))) for a in p["args"])
                problems.append(f"console.{p['type']}: {text}")
            elif m == "Log.entryAdded" and p["entry"]["level"] == "error":
                problems.append(f"log: {p['entry'].get('text')} {p['entry'].get('url', '')}")
            elif m == "Network.loadingFailed" and not p.get("canceled"):
                problems.append(f"failed load: {p.get('errorText')} ({p.get('type')})")
            elif m == "Network.requestWillBeSent":
                u = p["request"]["url"]
                if not u.startswith(("file:", "data:", "about:", "blob:")):
                    problems.append(f"network request: {u}")
            elif m == "Network.responseReceived":
                status = p["response"].get("status", 0)
                if status >= 400:
                    problems.append(f"HTTP {status}: {p['response']['url']}")
        return problems

    def screenshot(self, out: pathlib.Path) -> None:
        data = self.call("Page.captureScreenshot", format="png")["data"]
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_bytes(base64.b64decode(data))

    def close(self) -> None:
        try:
            if hasattr(self, "ws"):
                self._connection.__exit__(None, None, None)
        finally:
            self.proc.terminate()
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self.proc.kill()
            shutil.rmtree(self.profile, ignore_errors=True)


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("folders", nargs="+", type=pathlib.Path)
    ap.add_argument("--screenshot", action="append", default=[], metavar="PAGE=OUT.png")
    args = ap.parse_args()
    shots = dict(s.split("=", 1) for s in args.screenshot)
    browser = Browser()
    failures = 0
    try:
        for folder in args.folders:
            pages = sorted(folder.resolve().rglob("*.html"))
            if not pages:
                print(f"{folder}: no HTML page")
                failures += 1
            for page in pages:
                rel = page.relative_to(folder.resolve()).as_posix()
                problems = browser.open(page.as_uri())
                for p in problems:
                    print(f"{folder}/{rel}: {p}")
                failures += bool(problems)
                if rel in shots:
                    browser.screenshot(pathlib.Path(shots[rel]))
            print(f"{folder}: {len(pages)} pages opened in Chromium")
    finally:
        browser.close()
    print(f"{failures} pages with a console error or a failed load")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
