"""A page opened in headless Chromium (Debian's chromium and chromium-driver), driven over the
W3C WebDriver protocol with urllib: no network (a closed one here), a fresh profile each time."""
import json
import os
import shutil
import socket
import subprocess
import tempfile
import time
import urllib.request

CHROMIUM = "/usr/bin/chromium"
DRIVER = "/usr/bin/chromedriver"
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]


def missing():
    """Why the browser cannot run here, or None."""
    absent = [p for p in (CHROMIUM, DRIVER) if not os.access(p, os.X_OK)]
    return None if not absent else (
        f"chromium is not installed ({', '.join(absent)} missing; tools/setup.sh test installs "
        "the Debian packages chromium and chromium-driver)")


class Browser:
    """with Browser() as b: b.open(path); b.script("return ...")"""

    def __enter__(self):
        with socket.socket() as probe:
            probe.bind(("127.0.0.1", 0))
            self.port = probe.getsockname()[1]
        self.profile = tempfile.mkdtemp(prefix="csm-chromium-")
        self.driver = subprocess.Popen([DRIVER, f"--port={self.port}"],
                                       stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        for _ in range(100):
            try:
                self._call("GET", "/status")
                break
            except OSError:
                time.sleep(0.1)
        options = {"binary": CHROMIUM, "args": FLAGS + [f"--user-data-dir={self.profile}"]}
        session = self._call("POST", "/session", {
            "capabilities": {"alwaysMatch": {"goog:chromeOptions": options}}})
        self.session = f"/session/{session['sessionId']}"
        return self

    def __exit__(self, *exc):
        try:
            self._call("DELETE", self.session)
        finally:
            self.driver.terminate()
            self.driver.wait(timeout=30)
            shutil.rmtree(self.profile, ignore_errors=True)

    def _call(self, method, path, body=None):
        data = None if body is None else json.dumps(body).encode()
        request = urllib.request.Request(f"http://127.0.0.1:{self.port}{path}", data=data,
                                         method=method,
                                         headers={"Content-Type": "application/json"})
        with urllib.request.urlopen(request, timeout=120) as response:
            return json.load(response)["value"]

    def open(self, path):
        self._call("POST", f"{self.session}/url", {"url": "file://" + os.path.abspath(path)})

    def script(self, source):
        """Runs `source` (a function body with `return`) in the page; returns its value."""
        return self._call("POST", f"{self.session}/execute/sync", {"script": source, "args": []})
