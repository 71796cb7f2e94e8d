"""Draws the training loss curve (loss log of train.py) as a PNG."""
import argparse
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path) as f:
        return [json.loads(l) for l in f if l.strip()]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--log", required=True)
    ap.add_argument("--then", action="append", default=[],
                    help="the loss log of a fine-tuning that followed, drawn after it (repeatable)")
    ap.add_argument("--out", required=True)
    ap.add_argument("--name", default="saycan-lm", help="the model's name, for the title")
    args = ap.parse_args()
    parts = [("", read(args.log))]
    parts += [(f"fine-tuning {i}: " if len(args.then) > 1 else "fine-tuning: ", read(p))
              for i, p in enumerate(args.then, 1)]
    fig, ax = plt.subplots(figsize=(7, 4), dpi=110)
    window, offset, tokens, seconds = 25, 0, 0, 0.0
    colours = (("#9ab", "#124"), ("#e9b", "#812"), ("#bd9", "#361"))
    for (label, rows), (raw, mean) in zip(parts, colours * len(parts)):
        steps = [offset + r["step"] + 1 for r in rows]
        loss = [r["loss"] for r in rows]
        smooth = [sum(loss[max(0, i - window + 1):i + 1]) / len(loss[max(0, i - window + 1):i + 1])
                  for i in range(len(loss))]
        ax.plot(steps, loss, color=raw, linewidth=0.8, label=f"{label}loss per step")
        ax.plot(steps, smooth, color=mean, linewidth=1.6, label=f"{label}mean of {window} steps")
        offset, tokens, seconds = steps[-1], tokens + rows[-1]["tokens"], seconds + rows[-1]["seconds"]
    ax.set_yscale("log")
    ax.set_xlabel("step")
    ax.set_ylabel("cross-entropy of the Robot tokens (nats)")
    ax.set_title(f"{args.name} training loss ({tokens / 1e6:.1f} M tokens, {seconds / 60:.0f} min)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.out)


if __name__ == "__main__":
    main()
