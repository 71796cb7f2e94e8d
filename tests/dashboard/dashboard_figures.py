#!/usr/bin/env python3
"""The dashboard's figures, measured: how long a score table takes from its publication on
the wire to the page in a real headless Chromium (p50, p95, max); the dashboard's resident
memory with ROBOTS robots' traffic for SECONDS (sampled every few seconds: at the start of the
second half, at the end, the largest, and its growth over the second half extrapolated to an
hour); and the page's weight.

usage: dashboard_figures.py SAYCAN TRAFFIC SCENE DOMAIN [--robots 4] [--seconds 120] [--step-ms 250]
       [--check] (exits 1 naming each figure past its target; 77 without Chromium)"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import threading
import time

sys.dont_write_bytecode = True
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from dashboard_process import Dashboard  # noqa: E402
from devtools import Browser, Page, chromium_path  # noqa: E402

TARGETS = {"latency_p95_ms": 250, "rss_max_mb": 60, "page_bytes": 300 * 1024}


def percentile(values, p):
    ordered = sorted(values)
    return ordered[min(len(ordered) - 1, int(round(p / 100 * (len(ordered) - 1))))]


def slope_per_hour(samples):
    """Least-squares growth of (seconds, MB) samples, in MB per hour."""
    n = len(samples)
    mt = sum(t for t, _ in samples) / n
    mm = sum(m for _, m in samples) / n
    var = sum((t - mt) ** 2 for t, _ in samples)
    return 0.0 if var == 0 else 3600 * sum((t - mt) * (m - mm) for t, m in samples) / var


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("saycan")
    ap.add_argument("traffic")
    ap.add_argument("scene")
    ap.add_argument("domain", type=int)
    ap.add_argument("--robots", type=int, default=4)
    ap.add_argument("--seconds", type=int, default=120)
    ap.add_argument("--step-ms", type=int, default=250)
    ap.add_argument("--check", action="store_true")
    args = ap.parse_args()
    chromium = chromium_path()
    if not chromium:
        print("skipped: no chromium")
        return 77

    dashboard = Dashboard(args.saycan, args.domain)
    browser = None
    traffic = None
    try:
        browser = Browser(chromium)
        page = Page(browser, 1280, 800, network=False)
        page.navigate(dashboard.url + "/")
        page.wait_for("document.getElementById('connection').textContent === 'live'", 20, "the page's event stream")
        traffic = subprocess.Popen([args.traffic, str(args.domain), str(args.robots), str(args.seconds), str(args.step_ms), args.scene],
                                   stdout=subprocess.PIPE, text=True)
        published = {}
        reader = threading.Thread(target=lambda: [published.__setitem__(tuple(line.split()[1:3]), float(line.split()[3]))
                                                  for line in traffic.stdout if line.startswith("table ")])
        reader.start()
        began = time.monotonic()
        rss, errors = [], []
        while traffic.poll() is None:
            rss.append((time.monotonic() - began, dashboard.rss_kb() / 1024))
            # The browser's messages read as they come: a full pipe would stall the browser.
            until = time.monotonic() + 5
            while time.monotonic() < until:
                browser.pump(0.2)
                errors += page.errors()
                browser.events.clear()
        reader.join()
        marks = page.eval("(() => { const m = performance.getEntriesByType('mark').map(e => [e.name, performance.timeOrigin + e.startTime]);"
                          " performance.clearMarks(); return m; })()")
        shown = {tuple(name.split()[1:3]): at for name, at in marks}
        latencies = [shown[key] - at for key, at in published.items() if key in shown]
        second_half = [s for s in rss if s[0] >= args.seconds / 2]
        weight = sum(len(dashboard.request("GET", p)[1].encode()) for p in ("/", "/dashboard.js", "/dashboard.css", "/score_bars.css"))
        figures = {
            "robots": args.robots, "seconds": args.seconds, "tables_published": len(published), "tables_shown": len(latencies),
            "latency_p50_ms": round(statistics.median(latencies), 1), "latency_p95_ms": round(percentile(latencies, 95), 1),
            "latency_max_ms": round(max(latencies), 1),
            "rss_half_mb": round(second_half[0][1], 1), "rss_end_mb": round(rss[-1][1], 1), "rss_max_mb": round(max(m for _, m in rss), 1),
            "rss_growth_mb_per_hour": round(slope_per_hour(second_half), 1), "page_bytes": weight,
            "page_errors": errors + page.errors(),
        }
        print(json.dumps(figures, indent=2))
        if not args.check:
            return 0
        failed = [f"{k} {figures[k]} over {v}" for k, v in TARGETS.items() if figures[k] > v]
        if figures["tables_shown"] < 0.99 * figures["tables_published"]:
            failed.append(f"only {figures['tables_shown']} of {figures['tables_published']} tables shown")
        if figures["page_errors"]:
            failed.append("JavaScript errors")
        for f in failed:
            print("FAIL:", f)
        return 1 if failed else 0
    finally:
        if traffic and traffic.poll() is None:
            traffic.kill()
            traffic.wait()
        if browser:
            browser.close()
        dashboard.stop()


if __name__ == "__main__":
    sys.exit(main())
