"""Exports a trained checkpoint and its SentencePiece tokenizer as a llama GGUF file (F16
matrices, F32 norms), readable by our engine and by llama.cpp. It also records what made the
model: saycan.generator_digest, the digest of the dialogue generator at export time
(generator_digest.py), and with --corpus, saycan.corpus_digest, the SHA-256 of the corpus the
checkpoint was trained on (last, for a fine-tuning), and with --base, saycan.base_corpus_digest,
the corpus digest the model the fine-tuning started from records. Readers skip keys they do not
know."""
import argparse
import os
import sys

import sentencepiece as spm
import torch

import gguf_writer as g
from generator_digest import generator_digest
from gguf_reader import read_metadata
from model import Config, LlamaModel
from train import file_digest

# llama.cpp token types
NORMAL, UNKNOWN, CONTROL, UNUSED, BYTE = 1, 2, 3, 5, 6


def tokenizer_metadata(sp):
    tokens, scores, types = [], [], []
    for i in range(sp.get_piece_size()):
        tokens.append(sp.id_to_piece(i))
        scores.append(sp.get_score(i))
        if sp.is_unknown(i):
            types.append(UNKNOWN)
        elif sp.is_control(i):
            types.append(CONTROL)
        elif sp.is_byte(i):
            types.append(BYTE)
        elif sp.is_unused(i):
            types.append(UNUSED)
        else:
            types.append(NORMAL)
    return {
        "tokenizer.ggml.model": g.Value(g.STRING, "llama"),
        "tokenizer.ggml.tokens": g.Value(g.ARRAY, tokens, g.STRING),
        "tokenizer.ggml.scores": g.Value(g.ARRAY, scores, g.FLOAT32),
        "tokenizer.ggml.token_type": g.Value(g.ARRAY, types, g.INT32),
        "tokenizer.ggml.bos_token_id": g.Value(g.UINT32, sp.bos_id()),
        "tokenizer.ggml.eos_token_id": g.Value(g.UINT32, sp.eos_id()),
        "tokenizer.ggml.unknown_token_id": g.Value(g.UINT32, sp.unk_id()),
        "tokenizer.ggml.add_bos_token": g.Value(g.BOOL, True),
        "tokenizer.ggml.add_eos_token": g.Value(g.BOOL, False),
        "tokenizer.ggml.add_space_prefix": g.Value(g.BOOL, False),
    }


def load_checkpoint(path):
    return model_of(torch.load(path, map_location="cpu"))


def model_of(ckpt):
    c = Config(**ckpt["config"])
    model = LlamaModel(c, torch.zeros(c.n_vocab, c.glove_dim))
    model.load_state_dict(ckpt["state"])
    model.eval()
    return model


def corpus_digest(ckpt, corpus):
    """The corpus file's SHA-256; refuses a corpus the checkpoint says it was not trained on."""
    digest = file_digest(corpus)
    trained_on = ckpt.get("run", {}).get("corpus")
    if trained_on is not None and trained_on != digest:
        sys.exit(f"export: --corpus {corpus} is not the corpus the checkpoint was trained on "
                 f"(its SHA-256 {digest}, the checkpoint's {trained_on})")
    return digest


def export(model, sp, path, corpus=None, base_corpus=None):
    """corpus: the SHA-256 of the training corpus, base_corpus: of the first model's, recorded
    when given."""
    c = model.c
    meta = {
        "general.architecture": g.Value(g.STRING, "llama"),
        "general.name": g.Value(g.STRING, "saycan-lm"),
        "general.file_type": g.Value(g.UINT32, 1),  # mostly F16
        "llama.context_length": g.Value(g.UINT32, c.n_ctx),
        "llama.embedding_length": g.Value(g.UINT32, c.n_embd),
        "llama.block_count": g.Value(g.UINT32, c.n_layer),
        "llama.feed_forward_length": g.Value(g.UINT32, c.n_ff),
        "llama.attention.head_count": g.Value(g.UINT32, c.n_head),
        "llama.attention.head_count_kv": g.Value(g.UINT32, c.n_head_kv),
        "llama.attention.layer_norm_rms_epsilon": g.Value(g.FLOAT32, c.norm_eps),
        "llama.rope.freq_base": g.Value(g.FLOAT32, c.rope_base),
        "llama.rope.dimension_count": g.Value(g.UINT32, c.n_embd // c.n_head),
        "llama.vocab_size": g.Value(g.UINT32, c.n_vocab),
    }
    meta.update(tokenizer_metadata(sp))
    meta["saycan.generator_digest"] = g.Value(g.STRING, generator_digest())
    if corpus:
        meta["saycan.corpus_digest"] = g.Value(g.STRING, corpus)
    if base_corpus:
        meta["saycan.base_corpus_digest"] = g.Value(g.STRING, base_corpus)
    with torch.no_grad():
        t = [("token_embd.weight", model.embedding().numpy(), g.F16)]
        for i, b in enumerate(model.blocks):
            t += [
                (f"blk.{i}.attn_norm.weight", b.attn_norm.weight.numpy(), g.F32),
                (f"blk.{i}.attn_q.weight", b.wq.weight.numpy(), g.F16),
                (f"blk.{i}.attn_k.weight", b.wk.weight.numpy(), g.F16),
                (f"blk.{i}.attn_v.weight", b.wv.weight.numpy(), g.F16),
                (f"blk.{i}.attn_output.weight", b.wo.weight.numpy(), g.F16),
                (f"blk.{i}.ffn_norm.weight", b.ffn_norm.weight.numpy(), g.F32),
                (f"blk.{i}.ffn_gate.weight", b.w_gate.weight.numpy(), g.F16),
                (f"blk.{i}.ffn_up.weight", b.w_up.weight.numpy(), g.F16),
                (f"blk.{i}.ffn_down.weight", b.w_down.weight.numpy(), g.F16),
            ]
        t += [("output_norm.weight", model.norm.weight.numpy(), g.F32),
              ("output.weight", model.output.weight.numpy(), g.F16)]
    g.write(path, meta, t)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--checkpoint", required=True)
    ap.add_argument("--tokenizer", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--corpus", help="the corpus the checkpoint was trained on: its SHA-256 is recorded")
    ap.add_argument("--base", help="the GGUF file the fine-tuning started from: the corpus digest it records "
                                   "is recorded as the base corpus")
    args = ap.parse_args()
    base_corpus = None
    if args.base:
        base_corpus = read_metadata(args.base).get("saycan.corpus_digest")
        if not base_corpus:
            sys.exit(f"export: --base {args.base} records no corpus digest")
    ckpt = torch.load(args.checkpoint, map_location="cpu")
    corpus = corpus_digest(ckpt, args.corpus) if args.corpus else None
    model = model_of(ckpt)
    sp = spm.SentencePieceProcessor(model_file=args.tokenizer)
    tmp = args.out + ".tmp"
    export(model, sp, tmp, corpus, base_corpus)
    os.replace(tmp, args.out)
    n = sum(p.numel() for p in model.parameters()) - model.own.numel() - model.proj.numel() + model.c.n_vocab * model.c.n_embd
    print(f"export: {args.out}, {os.path.getsize(args.out) / 1e6:.1f} MB, {n / 1e6:.2f} M parameters", flush=True)


if __name__ == "__main__":
    main()
