"""Teacher-forced top-1 of the torch model over held-out dialogues: for every step of every
plan, the prompt is the header, the Scene line (where the entry has "initial"), "Human: ..." and
"Robot:" with the correct steps so far, then " <k>."; every skill text is scored as " " + text
by its summed log-probability; the step counts as right when the best is one of "accept"."""
import argparse
import json
import sys

import sentencepiece as spm
import torch

from dialogues import scene_line
from export_gguf import load_checkpoint
from model import prefix_cache, score_candidates


def prompt_of(header, entry, k):
    lines = header
    if "initial" in entry:
        lines += scene_line(entry["initial"]) + "\n"
    lines += "Human: " + entry["instruction"] + "\nRobot:"
    failed = set(entry.get("failed", []))
    for i in range(k):
        lines += f" {i + 1}. {entry['plan'][i]}{' (failed)' if i in failed else ''},"
    return lines + f" {k + 1}."


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--checkpoint", required=True)
    ap.add_argument("--tokenizer", required=True)
    ap.add_argument("--heldout", required=True)
    ap.add_argument("--skills", required=True)
    ap.add_argument("--header", required=True)
    ap.add_argument("--limit", type=int, default=0)
    ap.add_argument("--json", action="store_true")
    args = ap.parse_args()
    torch.set_num_threads(1)
    model = load_checkpoint(args.checkpoint)
    sp = spm.SentencePieceProcessor(model_file=args.tokenizer)
    with open(args.skills) as f:
        skills = [s["text"] for s in json.load(f)["skills"]]
    cand = [sp.encode(" " + s) for s in skills]
    with open(args.header) as f:
        header = f.read()
    with open(args.heldout) as f:
        entries = [json.loads(l) for l in f if l.strip()]
    if args.limit:
        entries = entries[:: max(1, len(entries) // args.limit)]
    head = [sp.bos_id()] + sp.encode(header)
    cache = prefix_cache(model, head)
    right, total, by_family, wrong = 0, 0, {}, []
    for e in entries:
        fam = by_family.setdefault(e["family"], [0, 0])
        for k in range(len(e["plan"])):
            tokens = [sp.bos_id()] + sp.encode(prompt_of(header, e, k))
            if tokens[:len(head)] != head:
                raise SystemExit("eval_top1: the header does not tokenize the same inside the prompt")
            scores = score_candidates(model, tokens, cand, cache)
            best = skills[max(range(len(skills)), key=lambda i: scores[i])]
            ok = best in e["accept"][k]
            right += ok
            total += 1
            fam[0] += ok
            fam[1] += 1
            if not ok and len(wrong) < 40:
                wrong.append((e["instruction"], k, best, e["accept"][k][:3]))
    result = {"top1": right / max(total, 1), "steps": total, "instructions": len(entries),
              "families": {f: round(a / b, 4) for f, (a, b) in sorted(by_family.items())}}
    if args.json:
        print(json.dumps(result))
    else:
        print(f"top1 {result['top1']:.4f} over {total} steps of {len(entries)} instructions")
        for f, v in result["families"].items():
            print(f"  {f:14s} {v:.3f}")
        for w in wrong:
            print("  wrong:", w, file=sys.stderr)


if __name__ == "__main__":
    main()
