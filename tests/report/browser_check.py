#!/usr/bin/env python3
"""Loads a gaitkit report.html in headless Chromium, from the file, and checks what a reader
sees: no console errors (console.error, uncaught exceptions, failed loads), every figure
drawn with marks (its inline SVG has data paths inside gnuplot's plot groups), every figure
left out says why, and every number tagged with a summary.json key shows that key's value at
the decimals the page states. Takes a full-page screenshot.

Talks to Chromium over the DevTools protocol on a pipe (--remote-debugging-pipe: commands on
fd 3, replies on fd 4, NUL-terminated JSON), so it needs only Python's standard library.

Exit 0 when every check passes, 1 otherwise (the failures are printed)."""

import argparse
import base64
import json
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time


class Browser:
    def __init__(self, chromium):
        self.to_browser_r, self.to_browser_w = os.pipe()
        self.from_browser_r, self.from_browser_w = os.pipe()
        self.profile = tempfile.mkdtemp(prefix="gaitkit_chromium_")
        # fd 3 and 4 in the child, whatever numbers the pipes have here.
        command = f'exec "$0" "$@" 3<&{self.to_browser_r} 4>&{self.from_browser_w}'
        args = [chromium, "--headless", "--no-sandbox", "--disable-gpu",
                "--remote-debugging-pipe", "--no-first-run", "--hide-scrollbars",
                "--user-data-dir=" + self.profile, "about:blank"]
        self.process = subprocess.Popen(["bash", "-c", command] + args,
                                        pass_fds=(self.to_browser_r, self.from_browser_w),
                                        stdout=subprocess.DEVNULL, stderr=open(os.environ.get("CHROMIUM_LOG", os.devnull), "w"))
        os.close(self.to_browser_r)
        os.close(self.from_browser_w)
        self.buffer = b""
        self.next_id = 0
        self.events = []

    def _read_message(self, deadline):
        while b"\0" not in self.buffer:
            if time.time() > deadline:
                raise TimeoutError("no reply from chromium")
            chunk = os.read(self.from_browser_r, 1 << 20)
            if not chunk:
                raise RuntimeError("chromium closed the pipe")
            self.buffer += chunk
        message, self.buffer = self.buffer.split(b"\0", 1)
        return json.loads(message)

    def send(self, method, params=None, session=None, timeout=60):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params or {}}
        if session:
            message["sessionId"] = session
        os.write(self.to_browser_w, json.dumps(message).encode() + b"\0")
        deadline = time.time() + timeout
        while True:
            reply = self._read_message(deadline)
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})
            self.events.append(reply)

    def wait_event(self, method, timeout=60):
        deadline = time.time() + timeout
        for i, e in enumerate(self.events):
            if e.get("method") == method:
                return self.events.pop(i)
        while True:
            e = self._read_message(deadline)
            if e.get("method") == method:
                return e
            self.events.append(e)

    def close(self):
        try:
            self.send("Browser.close", timeout=10)
        except Exception:
            pass
        try:
            self.process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.process.kill()
        shutil.rmtree(self.profile, ignore_errors=True)


PAGE_FACTS = r"""(() => {
  const figures = [...document.querySelectorAll('figure.plot')].map(f => {
    const svg = f.querySelector('svg');
    // gnuplot puts each plotted series in a <g id="…gnuplot_plot_N">; axes and borders are
    // outside those groups, so marks inside them are data.
    const groups = svg ? [...svg.querySelectorAll('g[id*="gnuplot_plot_"]')] : [];
    let marks = 0;
    for (const g of groups) marks += g.querySelectorAll('path, rect, polygon, use, circle').length;
    const box = svg ? svg.getBoundingClientRect() : null;
    const left = f.querySelector('.left-out');
    return {id: f.dataset.figure, svg: !!svg, marks: marks,
            width: box ? box.width : 0, height: box ? box.height : 0,
            left_out: left ? left.textContent : null};
  });
  const numbers = [...document.querySelectorAll('span.num')].map(s => ({
    key: s.dataset.key, decimals: +s.dataset.decimals, scale: s.dataset.scale ? +s.dataset.scale : 1,
    null: s.dataset.null === '1', text: s.textContent}));
  const warnings = document.querySelector('#warnings');
  const t = performance.getEntriesByType('navigation')[0];
  return JSON.stringify({figures, numbers,
    warnings: warnings ? {count: +warnings.dataset.warnings, text: warnings.textContent,
                          first_section: document.body.querySelector('section') === warnings} : null,
    stills: [...document.querySelectorAll('figure.still img')].map(i => i.naturalWidth),
    load_ms: t ? t.loadEventEnd : null, height: document.documentElement.scrollHeight});
})()"""


def value_at(summary, key):
    node = summary
    for part in key.split("."):
        if not isinstance(node, dict) or part not in node:
            return None
        node = node[part]
    return node if isinstance(node, (int, float)) and not isinstance(node, bool) else None


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--chromium", default="chromium")
    parser.add_argument("--report", required=True)
    parser.add_argument("--summary", required=True)
    parser.add_argument("--screenshot", required=True)
    parser.add_argument("--width", type=int, default=1100)
    parser.add_argument("--part-height", type=int, default=0,
                        help="also write the page in pieces this tall (SCREENSHOT.partK.png)")
    parser.add_argument("--part-scale", type=float, default=1.0)
    parser.add_argument("--expect-warnings", action="store_true",
                        help="the trial has warnings: the page must show them first")
    parser.add_argument("--expect-all-figures", action="store_true",
                        help="every figure must be drawn (none left out)")
    args = parser.parse_args()
    with open(args.summary) as f:
        summary = json.load(f)
    failures = []
    browser = Browser(args.chromium)
    try:
        target = browser.send("Target.createTarget", {"url": "about:blank"})["targetId"]
        session = browser.send("Target.attachToTarget",
                               {"targetId": target, "flatten": True})["sessionId"]
        for domain in ("Page", "Runtime", "Log"):
            browser.send(domain + ".enable", session=session)
        browser.send("Emulation.setDeviceMetricsOverride",
                     {"width": args.width, "height": 900, "deviceScaleFactor": 1,
                      "mobile": False}, session=session)
        url = "file://" + os.path.abspath(args.report)
        browser.send("Page.navigate", {"url": url}, session=session)
        browser.wait_event("Page.loadEventFired")
        facts = json.loads(browser.send("Runtime.evaluate",
                                        {"expression": PAGE_FACTS, "returnByValue": True},
                                        session=session)["result"]["value"])
        height = min(int(facts["height"]), 16000)
        browser.send("Emulation.setDeviceMetricsOverride",
                     {"width": args.width, "height": height, "deviceScaleFactor": 1,
                      "mobile": False}, session=session)
        shot = browser.send("Page.captureScreenshot", {"format": "png"}, session=session)
        with open(args.screenshot, "wb") as f:
            f.write(base64.b64decode(shot["data"]))
        # Optional pieces of the page (to look at, or a small picture for the README).
        if args.part_height:
            for k, top in enumerate(range(0, height, args.part_height)):
                clip = {"x": 0, "y": top, "width": args.width,
                        "height": min(args.part_height, height - top), "scale": args.part_scale}
                part = browser.send("Page.captureScreenshot", {"format": "png", "clip": clip},
                                    session=session)
                with open(f"{args.screenshot[:-4]}.part{k}.png", "wb") as f:
                    f.write(base64.b64decode(part["data"]))
        # Console errors: console.error/assert, uncaught exceptions, failed loads (Log domain).
        for e in browser.events:
            m, p = e.get("method"), e.get("params", {})
            if m == "Runtime.consoleAPICalled" and p.get("type") in ("error", "assert"):
                failures.append("console error: " + json.dumps(p.get("args"))[:300])
            elif m == "Runtime.exceptionThrown":
                failures.append("exception: " + json.dumps(p.get("exceptionDetails"))[:300])
            elif m == "Log.entryAdded" and p.get("entry", {}).get("level") == "error":
                failures.append("log error: " + p["entry"].get("text", "")[:300])
    finally:
        browser.close()

    drawn = 0
    for fig in facts["figures"]:
        if fig["svg"]:
            drawn += 1
            if fig["marks"] == 0:
                failures.append(f"figure {fig['id']}: SVG has no data marks")
            if fig["width"] < 100 or fig["height"] < 50:
                failures.append(f"figure {fig['id']}: drawn at {fig['width']}x{fig['height']} px")
        elif not fig["left_out"] or len(fig["left_out"].strip()) < 15:
            failures.append(f"figure {fig['id']}: neither drawn nor left out with a reason")
        elif args.expect_all_figures:
            failures.append(f"figure {fig['id']}: left out: {fig['left_out']}")
    if not facts["figures"]:
        failures.append("no figures on the page")

    checked = 0
    for n in facts["numbers"]:
        v = value_at(summary, n["key"])
        if v is None:
            if not n["null"]:
                failures.append(f"{n['key']}: page shows {n['text']!r}, summary.json has none")
            continue
        if n["null"]:
            failures.append(f"{n['key']}: page shows none, summary.json has {v}")
            continue
        expected = f"{v * n['scale']:.{n['decimals']}f}"
        if n["text"] != expected:
            failures.append(f"{n['key']}: page shows {n['text']!r}, summary.json gives {expected}")
        checked += 1
    if checked < 10:
        failures.append(f"only {checked} numbers tagged with summary.json keys")

    summary_warnings = summary.get("quality", {}).get("warnings", [])
    w = facts["warnings"]
    if w is None:
        failures.append("no warnings section")
    else:
        if not w["first_section"]:
            failures.append("the warnings are not the page's first section")
        if w["count"] != len(summary_warnings):
            failures.append(f"page lists {w['count']} warnings, summary.json {len(summary_warnings)}")
        for text in summary_warnings:
            if text not in w["text"]:
                failures.append("warning not shown: " + text[:120])
    if args.expect_warnings and not summary_warnings:
        failures.append("expected a trial with warnings, summary.json has none")

    size = os.path.getsize(args.report)
    print(json.dumps({"report": args.report, "bytes": size, "figures": len(facts["figures"]),
                      "drawn": drawn, "numbers_checked": checked,
                      "warnings": len(summary_warnings), "stills": facts["stills"],
                      "load_ms": facts["load_ms"], "page_height_px": facts["height"],
                      "screenshot": args.screenshot}))
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
