"""Turns a GGUF model that export_gguf.py wrote back into what training starts from: the
SentencePiece tokenizer (rebuilt from the file's tokenizer metadata) and a checkpoint for
train.py --init. A fine-tuning then continues the shipped model itself, not a retraining of it.

    import_gguf.py --model models/saycan-lm.gguf --tokenizer-out T.model --out C.pt

The exported token embedding is the sum GloVe part × projection + own part (model.py); the
projection is recovered by least squares over the whole-word tokens, and the own part is what
remains, so the sum is the file's embedding exactly and unseen words keep their GloVe part.
"""
import argparse
import os
import sys

import numpy as np
import sentencepiece as spm
import torch
from sentencepiece import sentencepiece_model_pb2 as pb

from gguf_reader import read_model
from model import Config, LlamaModel
from train import glove_rows

# llama.cpp token types -> SentencePiece piece types
_TYPES = {1: pb.ModelProto.SentencePiece.NORMAL, 2: pb.ModelProto.SentencePiece.UNKNOWN,
          3: pb.ModelProto.SentencePiece.CONTROL, 5: pb.ModelProto.SentencePiece.UNUSED,
          6: pb.ModelProto.SentencePiece.BYTE}


def tokenizer_proto(meta):
    """The BPE model tokenizer.py trains, with the file's pieces, scores and types."""
    m = pb.ModelProto()
    t = m.trainer_spec
    t.model_type = pb.TrainerSpec.BPE
    t.vocab_size = len(meta["tokenizer.ggml.tokens"])
    t.byte_fallback = True
    t.split_digits = True
    t.unk_id, t.bos_id, t.eos_id, t.pad_id = (meta["tokenizer.ggml.unknown_token_id"],
                                              meta["tokenizer.ggml.bos_token_id"],
                                              meta["tokenizer.ggml.eos_token_id"], -1)
    n = m.normalizer_spec
    n.name = "identity"
    n.add_dummy_prefix = bool(meta.get("tokenizer.ggml.add_space_prefix", False))
    n.remove_extra_whitespaces = False
    for piece, score, kind in zip(meta["tokenizer.ggml.tokens"], meta["tokenizer.ggml.scores"],
                                  meta["tokenizer.ggml.token_type"]):
        p = m.pieces.add()
        p.piece, p.score, p.type = piece, score, _TYPES[kind]
    return m


def checkpoint(g, sp):
    meta = g.metadata
    if meta.get("general.architecture") != "llama":
        sys.exit(f"import_gguf: architecture {meta.get('general.architecture')!r}, not llama")
    c = Config(n_vocab=meta["llama.vocab_size"], n_ctx=meta["llama.context_length"],
               n_embd=meta["llama.embedding_length"], n_layer=meta["llama.block_count"],
               n_head=meta["llama.attention.head_count"], n_head_kv=meta["llama.attention.head_count_kv"],
               n_ff=meta["llama.feed_forward_length"])
    model = LlamaModel(c, glove_rows(sp, c.glove_dim))
    state = model.state_dict()

    def put(key, name):
        value = torch.from_numpy(g.tensor(name).copy())
        if value.shape != state[key].shape:
            sys.exit(f"import_gguf: tensor '{name}' has shape {tuple(value.shape)}, the model wants "
                     f"{tuple(state[key].shape)}")
        state[key] = value

    for i in range(c.n_layer):
        for key, name in (("attn_norm.weight", "attn_norm"), ("wq.weight", "attn_q"), ("wk.weight", "attn_k"),
                          ("wv.weight", "attn_v"), ("wo.weight", "attn_output"), ("ffn_norm.weight", "ffn_norm"),
                          ("w_gate.weight", "ffn_gate"), ("w_up.weight", "ffn_up"), ("w_down.weight", "ffn_down")):
            put(f"blocks.{i}.{key}", f"blk.{i}.{name}.weight")
    put("norm.weight", "output_norm.weight")
    put("output.weight", "output.weight")
    embedding = torch.from_numpy(g.tensor("token_embd.weight").copy())
    glove = state["glove"]
    rows = state["has_glove"][:, 0] > 0
    proj = torch.linalg.lstsq(glove[rows].double(), embedding[rows].double()).solution.float()
    state["proj"] = proj
    state["own"] = embedding - glove @ proj
    model.load_state_dict(state)
    return model


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--model", required=True, help="a GGUF file written by export_gguf.py")
    ap.add_argument("--tokenizer-out", required=True)
    ap.add_argument("--out", required=True, help="checkpoint (.pt) for train.py --init")
    args = ap.parse_args()
    g = read_model(args.model)
    with open(args.tokenizer_out, "wb") as f:
        f.write(tokenizer_proto(g.metadata).SerializeToString())
    sp = spm.SentencePieceProcessor(model_file=args.tokenizer_out)
    model = checkpoint(g, sp)
    err = (model.embedding() - torch.from_numpy(g.tensor("token_embd.weight"))).abs().max().item()
    torch.save({"config": model.c.dict(), "state": model.state_dict(), "steps": 0,
                "source": os.path.basename(args.model)}, args.out)
    print(f"import_gguf: {args.model} -> {args.out} and {args.tokenizer_out} "
          f"({sp.get_piece_size()} pieces; embedding recovered to {err:.1e})", flush=True)


if __name__ == "__main__":
    main()
