"""`saycan serve` and `saycan dashboard` as child processes on a private loopback domain, for
the dashboard's browser test and its figures."""

import json
import os
import signal
import subprocess
import time
import urllib.error
import urllib.request


class Child:
    def __init__(self, args, ready, timeout=60):
        self.log = open(os.devnull, "w")
        self.proc = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        self.lines = []
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            line = self.proc.stdout.readline()
            if not line:
                raise RuntimeError(f"{args[1]} exited: {''.join(self.lines)}")
            self.lines.append(line)
            if ready(line):
                self.ready_line = line
                return
        raise RuntimeError(f"{args[1]} was not ready within {timeout} s: {''.join(self.lines)}")

    def stop(self):
        """SIGTERM and the exit status."""
        if self.proc.poll() is None:
            self.proc.send_signal(signal.SIGTERM)
        try:
            return self.proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            return self.proc.wait()


def serve(saycan, domain, robot, model, extra=()):
    return Child([saycan, "serve", "--domain", str(domain), "--robot-id", robot, "--model", model, *extra],
                 lambda line: " ready on DDS domain " in line)


class Dashboard(Child):
    def __init__(self, saycan, domain, extra=()):
        super().__init__([saycan, "dashboard", "--domain", str(domain), "--listen", "127.0.0.1:0", "--json", *extra],
                         lambda line: line.startswith("{"))
        ready = json.loads(self.ready_line)
        self.url, self.token = ready["url"].rstrip("/"), ready.get("token")

    def request(self, method, path, body=None, token=None, headers=None):
        """(status, body as text) of one HTTP request."""
        data = body if isinstance(body, bytes) else None if body is None else json.dumps(body).encode()
        request = urllib.request.Request(self.url + path, data=data, method=method, headers=headers or {})
        if token:
            request.add_header("Authorization", "Bearer " + token)
        if data is not None:
            request.add_header("Content-Type", "application/json")
        try:
            with urllib.request.urlopen(request, timeout=10) as response:
                return response.status, response.read().decode()
        except urllib.error.HTTPError as e:
            return e.code, e.read().decode()

    def robots(self):
        return {r["robot_id"]: r for r in json.loads(self.request("GET", "/api/robots")[1])["robots"]}

    def wait_for_robots(self, robots, timeout=30):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            if set(robots) <= set(self.robots()):
                return
            time.sleep(0.1)
        raise AssertionError(f"the dashboard did not hear of {robots} within {timeout} s: {self.robots()}")

    def rss_kb(self):
        with open(f"/proc/{self.proc.pid}/status") as f:
            for line in f:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
        raise RuntimeError("no VmRSS")
