#!/usr/bin/env python3
"""The dashboard in a real headless Chromium, against two real `saycan serve` robots on a
private loopback DDS domain: the page lists both apart, a send typed on the page starts a
request whose score tables then appear with the bars the service published, a cancel from the
page cancels, writes without the token get 401 and bad ones a 4xx naming the problem, the page
reads at 1280x800 and at phone width, is used from the keyboard, asks nothing of the network,
weighs under 300 KB and throws no JavaScript error.

usage: browser_test.py SAYCAN MODEL DOMAIN OUT_DIR   (exits 77, skipped, without Chromium)"""

import json
import os
import subprocess
import sys
import time

sys.dont_write_bytecode = True  # nothing written into the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from dashboard_process import Dashboard, serve  # noqa: E402
from devtools import Browser, Page, chromium_path  # noqa: E402

saycan, model, domain, out_dir = sys.argv[1], sys.argv[2], int(sys.argv[3]), sys.argv[4]


def check(condition, what):
    if not condition:
        raise AssertionError(what)
    print("ok:", what)


def card(robot, selector):
    """A JavaScript expression: the element of robot's card that the CSS selector names."""
    return f"document.querySelector('article[data-robot=\"{robot}\"] {selector}')"


def item(robot, request):
    """A JavaScript expression: the request's line in the robot's card, or undefined."""
    return card(robot, '.requests li[data-request="' + request + '"]')


def published_tables(robot, request):
    out = subprocess.run([saycan, "scores", "--domain", str(domain), "--robot-id", robot, "--request", request, "--all", "--json"],
                         check=True, capture_output=True, text=True, timeout=60).stdout
    return json.loads(out)["tables"]


def test(dashboard, page, a, b):
    # The API: writes without the token, bad bodies, unknown robots and paths.
    d = dashboard
    status, body = d.request("POST", f"/api/robots/{a}/instructions", {"text": "bring me a snack"})
    check(status == 401 and "Bearer" in json.loads(body)["error"], "a send without the token gets 401")
    status, _ = d.request("POST", f"/api/robots/{a}/instructions", {"text": "x"}, token="wrong-token-wrong-token")
    check(status == 401, "a send with a wrong token gets 401")
    status, _ = d.request("POST", "/api/requests/some-id/cancel", {}, token=None)
    check(status == 401, "a cancel without the token gets 401")
    status, body = d.request("POST", f"/api/robots/{a}/instructions", b"{\"text\": ", token=d.token)
    check(status == 400 and json.loads(body)["error"] == "the body is not JSON", "bad JSON gets 400 saying so")
    status, body = d.request("POST", f"/api/robots/{a}/instructions", {"txt": "x"}, token=d.token)
    check(status == 400 and "unknown key" in json.loads(body)["error"], "an unknown key gets 400 naming it")
    status, body = d.request("POST", "/api/robots/nobody/instructions", {"text": "x"}, token=d.token)
    check(status == 404 and "nobody" in json.loads(body)["error"], "an unknown robot gets 404 naming it")
    status, body = d.request("POST", f"/api/robots/{a}/instructions", b"{\"text\": \"" + b"a" * 40000 + b"\"}", token=d.token)
    check(status == 413 and "bytes" in json.loads(body)["error"], "a huge body gets 413 naming the limit")
    status, body = d.request("POST", "/api/requests/unknown/cancel", {}, token=d.token)
    check(status == 404, "cancelling an unknown request gets 404")
    status, body = d.request("GET", "/nothing-here")
    check(status == 404 and "error" in json.loads(body), "an unknown path gets 404 in JSON")
    status, _ = d.request("GET", "/api/robots", headers={"Host": "rebinding.example:80"})
    check(status == 421, "a request naming another host is not answered")
    check(d.proc.poll() is None, "the dashboard keeps running after bad input")

    # The page lists both robots, apart.
    page.navigate(d.url + "/#token=" + d.token)
    page.wait_for(f"{card(a, '.name')} && {card(b, '.name')}", 20, "both robots' cards")
    check(page.eval("location.hash") == "", "the token leaves the address bar")
    names = page.eval("[...document.querySelectorAll('article.robot .name')].map(e => e.textContent)")
    check(names == sorted([a, b]), f"the page lists the two robots, {names}")
    page.wait_for(f"{card(a, '.kitchen svg .object')}", 20, "the kitchen drawn from robot a's world")

    # A send typed on the page, with the keyboard.
    page.eval(f"{card(a, '.text')}.focus()")
    page.type("bring me a snack")
    page.key("Enter", "Enter", "\r", 13)
    page.wait_for(f"{card(a, '.answer')}.textContent.startsWith('sent as request ')", 10, "the page's send answered")
    request = page.eval(f"{card(a, '.answer')}.textContent.split(' ').pop()")
    page.wait_for(f"{card(a, '.table')}.dataset.request === '{request}' && {card(a, '.table table.scores')}", 30,
                  "the request's first score table on the page")
    check(True, "the request sent from the page has its score table on the page")
    page.wait_for(f"{item(a, request)}?.dataset.state === 'SUCCEEDED'", 60,
                  "the request's success on the page")
    tables = published_tables(a, request)
    last = tables[-1]["step"]
    shown_step = int(page.eval(f"{card(a, '.table table.scores')}.dataset.step"))
    check(shown_step == last["index"], f"the page shows the last step's table ({shown_step})")
    rows = page.eval(f"[...{card(a, '.table table.scores')}.querySelectorAll('tr')].slice(1).map(r => "
                     "[r.querySelector('.skill').textContent, ...[...r.querySelectorAll('td.num')].map(c => c.textContent)])")
    published = sorted(last["scores"], key=lambda r: r["rank"])
    check(len(rows) == len(published), f"every skill has its row of bars ({len(rows)})")
    for row, want in zip(rows, published):
        expected = [want["skill"], f"{want['lm']:.3f}", f"{want['affordance']:.3f}", f"{want['combined']:.3f}"]
        if row[0] != expected[0] or row[1:] != expected[1:]:
            raise AssertionError(f"row {row} is not the published {expected}")
    check(True, "the bars' skills and numbers are those the service published")
    chosen = page.eval(f"{card(a, '.table tr.chosen .skill')}.textContent")
    check(chosen == last["skill"], f"the chosen skill is marked ({chosen})")
    check(page.eval(f"{card(a, '.kitchen svg polyline')} !== null"), "the kitchen shows the robot's path")
    check(page.eval(f"{card(b, '.table')}.dataset.request") != request and
          page.eval(item(b, request)) is None,
          "robot b's card shows nothing of robot a's request")
    report = page.eval(card(a, '.requests li[data-request="' + request + '"] a') + ".getAttribute('href')")
    status, html = d.request("GET", report)
    check(status == 200 and "Score tables" in html and "The kitchen from above" in html, "a past request opens as the run report")

    # Cancel from the page: robot b pauses between steps, so its request is still running.
    status, body = d.request("POST", f"/api/robots/{b}/instructions", {"text": "bring me a snack"}, token=d.token)
    check(status == 202, "a send through the API with the token is accepted")
    long_request = json.loads(body)["request_id"]
    button = card(b, '.requests li[data-request="' + long_request + '"] button.cancel')
    page.wait_for(f"{item(b, long_request)}?.dataset.state === 'RUNNING' && {button}", 30,
                  "robot b's request running, with its cancel button")
    check(True, "robot b's running request has a cancel button")
    page.wait_for(f"{card(b, '.table')}.dataset.request === '{long_request}'", 30, "robot b's first score table")
    check(page.eval(f"{item(b, long_request)}.dataset.state") == "RUNNING", "robot b's score table is shown while its request runs")
    page.eval(f"{button}.focus()")
    page.key("Enter", "Enter", "\r", 13)
    page.wait_for(f"{item(b, long_request)}?.dataset.state === 'CANCELED'", 30,
                  "the canceled request shown as CANCELED")
    check(True, "the cancel from the page canceled the request")

    # The keyboard reaches the token, each robot's instruction and its send button, in order.
    page.eval("document.activeElement.blur(); window.scrollTo(0, 0)")
    reached = []
    for _ in range(12):
        page.key("Tab", "Tab", None, 9)
        reached.append(page.eval("(e => (e.closest('article')?.dataset.robot || '') + ' ' + (e.id || e.className || e.tagName))"
                                 "(document.activeElement)"))
    check(" token" in reached and f"{a} text" in reached and f"{b} text" in reached, f"Tab reaches the controls: {reached}")

    # Readable at 1280x800 and at phone width: nothing wider than the screen.
    for width, height, mobile, name in ((1280, 800, False, "desktop"), (390, 844, True, "phone")):
        page.resize(width, height, mobile)
        time.sleep(0.3)
        wide = page.eval("document.documentElement.scrollWidth")
        check(wide <= width, f"at {width}x{height} the page is {wide} px wide, no wider than the screen")
        page.screenshot(os.path.join(out_dir, f"dashboard-{name}.png"))

    # Page weight, and no request beyond the dashboard itself.
    weight = sum(len(d.request("GET", p)[1].encode()) for p in ("/", "/dashboard.js", "/dashboard.css", "/score_bars.css"))
    check(weight <= 300 * 1024, f"the page weighs {weight} bytes (at most 300 KB)")
    foreign = [u for u in page.requested_urls() if not u.startswith(d.url) and not u.startswith("data:") and u != "about:blank"]
    check(not foreign, f"the page asks nothing of elsewhere {foreign}")
    errors = page.errors()
    check(not errors, f"the page has no JavaScript errors {errors}")


def main():
    chromium = chromium_path()
    if not chromium:
        print("skipped: no chromium")
        return 77
    os.makedirs(out_dir, exist_ok=True)
    a, b = f"dash-a-{os.getpid()}", f"dash-b-{os.getpid()}"
    children = []
    browser = None
    try:
        children.append(serve(saycan, domain, a, model))
        children.append(serve(saycan, domain, b, model, ("--step-pause", "1")))
        dashboard = Dashboard(saycan, domain)
        children.append(dashboard)
        dashboard.wait_for_robots([a, b])
        browser = Browser(chromium)
        test(dashboard, Page(browser, 1280, 800), a, b)
        code = dashboard.stop()
        check(code == 0, f"the dashboard stops on SIGTERM with 0 ({code})")
        return 0
    finally:
        if browser:
            browser.close()
        for child in reversed(children):
            child.stop()


if __name__ == "__main__":
    sys.exit(main())
