"""Headless Chromium driven over the DevTools protocol on a pipe (--remote-debugging-pipe), stdlib only.

Chromium reads JSON commands, each ended by a NUL byte, on its file descriptor 3 and writes the
replies and events on its descriptor 4. One browser serves every page a test opens.
"""

from __future__ import annotations

import base64
import json
import os
import select
import subprocess
import time
from dataclasses import dataclass, field
from pathlib import Path

TIMEOUT_S = 120.0
# What a page must not produce: a console call of these types, an uncaught exception, a log error.
CONSOLE_FAILURES = {"error", "warning", "assert"}


@dataclass
class PageVisit:
    """A page after its load event: the problems it reported and the value of an expression."""

    problems: list[str] = field(default_factory=list)
    value: object = None


class Chromium:
    """A headless Chromium process and its DevTools pipe (a context manager)."""

    def __init__(self, executable: str, profile: Path, log: Path) -> None:
        """Start Chromium with its DevTools pipe on descriptors 3 and 4."""
        to_browser, self._commands = os.pipe()
        self._replies, from_browser = os.pipe()

        def as_descriptors_3_and_4() -> None:
            """In the child, before exec: the pipe ends where Chromium looks for them."""
            os.dup2(to_browser, 3)
            os.dup2(from_browser, 4)

        self._log = log.open("wb")
        self.process = subprocess.Popen(
            [executable, "--headless=new", "--no-sandbox", "--disable-gpu", "--hide-scrollbars", "--no-first-run",
             "--disable-extensions", "--disable-background-networking", "--disable-component-update", "--mute-audio",
             f"--user-data-dir={profile}", "--remote-debugging-pipe", "about:blank"],
            pass_fds=(3, 4), preexec_fn=as_descriptors_3_and_4, stdin=subprocess.DEVNULL, stdout=self._log,
            stderr=self._log)
        os.close(to_browser)
        os.close(from_browser)
        self._buffer = b""
        self._last_id = 0
        self._pending: list[dict] = []  # events read while waiting for something else

    def __enter__(self) -> Chromium:
        """The browser."""
        return self

    def __exit__(self, *exc: object) -> None:
        """Close the browser (kill it if it does not answer)."""
        try:
            self.call("Browser.close")
        except (OSError, EOFError, TimeoutError):
            self.process.kill()
        self.process.wait(timeout=30)
        os.close(self._commands)
        os.close(self._replies)
        self._log.close()

    def _read(self) -> dict:
        """The next message from Chromium (TimeoutError after TIMEOUT_S of silence)."""
        deadline = time.monotonic() + TIMEOUT_S
        while b"\0" not in self._buffer:
            if not select.select([self._replies], [], [], max(0.0, deadline - time.monotonic()))[0]:
                raise TimeoutError(f"Chromium said nothing for {TIMEOUT_S:g} s")
            chunk = os.read(self._replies, 1 << 20)
            if not chunk:
                raise EOFError("Chromium closed its DevTools pipe")
            self._buffer += chunk
        message, _, self._buffer = self._buffer.partition(b"\0")
        return json.loads(message)

    def call(self, method: str, params: dict | None = None, session: str | None = None) -> dict:
        """Send a command and return its result (events that arrive meanwhile are kept)."""
        self._last_id += 1
        command = {"id": self._last_id, "method": method, "params": params or {}}
        if session:
            command["sessionId"] = session
        os.write(self._commands, json.dumps(command).encode() + b"\0")
        while True:
            message = self._read()
            if message.get("id") == self._last_id:
                if "error" in message:
                    raise RuntimeError(f"{method}: {message['error']}")
                return message.get("result", {})
            self._pending.append(message)

    def wait_for(self, event: str, session: str) -> dict:
        """The next event `event` of the page `session`."""
        for k, message in enumerate(self._pending):
            if message.get("method") == event and message.get("sessionId") == session:
                return self._pending.pop(k)
        while True:
            message = self._read()
            if message.get("method") == event and message.get("sessionId") == session:
                return message
            self._pending.append(message)

    def problems(self, session: str) -> list[str]:
        """The console errors and warnings, uncaught exceptions and log errors of `session` so far."""
        found = []
        for message in self._pending:
            if message.get("sessionId") != session:
                continue
            method, params = message.get("method"), message.get("params", {})
            if method == "Runtime.consoleAPICalled" and params.get("type") in CONSOLE_FAILURES:
                texts = [str(a.get("value", a.get("description", ""))) for a in params.get("args", [])]
                found.append(f"console.{params['type']}: {' '.join(texts)}")
            elif method == "Runtime.exceptionThrown":
                details = params.get("exceptionDetails", {})
                found.append(f"exception: {details.get('exception', {}).get('description', details.get('text', ''))}")
            elif method == "Log.entryAdded" and params.get("entry", {}).get("level") == "error":
                found.append(f"log: {params['entry'].get('text', '')}")
        return found

    def visit(self, url: str, expression: str, screenshot: Path, width: int = 1280, height: int = 2400) -> PageVisit:
        """Open `url` in a new tab, wait for its load and two frames, evaluate `expression` (its JSON
        value), save a PNG screenshot of the window, and collect the problems the page reported."""
        target = self.call("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = self.call("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Page", "Runtime", "Log"):
            self.call(f"{domain}.enable", session=session)
        self.call("Emulation.setDeviceMetricsOverride",
                  {"width": width, "height": height, "deviceScaleFactor": 1, "mobile": False}, session=session)
        self.call("Page.navigate", {"url": url}, session=session)
        self.wait_for("Page.loadEventFired", session)
        settled = "new Promise(done => requestAnimationFrame(() => requestAnimationFrame(done)))"
        self.call("Runtime.evaluate", {"expression": settled, "awaitPromise": True}, session=session)
        value = self.call("Runtime.evaluate", {"expression": f"JSON.stringify({expression})", "returnByValue": True},
                          session=session)["result"].get("value")
        image = self.call("Page.captureScreenshot", {"format": "png"}, session=session)["data"]
        screenshot.write_bytes(base64.b64decode(image))
        visit = PageVisit(problems=self.problems(session), value=json.loads(value) if value else None)
        self.call("Target.closeTarget", {"targetId": target})
        return visit
