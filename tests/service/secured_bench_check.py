#!/usr/bin/env python3
"""The cost of DDS Security: `saycan bench service --secure` measures the same load unsecured
and secured in one run; neither may lose a request, and the secured 95th percentile from
sending to ACCEPTED may be at most three times the unsecured one."""
import json
import subprocess
import sys

saycan, model, domain = sys.argv[1:4]
run = subprocess.run([saycan, "bench", "service", "--secure", "--json", "--domain", domain, "--model", model],
                     capture_output=True, text=True, check=False)
if run.returncode != 0:
    sys.exit(f"saycan bench service --secure exited {run.returncode}: {run.stderr.strip()}")
secured = json.loads(run.stdout)
unsecured = secured["unsecured"]
print(f"accepted p95: unsecured {unsecured['accepted_p95_ms']:.2f} ms, secured {secured['accepted_p95_ms']:.2f} ms "
      f"({secured['accepted_p95_ratio']:.2f}x); final p95: unsecured {unsecured['final_p95_ms']:.1f} ms, "
      f"secured {secured['final_p95_ms']:.1f} ms ({secured['final_p95_ratio']:.2f}x); lost {unsecured['lost']} and {secured['lost']}")
if secured["lost"] or unsecured["lost"]:
    sys.exit("requests were lost")
if secured["accepted_p95_ratio"] > 3.0:
    sys.exit(f"secured accepted p95 is {secured['accepted_p95_ratio']:.2f}x the unsecured one (at most 3x)")
