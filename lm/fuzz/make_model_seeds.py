#!/usr/bin/python3
"""Writes the fuzzer's model seeds into lm/fuzz/corpus/: a llama with a SentencePiece
vocabulary and a qwen2 with a byte-level BPE one, each with every key and tensor the engine
loads and small enough for the fuzzer's input limit, so that mutations reach the
vocabulary, config and weights layers rather than stop at the container.

    /usr/bin/python3 lm/fuzz/make_model_seeds.py
"""
import os
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "tools", "lm"))
import gguf_writer as g  # noqa: E402


def model(arch, tokenizer, n_embd=8, n_head=2, n_head_kv=1, n_ff=16, bias=False, seed=1):
    rng = np.random.default_rng(seed)
    n_vocab = len(tokenizer["tokenizer.ggml.tokens"].value)
    head_dim = n_embd // n_head
    meta = {
        "general.architecture": g.Value(g.STRING, arch),
        f"{arch}.context_length": g.Value(g.UINT32, 64),
        f"{arch}.embedding_length": g.Value(g.UINT32, n_embd),
        f"{arch}.block_count": g.Value(g.UINT32, 1),
        f"{arch}.feed_forward_length": g.Value(g.UINT32, n_ff),
        f"{arch}.attention.head_count": g.Value(g.UINT32, n_head),
        f"{arch}.attention.head_count_kv": g.Value(g.UINT32, n_head_kv),
        f"{arch}.attention.layer_norm_rms_epsilon": g.Value(g.FLOAT32, 1e-5),
        f"{arch}.rope.freq_base": g.Value(g.FLOAT32, 10000.0),
        f"{arch}.rope.dimension_count": g.Value(g.UINT32, head_dim),
        f"{arch}.vocab_size": g.Value(g.UINT32, n_vocab),
    }
    meta.update(tokenizer)

    def m(rows, cols):
        return (rng.uniform(-1, 1, (rows, cols)) / np.sqrt(cols)).astype(np.float32)

    def v(n, offset=0.0):
        return (offset + 0.2 * rng.uniform(-1, 1, n)).astype(np.float32)

    kv = n_head_kv * head_dim
    tensors = [("token_embd.weight", m(n_vocab, n_embd), g.F32),
               ("blk.0.attn_norm.weight", v(n_embd, 1.0), g.F32),
               ("blk.0.attn_q.weight", m(n_embd, n_embd), g.F32),
               ("blk.0.attn_k.weight", m(kv, n_embd), g.F32),
               ("blk.0.attn_v.weight", m(kv, n_embd), g.F32)]
    if bias:
        tensors += [("blk.0.attn_q.bias", v(n_embd), g.F32), ("blk.0.attn_k.bias", v(kv), g.F32),
                    ("blk.0.attn_v.bias", v(kv), g.F32)]
    tensors += [("blk.0.attn_output.weight", m(n_embd, n_embd), g.F32),
                ("blk.0.ffn_norm.weight", v(n_embd, 1.0), g.F32),
                ("blk.0.ffn_gate.weight", m(n_ff, n_embd), g.F32),
                ("blk.0.ffn_up.weight", m(n_ff, n_embd), g.F32),
                ("blk.0.ffn_down.weight", m(n_embd, n_ff), g.F32),
                ("output_norm.weight", v(n_embd, 1.0), g.F32)]
    return meta, tensors


def spm_vocabulary():
    pieces = ["<unk>", "<s>", "</s>", "\u2581", "\u2581a", "b", "c", "<0x0A>", "<0xFF>", "\u2581ab"]
    types = [2, 3, 3, 1, 1, 1, 1, 6, 6, 1]
    return {
        "tokenizer.ggml.model": g.Value(g.STRING, "llama"),
        "tokenizer.ggml.tokens": g.Value(g.ARRAY, pieces, g.STRING),
        "tokenizer.ggml.scores": g.Value(g.ARRAY, [0.0, 0.0, 0.0, -1.0, -2.0, -3.0, -3.0, 0.0, 0.0, -1.5], g.FLOAT32),
        "tokenizer.ggml.token_type": g.Value(g.ARRAY, types, g.INT32),
        "tokenizer.ggml.bos_token_id": g.Value(g.UINT32, 1),
        "tokenizer.ggml.eos_token_id": g.Value(g.UINT32, 2),
    }


def bpe_vocabulary():
    # GPT-2's byte alphabet spells a space as \u0120.
    tokens = ["a", "b", "c", "\u0120", "\u0120a", "ab", "\u0120ab", "<|endoftext|>"]
    return {
        "tokenizer.ggml.model": g.Value(g.STRING, "gpt2"),
        "tokenizer.ggml.pre": g.Value(g.STRING, "qwen2"),
        "tokenizer.ggml.tokens": g.Value(g.ARRAY, tokens, g.STRING),
        "tokenizer.ggml.token_type": g.Value(g.ARRAY, [1, 1, 1, 1, 1, 1, 1, 3], g.INT32),
        "tokenizer.ggml.merges": g.Value(g.ARRAY, ["\u0120 a", "a b", "\u0120a b"], g.STRING),
        "tokenizer.ggml.eos_token_id": g.Value(g.UINT32, 7),
    }


def main():
    corpus = os.path.join(HERE, "corpus")
    g.write(os.path.join(corpus, "seed_llama_spm.gguf"), *model("llama", spm_vocabulary()))
    g.write(os.path.join(corpus, "seed_qwen2_bpe.gguf"), *model("qwen2", bpe_vocabulary(), bias=True, seed=2))


if __name__ == "__main__":
    main()
