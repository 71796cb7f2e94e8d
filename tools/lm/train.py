"""Trains the planning LM on the dialogues, on the CPU, seeded.

Each training window of n_ctx tokens is BOS, then (in 30% of them) the planner's few-shot
header, then dialogues packed one after another, each followed by a blank line, as in the
planner's prompt. The loss is on the Robot part of the dialogues that are not the header: the
numbered steps, the "(failed)" marks and "done.".
"""
import argparse
import ctypes
import hashlib
import json
import math
import os
import random
import signal
import sys
import time

import numpy as np
import sentencepiece as spm
import torch
import torch.nn.functional as F

import material
from model import Config, LlamaModel

ROBOT = "Robot:"


def encode_dialogue(sp, text, newline):
    """(tokens, loss mask) of one dialogue's lines, each ended by the newline byte token."""
    tokens, mask = [], []
    for line in text.split("\n"):
        if line.startswith(ROBOT):
            head, rest = sp.encode(ROBOT), sp.encode(line[len(ROBOT):])
            tokens += head + rest + [newline]
            mask += [0] * len(head) + [1] * (len(rest) + 1)
        else:
            t = sp.encode(line) + [newline]
            tokens += t
            mask += [0] * len(t)
    return tokens, mask


def split_dialogues(text):
    return [d for d in text.split("\n\n") if d.strip()]


def build_windows(dialogues, header, sp, n_ctx, seed, header_share=0.3):
    """Packs the encoded dialogues into windows; returns int32 tokens and uint8 masks [N, n_ctx]."""
    newline = sp.piece_to_id("<0x0A>")
    bos = sp.bos_id()
    encoded = [encode_dialogue(sp, d, newline) for d in dialogues]
    # A blank line (one more newline) follows each dialogue.
    encoded = [(t + [newline], m + [0]) for t, m in encoded]
    head_tokens = []
    for d in split_dialogues(header):
        head_tokens += encode_dialogue(sp, d, newline)[0] + [newline]
    rng = random.Random(seed)
    order = list(range(len(encoded)))
    rng.shuffle(order)
    windows_t, windows_m = [], []
    i = 0
    while i < len(order):
        t, m = [bos], [0]
        if rng.random() < header_share:
            t += head_tokens
            m += [0] * len(head_tokens)
        while i < len(order) and len(t) + len(encoded[order[i]][0]) <= n_ctx:
            dt, dm = encoded[order[i]]
            t += dt
            m += dm
            i += 1
        if len(t) == 1 + (len(head_tokens) if len(m) > 1 and not any(m) else 0) and i < len(order):
            i += 1  # a dialogue longer than a window: dropped
            continue
        pad = n_ctx - len(t)
        windows_t.append(t + [0] * pad)
        windows_m.append(m + [0] * pad)
    return np.array(windows_t, dtype=np.int32), np.array(windows_m, dtype=np.uint8)


def glove_rows(sp, dim, use_glove=True):
    """[vocab, dim] unit GloVe vectors for tokens that are a whole word ("▁word"), else 0; all 0
    without use_glove, every token then as a word GloVe does not know."""
    rows = np.zeros((sp.get_piece_size(), dim), dtype=np.float32)
    if not use_glove:
        return torch.from_numpy(rows)
    words, vectors = material.glove()
    if vectors.shape[1] != dim:
        sys.exit(f"train: the GloVe vectors in {material.CACHE} have {vectors.shape[1]} dimensions, not {dim}")
    index = {w: i for i, w in enumerate(words)}
    for t in range(sp.get_piece_size()):
        piece = sp.id_to_piece(t)
        if not piece.startswith("\u2581") or len(piece) < 2:
            continue
        w = piece[1:].lower()
        if w in index:
            v = vectors[index[w]]
            rows[t] = v / np.linalg.norm(v)
    return torch.from_numpy(rows)


def file_digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def run_identity(args):
    """What makes two runs the same training: the inputs' contents and every setting but where
    files go, the thread count and how often it saves."""
    settings = {k: v for k, v in vars(args).items()
                if k not in ("corpus", "header", "tokenizer", "init", "out", "log", "threads", "save_every", "resume",
                             "bench", "no_glove")}
    # A training from random weights with GloVe vectors keeps the identity it had before --init
    # and --no-glove existed.
    settings.update({k: file_digest(getattr(args, k)) for k in ("corpus", "header", "tokenizer", "init")
                     if getattr(args, k)})
    if args.no_glove:
        settings["no_glove"] = True
    return settings


def resume(args, run, model, opt, gen):
    """Restores the training saved at args.out; returns (steps done, tokens seen, seconds spent),
    or None when that training has already finished."""
    ckpt = torch.load(args.out, map_location="cpu")
    if "run" not in ckpt:
        sys.exit(f"train: --resume: {args.out} does not say how it was trained")
    differ = sorted(k for k in run.keys() | ckpt["run"].keys() if run.get(k) != ckpt["run"].get(k))
    if differ:
        sys.exit(f"train: --resume: {args.out} was trained with other {', '.join(differ)}")
    if "resume" not in ckpt:
        return None
    saved = ckpt["resume"]
    model.load_state_dict(ckpt["state"])
    opt.load_state_dict(saved["optimizer"])
    gen.set_state(saved["generator"])
    return ckpt["steps"], saved["tokens"], saved["seconds"]


def open_log(path, first):
    """The loss log, keeping the lines of the steps before `first` when resuming."""
    kept = []
    if first:
        with open(path) as f:
            kept = [line for line in f if json.loads(line)["step"] < first]
        if len(kept) != first:
            sys.exit(f"train: --resume: {path} has {len(kept)} of the {first} steps done")
    log = open(path, "w")
    log.writelines(kept)
    return log


def limit_blas_threads(n):
    """torch.set_num_threads does not reach the OpenBLAS that Debian's torch calls through the
    system's BLAS: its own pool would run beside torch's threads, and two trainings on one thread
    each would spin on each other's cores (at about 60% of their speed, measured)."""
    with open("/proc/self/maps") as f:
        libs = {path for path in (line.split()[-1] for line in f) if path.startswith("/") and "openblas" in path}
    for lib in sorted(libs):
        blas = ctypes.CDLL(lib)
        if hasattr(blas, "openblas_set_num_threads"):
            blas.openblas_set_num_threads(n)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--corpus", required=True)
    ap.add_argument("--header", required=True)
    ap.add_argument("--tokenizer", required=True)
    ap.add_argument("--out", required=True, help="checkpoint (.pt)")
    ap.add_argument("--log", required=True, help="loss log (.jsonl)")
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--batch", type=int, default=12)
    ap.add_argument("--lr", type=float, default=2e-3)
    ap.add_argument("--n-ctx", type=int, default=512)
    ap.add_argument("--n-embd", type=int, default=256)
    ap.add_argument("--n-layer", type=int, default=6)
    ap.add_argument("--n-head", type=int, default=4)
    ap.add_argument("--n-ff", type=int, default=768)
    ap.add_argument("--own-penalty", type=float, default=0.05)
    ap.add_argument("--negatives", type=int, default=1024)
    ap.add_argument("--full-positions", type=int, default=256)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--bf16", action="store_true",
                    help="matrix products in bfloat16 (weights, the residual stream and losses stay float32); "
                         "several times faster on CPUs with AVX512-BF16")
    ap.add_argument("--no-glove", action="store_true",
                    help="no GloVe vectors (nothing fetched): every token's embedding is its learned part "
                         "alone, as for a word GloVe does not know; for tests of the training")
    ap.add_argument("--bench", type=int, default=0, help="time this many steps and stop")
    ap.add_argument("--save-every", type=int, default=0, help="also save the checkpoint every N steps")
    ap.add_argument("--init", default="",
                    help="start from the weights of this checkpoint (of the same shape) instead of random "
                         "ones, with a fresh optimizer and a short warm-up: fine-tuning on another corpus (with "
                         "--resume, the checkpoint at --out is continued instead)")
    ap.add_argument("--resume", action="store_true",
                    help="continue the training whose checkpoint --out holds, saved by --save-every or "
                         "on SIGINT/SIGTERM, with the same corpus and settings")
    args = ap.parse_args()
    if args.resume and args.bench:
        sys.exit("train: --resume and --bench exclude each other")
    if args.init and not os.path.exists(args.init):
        sys.exit(f"train: --init: no checkpoint at {args.init}")
    if args.resume and not os.path.exists(args.out):
        sys.exit(f"train: --resume: no checkpoint at {args.out}")

    torch.manual_seed(args.seed)
    torch.set_num_threads(args.threads)
    limit_blas_threads(args.threads)
    sp = spm.SentencePieceProcessor(model_file=args.tokenizer)
    with open(args.corpus) as f:
        dialogues = split_dialogues(f.read())
    with open(args.header) as f:
        header = f.read()
    started = time.time()
    tokens, masks = build_windows(dialogues, header, sp, args.n_ctx, args.seed)
    print(f"train: {len(dialogues)} dialogues in {len(tokens)} windows of {args.n_ctx} tokens, "
          f"{int(masks.sum())} loss tokens ({time.time() - started:.0f} s)", flush=True)

    config = Config(n_vocab=sp.get_piece_size(), n_ctx=args.n_ctx, n_embd=args.n_embd,
                    n_layer=args.n_layer, n_head=args.n_head, n_head_kv=args.n_head, n_ff=args.n_ff)
    model = LlamaModel(config, glove_rows(sp, config.glove_dim, not args.no_glove))
    if args.init:
        init = torch.load(args.init, map_location="cpu")
        if init.get("config") != config.dict():
            sys.exit(f"train: --init: {args.init} has the shape {json.dumps(init.get('config'))}, "
                     f"not {json.dumps(config.dict())}")
        model.load_state_dict(init["state"])
        print(f"train: starting from the weights of {args.init} ({init.get('steps')} steps)", flush=True)
    n_params = sum(p.numel() for p in model.parameters())
    print(f"train: model {json.dumps(config.dict())}, {n_params / 1e6:.2f} M parameters", flush=True)

    decay = [p for n, p in model.named_parameters() if p.dim() == 2 and n != "own"]
    no_decay = [p for n, p in model.named_parameters() if p.dim() < 2 or n == "own"]
    opt = torch.optim.AdamW([{"params": decay, "weight_decay": 0.05},
                             {"params": no_decay, "weight_decay": 0.0}], lr=args.lr, betas=(0.9, 0.95))
    # Trained weights need no long warm-up, only enough for AdamW's moments to settle.
    warmup = 20 if args.init else 50

    cool = int(args.steps * 0.8)

    def lr_at(step):
        # Linear warm-up, 1/sqrt decay, then down to zero over the last fifth of the steps:
        # the cool-down settles the weights that the large steps before leave noisy.
        if step < warmup:
            return args.lr * (step + 1) / warmup
        rate = args.lr * math.sqrt(warmup / (min(step, cool) + 1))
        return rate * (args.steps - step) / (args.steps - cool) if step >= cool else rate

    robot_vocab = torch.from_numpy(np.unique(tokens[:, 1:][masks[:, 1:].astype(bool)])).long()
    print(f"train: the Robot lines use {len(robot_vocab)} distinct tokens", flush=True)
    gen = torch.Generator().manual_seed(args.seed)
    steps = args.bench or args.steps
    run = run_identity(args)

    def save(done, resumable):
        ckpt = {"config": config.dict(), "state": model.state_dict(), "steps": done, "run": run}
        if resumable:
            ckpt["resume"] = {"run": run, "optimizer": opt.state_dict(), "generator": gen.get_state(),
                              "tokens": seen_tokens, "seconds": time.time() - started}
        # Written beside and renamed, so that a kill while saving leaves the last checkpoint whole.
        torch.save(ckpt, args.out + ".part")
        os.replace(args.out + ".part", args.out)

    first, seen_tokens, before = 0, 0, 0.0
    if args.resume:
        saved = resume(args, run, model, opt, gen)
        if saved is None:
            print(f"train: {args.out} has finished its {steps} steps already", flush=True)
            return
        first, seen_tokens, before = saved
        print(f"train: resuming {args.out} at step {first + 1}/{steps}", flush=True)
    log = open_log(args.log, first)
    stop = []
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda number, frame: stop.append(number))
    resumed = time.time()
    started = resumed - before
    for step in range(first, steps):
        idx = torch.randint(0, len(tokens), (args.batch,), generator=gen)
        batch = torch.from_numpy(tokens[idx.numpy()]).long()
        mask = torch.from_numpy(masks[idx.numpy()]).bool()
        inputs, targets, m = batch[:, :-1], batch[:, 1:], mask[:, 1:]
        used = int(m.any(0).nonzero().max()) + 1 if m.any() else 1
        inputs, targets, m = inputs[:, :used], targets[:, :used], m[:, :used]
        for g in opt.param_groups:
            g["lr"] = lr_at(step)
        with torch.autocast("cpu", dtype=torch.bfloat16, enabled=args.bf16):
            h = model.hidden(inputs)[m].float()          # [N, d], only where the loss is
        y = targets[m]
        # Most of the loss over the tokens the Robot lines use plus sampled others, the
        # rest over the full vocabulary at a sample of positions (it keeps every other
        # token's logit down, as scoring with a full softmax needs): the output layer then
        # costs a fraction of a full softmax at every position.
        negatives = torch.randint(0, config.n_vocab, (args.negatives,), generator=gen)
        classes = torch.unique(torch.cat((robot_vocab, negatives)))
        remap = torch.full((config.n_vocab,), -1, dtype=torch.long)
        remap[classes] = torch.arange(len(classes))
        sampled = F.cross_entropy(h @ model.output.weight[classes].T, remap[y])
        pick = torch.randperm(len(y), generator=gen)[: args.full_positions]
        loss = F.cross_entropy(model.output(h[pick]), y[pick])
        total = sampled + loss + args.own_penalty * model.own_penalty()
        opt.zero_grad(set_to_none=True)
        total.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), 1.0)
        opt.step()
        seen_tokens += inputs.numel()
        elapsed = time.time() - started
        log.write(json.dumps({"step": step, "loss": round(loss.item(), 5), "lr": lr_at(step),
                              "tokens": seen_tokens, "seconds": round(elapsed, 1)}) + "\n")
        last = step == steps - 1
        if not args.bench and not last and (stop or (args.save_every and step % args.save_every == args.save_every - 1)):
            log.flush()
            save(step + 1, resumable=True)
        if stop and not last:
            log.close()
            sys.exit(f"train: stopped by signal {stop[0]} after step {step + 1}/{steps}; "
                     f"{'continue with --resume' if not args.bench else 'nothing saved (--bench)'}")
        if step % 25 == 0 or last:
            rate = seen_tokens / max(elapsed, 1e-9)
            eta = (steps - step - 1) * (time.time() - resumed) / (step + 1 - first)
            print(f"train: step {step + 1}/{steps} loss {loss.item():.4f} lr {lr_at(step):.2e} "
                  f"{rate:.0f} tokens/s, {elapsed / 60:.1f} min, ~{eta / 60:.1f} min left", flush=True)
    log.close()
    if not args.bench:
        save(steps, resumable=False)
        print(f"train: saved {args.out}", flush=True)


if __name__ == "__main__":
    main()
