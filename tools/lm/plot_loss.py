"""Draws the training loss curve (loss log of train.py) as a PNG."""
import argparse
import json

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--log", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--name", default="saycan-lm", help="the model's name, for the title")
    args = ap.parse_args()
    with open(args.log) as f:
        rows = [json.loads(l) for l in f if l.strip()]
    steps = [r["step"] + 1 for r in rows]
    loss = [r["loss"] for r in rows]
    window = 25
    smooth = [sum(loss[max(0, i - window + 1):i + 1]) / len(loss[max(0, i - window + 1):i + 1]) for i in range(len(loss))]
    fig, ax = plt.subplots(figsize=(7, 4), dpi=110)
    ax.plot(steps, loss, color="#9ab", linewidth=0.8, label="loss per step")
    ax.plot(steps, smooth, color="#124", linewidth=1.6, label=f"mean of {window} steps")
    ax.set_yscale("log")
    ax.set_xlabel("step")
    ax.set_ylabel("cross-entropy of the Robot tokens (nats)")
    ax.set_title(f"{args.name} training loss ({rows[-1]['tokens'] / 1e6:.1f} M tokens, {rows[-1]['seconds'] / 60:.0f} min)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(args.out)


if __name__ == "__main__":
    main()
