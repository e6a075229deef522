"""Headless Chromium (Debian's `chromium`, installed by scripts/setup.sh) driven over the Chrome
DevTools Protocol, for the viewer's tests.

One browser per `Browser`, one page in it, reached through a flattened target session on the
browser's own DevTools socket (loopback, a port the browser picks). The page's console errors,
uncaught exceptions and failed loads are collected in `errors`.
"""

import base64
import json
import os
import re
import shutil
import signal
import subprocess
import tempfile
import threading
import time

import cv2
import numpy as np
from websockets.sync.client import connect

CHROMIUM = shutil.which("chromium")
WIDTH, HEIGHT = 1280, 800
FLAGS = [
    "--headless=new", "--no-sandbox", "--disable-gpu", "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader", f"--window-size={WIDTH},{HEIGHT}", "--no-first-run",
    "--no-default-browser-check", "--disable-extensions", "--disable-background-networking",
    "--remote-debugging-address=127.0.0.1", "--remote-debugging-port=0",
]


class Browser:
    def __init__(self, timeout_s=30.0):
        assert CHROMIUM, "chromium not found: run scripts/setup.sh (it installs Debian's chromium)"
        # Chromium's helper processes may still write into the profile while the browser
        # exits: they are stopped with it (their own process group), and what they leave is
        # removed after them without failing the test.
        self.profile = tempfile.TemporaryDirectory(prefix="uvs-chromium-",
                                                   ignore_cleanup_errors=True)
        self.proc = subprocess.Popen(
            [CHROMIUM, *FLAGS, f"--user-data-dir={self.profile.name}", "about:blank"],
            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, start_new_session=True)
        url = self._devtools_url(timeout_s)
        self.ws = connect(url, max_size=None, open_timeout=timeout_s).__enter__()
        self.next_id = 0
        self.events = []
        self.errors = []
        target = self.call("Target.createTarget", {"url": "about:blank"}, session=None)["targetId"]
        self.session = self.call("Target.attachToTarget", {"targetId": target, "flatten": True},
                                 session=None)["sessionId"]
        for domain in ("Runtime", "Log", "Page"):
            self.call(f"{domain}.enable")
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": WIDTH, "height": HEIGHT, "deviceScaleFactor": 1, "mobile": False})

    def _devtools_url(self, timeout_s):
        found = {}

        def read():
            for line in self.proc.stderr:
                m = re.search(r"DevTools listening on (ws://\S+)", line)
                if m and "url" not in found:
                    found["url"] = m.group(1)
            # Keep draining so that chromium never blocks on a full pipe.

        threading.Thread(target=read, daemon=True).start()
        deadline = time.monotonic() + timeout_s
        while "url" not in found:
            assert self.proc.poll() is None, "chromium exited at start"
            assert time.monotonic() < deadline, "chromium did not open its DevTools socket"
            time.sleep(0.05)
        return found["url"]

    def call(self, method, params=None, session="page", timeout_s=30.0):
        self.next_id += 1
        mid = self.next_id
        msg = {"id": mid, "method": method, "params": params or {}}
        if session == "page":
            msg["sessionId"] = self.session
        self.ws.send(json.dumps(msg))
        deadline = time.monotonic() + timeout_s
        while True:
            left = deadline - time.monotonic()
            assert left > 0, f"{method}: no answer in {timeout_s} s"
            reply = json.loads(self.ws.recv(timeout=left))
            if reply.get("id") == mid:
                assert "error" not in reply, f"{method}: {reply['error']}"
                return reply.get("result", {})
            self._event(reply)

    def _event(self, e):
        method, p = e.get("method"), e.get("params", {})
        if method == "Runtime.exceptionThrown":
            d = p["exceptionDetails"]
            self.errors.append(d.get("exception", {}).get("description") or d.get("text"))
        elif method == "Runtime.consoleAPICalled" and p.get("type") == "error":
            self.errors.append(" ".join(str(a.get("value", a.get("description"))) for a in p["args"]))
        elif method == "Log.entryAdded" and p["entry"]["level"] == "error":
            self.errors.append(p["entry"]["text"])

    def pump(self, seconds):
        """Let the page run, collecting its events."""
        deadline = time.monotonic() + seconds
        while (left := deadline - time.monotonic()) > 0:
            try:
                self._event(json.loads(self.ws.recv(timeout=left)))
            except TimeoutError:
                break

    def goto(self, url):
        self.call("Page.navigate", {"url": url})

    def eval(self, expression):
        r = self.call("Runtime.evaluate",
                      {"expression": expression, "returnByValue": True, "awaitPromise": True})
        assert "exceptionDetails" not in r, f"{expression}: {r['exceptionDetails']}"
        return r["result"].get("value")

    def wait_for(self, expression, timeout_s=60.0, every_s=0.2):
        deadline = time.monotonic() + timeout_s
        while True:
            value = self.eval(expression)
            if value:
                return value
            assert time.monotonic() < deadline, f"{expression}: still false after {timeout_s} s"
            self.pump(every_s)

    def click(self, x, y):
        for kind in ("mousePressed", "mouseReleased"):
            self.call("Input.dispatchMouseEvent",
                      {"type": kind, "x": x, "y": y, "button": "left", "clickCount": 1})

    def screenshot(self):
        """The page as a BGR image (HEIGHT × WIDTH × 3)."""
        data = self.call("Page.captureScreenshot", {"format": "png"})["data"]
        image = cv2.imdecode(np.frombuffer(base64.b64decode(data), np.uint8), cv2.IMREAD_COLOR)
        assert image.shape[:2] == (HEIGHT, WIDTH), image.shape
        return image

    def close(self):
        try:
            self.ws.close()
        finally:
            self._signal_group(signal.SIGTERM)
            try:
                self.proc.wait(timeout=10)
            except subprocess.TimeoutExpired:
                self._signal_group(signal.SIGKILL)
                self.proc.wait()
            # The helpers of the group exit a moment after the browser.
            deadline = time.monotonic() + 5
            while time.monotonic() < deadline:
                try:
                    shutil.rmtree(self.profile.name)
                    break
                except FileNotFoundError:
                    break
                except OSError:
                    time.sleep(0.1)
            self.profile.cleanup()

    def _signal_group(self, sig):
        try:
            os.killpg(self.proc.pid, sig)
        except ProcessLookupError:
            pass
