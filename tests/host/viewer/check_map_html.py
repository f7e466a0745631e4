#!/usr/bin/python3
"""Opens a map.html in Debian's headless Chromium and checks what it drew against map.json.

Drives the browser over the DevTools protocol on a pipe (--remote-debugging-pipe: fds 3 and 4,
NUL-terminated JSON), so nothing but the standard library, Pillow and NumPy is needed. Fails
(exit 1, one line per problem) on any console error or exception, on a count that differs from
map.json / GT.json / the sequence, when a class colour of the map is missing from a screenshot
of the top view, when clicking an object or a frustum does not select it, or when a frame's
picture does not load from disk.

usage: check_map_html.py CHROMIUM MAP.json SEQ PAGE... [--screenshot PNG]
(every PAGE shows MAP.json of the sequence SEQ; --screenshot keeps the first page's top view)
"""
import base64
import io
import json
import os
import pathlib
import select
import signal
import subprocess
import sys
import tempfile
import time

import numpy
from PIL import Image

WIDTH, HEIGHT = 1200, 800
TIMEOUT_S = 30
# The class palette (host/core/class_colors.h), as the independent statement of what each
# class must look like.
PALETTE = {
    "display": (66, 135, 245), "table": (245, 166, 35), "bathtub": (80, 200, 220),
    "trashbin": (140, 140, 60), "sofa": (200, 60, 160), "chair": (230, 60, 50),
    "cabinet": (60, 180, 75), "bookshelf": (150, 90, 40),
}


class Browser:
    """Chromium with the DevTools protocol on fds 3 (commands in) and 4 (replies out)."""

    def __init__(self, chromium, profile):
        to_child, self._to_browser = os.pipe()
        self._from_browser, from_child = os.pipe()

        def fds():  # in the child: the two pipe ends as fds 3 and 4, kept open across exec
            ends = os.dup(to_child), os.dup(from_child)
            os.dup2(ends[0], 3)
            os.dup2(ends[1], 4)

        flags = ["--headless", "--no-sandbox", "--remote-debugging-pipe", "--user-data-dir=" + profile,
                 # WebGL without a GPU: ANGLE on SwiftShader, Chromium's software renderer.
                 "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
                 "--window-size=%d,%d" % (WIDTH, HEIGHT), "--hide-scrollbars", "--mute-audio",
                 "--no-first-run", "--no-default-browser-check", "--disable-extensions", "about:blank"]
        self.process = subprocess.Popen([chromium] + flags, preexec_fn=fds, close_fds=False, start_new_session=True,
                                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_child)
        os.close(from_child)
        self._next_id = 0
        self._buffer = b""
        self.events = []
        self.session = None

    def close(self):
        # Browser.close lets chromium stop its helper processes, which otherwise may still write
        # into the profile while it is removed; whatever is left of the group is then killed.
        try:
            os.write(self._to_browser, json.dumps({"id": self._next_id + 1, "method": "Browser.close"}).encode() + b"\0")
            self.process.wait(timeout=10)
        except (OSError, subprocess.TimeoutExpired):
            pass
        try:
            os.killpg(self.process.pid, signal.SIGKILL)
        except ProcessLookupError:
            pass
        self.process.wait()

    def _read_message(self, deadline):
        while b"\0" not in self._buffer:
            left = deadline - time.monotonic()
            if left <= 0 or not select.select([self._from_browser], [], [], left)[0]:
                raise TimeoutError("no answer from chromium")
            chunk = os.read(self._from_browser, 1 << 20)
            if not chunk:
                raise RuntimeError("chromium closed the pipe")
            self._buffer += chunk
        message, self._buffer = self._buffer.split(b"\0", 1)
        return json.loads(message)

    def call(self, method, session=True, **params):
        self._next_id += 1
        message = {"id": self._next_id, "method": method, "params": params}
        if session and self.session:
            message["sessionId"] = self.session
        os.write(self._to_browser, json.dumps(message).encode() + b"\0")
        deadline = time.monotonic() + TIMEOUT_S
        while True:
            m = self._read_message(deadline)
            if m.get("id") == self._next_id:
                if "error" in m:
                    raise RuntimeError("%s: %s" % (method, m["error"]))
                return m["result"]
            self.events.append(m)

    def wait_for_event(self, method):
        deadline = time.monotonic() + TIMEOUT_S
        while True:
            for i, e in enumerate(self.events):
                if e.get("method") == method:
                    return self.events.pop(i)
            self.events.append(self._read_message(deadline))

    def evaluate(self, expression):
        r = self.call("Runtime.evaluate", expression=expression, returnByValue=True, awaitPromise=True)
        if "exceptionDetails" in r:
            raise RuntimeError("%s: %s" % (expression, r["exceptionDetails"]))
        return r["result"].get("value")

    def wait_until(self, expression, what):
        deadline = time.monotonic() + TIMEOUT_S
        while time.monotonic() < deadline:
            value = self.evaluate(expression)
            if value:
                return value
            time.sleep(0.1)
        raise TimeoutError("waited %d s for %s" % (TIMEOUT_S, what))

    def frames_drawn(self):
        self.evaluate("new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)))")

    def click(self, x, y):
        for kind in ("mousePressed", "mouseReleased"):
            self.call("Input.dispatchMouseEvent", type=kind, x=x, y=y, button="left", clickCount=1)
        self.frames_drawn()

    def screenshot(self):
        png = base64.b64decode(self.call("Page.captureScreenshot", format="png")["data"])
        return png, numpy.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)

    def problems(self):
        """Console errors, exceptions and error log entries seen so far."""
        out = []
        for e in self.events:
            p = e.get("params", {})
            if e.get("method") == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                out.append("console.%s: %s" % (p["type"], " ".join(str(a.get("value", a.get("description"))) for a in p["args"])))
            elif e.get("method") == "Runtime.exceptionThrown":
                d = p["exceptionDetails"]
                out.append("exception: %s" % d.get("exception", {}).get("description", d.get("text")))
            elif e.get("method") == "Log.entryAdded" and p["entry"]["level"] == "error":
                out.append("log: %s %s" % (p["entry"]["text"], p["entry"].get("url", "")))
        return out


def count_color(pixels, rgb, tolerance=4):
    return int((numpy.abs(pixels - numpy.array(rgb)).max(axis=2) <= tolerance).sum())


def check_page(browser, page, map_json, sequence, screenshot_path):
    failures = []
    expect = lambda ok, what: ok or failures.append(what)
    objects = map_json["objects"]
    gt_path = sequence / "gt" / "objects.json"
    gt = json.loads(gt_path.read_text())["objects"] if gt_path.exists() else []
    frames = len(list((sequence / "color").iterdir()))

    browser.events.clear()
    browser.call("Page.navigate", url=page.resolve().as_uri())
    browser.wait_for_event("Page.loadEventFired")
    state = browser.wait_until("window.odamViewerState && window.odamViewerState.ready && "
                               "JSON.stringify(window.odamViewerState)", "window.odamViewerState.ready")
    state = json.loads(state)
    expect(state["webgl"], "no WebGL context")
    expect(state["objects"] == len(objects), "drew %d objects, map.json has %d" % (state["objects"], len(objects)))
    expect(state["objectIds"] == [o["id"] for o in objects], "object ids %s" % state["objectIds"])
    expect(state["groundTruth"] == len(gt), "drew %d ground-truth boxes, GT has %d" % (state["groundTruth"], len(gt)))
    expect(state["pathPoints"] == frames, "camera path of %d points, the sequence has %d frames" % (state["pathPoints"], frames))
    expect(state["frustums"] > 0, "no frustum drawn")
    expect(state["evaluationTables"] == (2 if gt else 0), "%d evaluation tables" % state["evaluationTables"])
    expect(browser.evaluate("Object.isFrozen(window.odamViewerState)"), "the state can be changed")

    # The top view: every upward face is lit to exactly its class colour (viewer.js).
    browser.evaluate("document.querySelector('[data-view=top]').click()")
    browser.frames_drawn()
    png, pixels = browser.screenshot()
    if screenshot_path:
        pathlib.Path(screenshot_path).write_bytes(png)
    present = {o["class"] for o in objects}
    for name, rgb in PALETTE.items():
        n = count_color(pixels, rgb)
        if name in present:
            expect(n >= 50, "class %s: %d pixels of its colour %s in the top view" % (name, n, rgb))
        else:
            expect(n < 10, "class %s is not in the map but %d pixels have its colour" % (name, n))

    # Click the object whose top is highest: from above no object can hide it, but the page's
    # panels can, so the highest of those whose centre falls on the canvas.
    browser.evaluate("for (const id of ['show-frustums', 'show-labels']) document.getElementById(id).click()")
    browser.frames_drawn()

    def canvas_point(o):
        at = browser.evaluate("window.odamViewerState.screenPosition('object', %d)" % o["id"])
        on_canvas = at is not None and browser.evaluate(
            "document.elementFromPoint(%f, %f)?.tagName === 'CANVAS'" % (at["x"], at["y"]))
        return at if on_canvas else None

    reachable = [o for o in objects if canvas_point(o)]
    expect(len(reachable) > 0, "no object's centre falls on the canvas")
    highest = max(reachable, key=lambda o: o["box"]["center"][2] + o["box"]["size"][2] / 2)
    at = canvas_point(highest)
    browser.click(at["x"], at["y"])
    selected = browser.evaluate("window.odamViewerState.selection")
    expect(selected == {"kind": "object", "id": highest["id"]}, "clicked object %d, selection %s" % (highest["id"], selected))
    views = browser.evaluate("[...document.querySelectorAll('#details [data-frame]')].map((b) => +b.dataset.frame)")
    expect(views == highest["observations"], "object %d lists views %s" % (highest["id"], views))

    # Its first view shows that frame's picture, loaded from disk by a relative path.
    browser.evaluate("document.querySelector('#details [data-frame]').click()")
    loaded = browser.wait_until("(() => { const i = document.querySelector('#details img');"
                                " return i && i.complete && i.naturalWidth > 0 && i.getAttribute('src'); })()",
                                "the frame's picture")
    expect(loaded.endswith("/%d.jpg" % highest["observations"][0]), "frame picture %s" % loaded)

    # With every class hidden, a click on a frustum shows its frame.
    browser.evaluate("document.getElementById('show-frustums').click();"
                     "for (const b of document.querySelectorAll('#classes input')) b.click()")
    browser.frames_drawn()
    frame = browser.evaluate("window.odamViewerState.frustumIds[Math.floor(window.odamViewerState.frustumIds.length / 2)]")
    at = browser.evaluate("window.odamViewerState.screenPosition('frame', %d)" % frame)
    browser.click(at["x"], at["y"])
    selected = browser.evaluate("window.odamViewerState.selection")
    expect(selected is not None and selected["kind"] == "frame", "clicked a frustum, selection %s" % selected)

    failures += browser.problems()
    return failures


def main():
    args = sys.argv[1:]
    screenshot = None
    if "--screenshot" in args:
        k = args.index("--screenshot")
        screenshot = args[k + 1]
        del args[k:k + 2]
    if len(args) < 4:
        sys.exit(__doc__)
    chromium, map_path, sequence = args[0], pathlib.Path(args[1]), pathlib.Path(args[2])
    pages = [pathlib.Path(p) for p in args[3:]]
    map_json = json.loads(map_path.read_text())
    failures = []
    with tempfile.TemporaryDirectory() as profile:
        browser = Browser(chromium, profile)
        try:
            target = next(t for t in browser.call("Target.getTargets", session=False)["targetInfos"] if t["type"] == "page")
            browser.session = browser.call("Target.attachToTarget", session=False, targetId=target["targetId"],
                                           flatten=True)["sessionId"]
            for domain in ("Runtime", "Log", "Page"):
                browser.call(domain + ".enable")
            browser.call("Emulation.setDeviceMetricsOverride", width=WIDTH, height=HEIGHT, deviceScaleFactor=1, mobile=False)
            for k, page in enumerate(pages):
                found = check_page(browser, page, map_json, sequence, screenshot if k == 0 else None)
                for f in found:
                    print("%s: %s" % (page, f))
                print("%s: %s" % (page, "ok" if not found else "%d problems" % len(found)))
                failures += found
        finally:
            browser.close()
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
