"""What the checks of the dialogue plans share: the kitchen and its skill list as `saycan` gives
it, and a failure that names the check."""
import argparse
import json
import os
import subprocess
import sys

from dialogues import Skills
from lexicon import Lexicon

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def kitchen(doc):
    """(lexicon, skills) of the scene named on the command line (`--saycan`, `--scene`)."""
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--saycan", required=True)
    ap.add_argument("--scene", default=os.path.join(ROOT, "models/scenes/kitchen.json"))
    args = ap.parse_args()
    lexicon = Lexicon(args.scene)
    entries = json.loads(subprocess.run([args.saycan, "skills", "--json"], check=True, capture_output=True,
                                        text=True).stdout)["skills"]
    return lexicon, Skills(entries, lexicon)


def checker(name):
    def check(ok, what):
        if not ok:
            print(f"{name}: {what}", file=sys.stderr)
            sys.exit(1)
    return check
