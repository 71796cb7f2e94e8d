#!/usr/bin/env python3
"""The dashboard on a DDS Security domain acts with the identity it is given: with an
operator's it sees the robot and its send runs; with an observer's it sees the robot and the
operator's request, but may not send (403, saying why).

usage: secured_test.py SAYCAN MODEL DOMAIN"""

import json
import os
import subprocess
import sys
import tempfile
import time

sys.dont_write_bytecode = True  # nothing written into the source tree
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from dashboard_process import Dashboard, serve  # noqa: E402

saycan, model, domain = sys.argv[1], sys.argv[2], int(sys.argv[3])


def check(condition, what):
    if not condition:
        raise AssertionError(what)
    print("ok:", what)


def request_state(dashboard, robot, request):
    for r in dashboard.robots().get(robot, {}).get("requests", []):
        if r["request_id"] == request:
            return r["state"]
    return None


def wait_state(dashboard, robot, request, state, timeout):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if request_state(dashboard, robot, request) == state:
            return True
        time.sleep(0.1)
    return False


def main():
    robot = f"secured-{os.getpid()}"
    with tempfile.TemporaryDirectory() as keys:
        run = lambda *args: subprocess.run([saycan, "security", *args], check=True, capture_output=True, timeout=60)
        run("init", keys)
        run("add", keys, "service", "--role", "service", "--robot-id", robot)
        run("add", keys, "operator", "--role", "operator")
        run("add", keys, "observer", "--role", "observer")
        children = []
        try:
            children.append(serve(saycan, domain, robot, model, ("--security", keys + "/service")))
            operator = Dashboard(saycan, domain, ("--security", keys + "/operator"))
            children.append(operator)
            observer = Dashboard(saycan, domain, ("--security", keys + "/observer"))
            children.append(observer)
            operator.wait_for_robots([robot])
            observer.wait_for_robots([robot])
            check(True, "both dashboards see the secured robot")
            status, body = operator.request("POST", f"/api/robots/{robot}/instructions", {"text": "bring me a snack"}, token=operator.token)
            sent = json.loads(body)["request_id"]
            check(status == 202 and wait_state(operator, robot, sent, "SUCCEEDED", 60), "the operator's dashboard's send runs to success")
            check(wait_state(observer, robot, sent, "SUCCEEDED", 10), "the observer's dashboard sees it too")
            status, body = observer.request("POST", f"/api/robots/{robot}/instructions", {"text": "bring me a snack"}, token=observer.token)
            check(status == 403 and "do not allow sending instructions" in json.loads(body)["error"],
                  "the observer's dashboard may not send, and says so with 403")
            check(observer.proc.poll() is None, "and keeps running")
        finally:
            for child in reversed(children):
                child.stop()
    return 0


if __name__ == "__main__":
    sys.exit(main())
