"""The Llama-architecture transformer, in torch, laid out as llama.cpp computes it.

RoPE rotates adjacent pairs (x[2i], x[2i+1]), GGML's "normal" rope of the llama architecture,
so attn_q / attn_k export as they are, with no permutation. Token embeddings are a frozen
GloVe part through a learned projection plus a learned per-token part; the exported
token_embd.weight is their sum. A token never seen in training keeps only the GloVe part, which
puts an unseen word near the seen words it resembles.
"""
import math
from dataclasses import dataclass, asdict

import torch
import torch.nn as nn
import torch.nn.functional as F


@dataclass
class Config:
    n_vocab: int
    n_ctx: int = 512
    n_embd: int = 256
    n_layer: int = 6
    n_head: int = 4
    n_head_kv: int = 4
    n_ff: int = 768
    rope_base: float = 10000.0
    norm_eps: float = 1e-5
    glove_dim: int = 100

    def dict(self):
        return asdict(self)


class RMSNorm(nn.Module):
    def __init__(self, dim, eps):
        super().__init__()
        self.eps = eps
        self.weight = nn.Parameter(torch.ones(dim))

    def forward(self, x):
        return x * torch.rsqrt(x.pow(2).mean(-1, keepdim=True) + self.eps) * self.weight


def rope_tables(head_dim, n_ctx, base):
    inv = base ** (-torch.arange(0, head_dim, 2, dtype=torch.float64) / head_dim)  # [hd/2]
    angles = torch.arange(n_ctx, dtype=torch.float64)[:, None] * inv[None, :]      # [T, hd/2]
    return torch.cos(angles).float(), torch.sin(angles).float()


def apply_rope(x, cos, sin):
    # x: [B, H, T, hd]; pairs (2i, 2i+1) rotated by angle pos * base^(-2i/hd)
    x0, x1 = x[..., 0::2], x[..., 1::2]
    r0 = x0 * cos - x1 * sin
    r1 = x0 * sin + x1 * cos
    return torch.stack((r0, r1), dim=-1).flatten(-2)


class Block(nn.Module):
    def __init__(self, c: Config):
        super().__init__()
        hd = c.n_embd // c.n_head
        self.c, self.hd = c, hd
        self.attn_norm = RMSNorm(c.n_embd, c.norm_eps)
        self.wq = nn.Linear(c.n_embd, c.n_head * hd, bias=False)
        self.wk = nn.Linear(c.n_embd, c.n_head_kv * hd, bias=False)
        self.wv = nn.Linear(c.n_embd, c.n_head_kv * hd, bias=False)
        self.wo = nn.Linear(c.n_head * hd, c.n_embd, bias=False)
        self.ffn_norm = RMSNorm(c.n_embd, c.norm_eps)
        self.w_gate = nn.Linear(c.n_embd, c.n_ff, bias=False)
        self.w_up = nn.Linear(c.n_embd, c.n_ff, bias=False)
        self.w_down = nn.Linear(c.n_ff, c.n_embd, bias=False)

    def forward(self, x, cos, sin, causal):
        B, T, _ = x.shape
        c, hd = self.c, self.hd
        h = self.attn_norm(x)
        q = self.wq(h).view(B, T, c.n_head, hd).transpose(1, 2)       # [B, H, T, hd]
        k = self.wk(h).view(B, T, c.n_head_kv, hd).transpose(1, 2)
        v = self.wv(h).view(B, T, c.n_head_kv, hd).transpose(1, 2)
        q, k = apply_rope(q, cos, sin), apply_rope(k, cos, sin)
        if c.n_head_kv != c.n_head:
            rep = c.n_head // c.n_head_kv
            k, v = k.repeat_interleave(rep, dim=1), v.repeat_interleave(rep, dim=1)
        scores = (q @ k.transpose(-1, -2)) / math.sqrt(hd)           # [B, H, T, T]
        scores = scores.masked_fill(causal[:T, :T], float("-inf"))
        a = torch.softmax(scores, dim=-1) @ v                         # [B, H, T, hd]
        x = x + self.wo(a.transpose(1, 2).reshape(B, T, c.n_head * hd))
        h = self.ffn_norm(x)
        return x + self.w_down(F.silu(self.w_gate(h)) * self.w_up(h))


class LlamaModel(nn.Module):
    def __init__(self, c: Config, glove_rows):
        """glove_rows: [n_vocab, glove_dim] unit GloVe vectors of whole-word tokens, 0 elsewhere."""
        super().__init__()
        self.c = c
        self.register_buffer("glove", glove_rows.float(), persistent=True)
        has_glove = (glove_rows.abs().sum(-1) > 0).float()[:, None]
        self.proj = nn.Parameter(torch.randn(c.glove_dim, c.n_embd) * (0.5 / math.sqrt(c.glove_dim)))
        self.own = nn.Parameter(torch.randn(c.n_vocab, c.n_embd) * 0.05 * (1 - has_glove))
        self.register_buffer("has_glove", has_glove, persistent=True)
        self.blocks = nn.ModuleList(Block(c) for _ in range(c.n_layer))
        self.norm = RMSNorm(c.n_embd, c.norm_eps)
        self.output = nn.Linear(c.n_embd, c.n_vocab, bias=False)
        cos, sin = rope_tables(c.n_embd // c.n_head, c.n_ctx, c.rope_base)
        self.register_buffer("cos", cos, persistent=False)
        self.register_buffer("sin", sin, persistent=False)
        causal = torch.triu(torch.ones(c.n_ctx, c.n_ctx, dtype=torch.bool), diagonal=1)
        self.register_buffer("causal", causal, persistent=False)
        for name, p in self.named_parameters():
            if name.endswith(".weight") and p.dim() == 2 and "blocks" in name:
                nn.init.normal_(p, std=0.02)
                if name.endswith("wo.weight") or name.endswith("w_down.weight"):
                    p.data *= 1 / math.sqrt(2 * c.n_layer)
        nn.init.normal_(self.output.weight, std=0.02)

    def embedding(self):
        return self.glove @ self.proj + self.own                      # [V, d]

    @torch.no_grad()
    def embedding_table(self):
        """embedding(), computed once for inference."""
        if getattr(self, "_table", None) is None:
            self._table = self.embedding()
        return self._table

    def hidden(self, tokens):
        T = tokens.shape[1]
        x = F.embedding(tokens, self.embedding())                      # [B, T, d]
        cos, sin = self.cos[:T], self.sin[:T]
        for b in self.blocks:
            x = b(x, cos, sin, self.causal)
        return self.norm(x)

    def forward(self, tokens):
        return self.output(self.hidden(tokens))                       # [B, T, V]

    def own_penalty(self):
        """Mean squared norm of the learned part of whole-word embeddings: keeps seen words
        close to where their GloVe vectors put them, so unseen neighbours stay comparable."""
        return ((self.own * self.has_glove) ** 2).sum() / self.has_glove.sum().clamp(min=1)


def _attend(block, x, cos, sin, past, mask):
    """One block over x [N, C, d] whose queries see `past` keys/values [N, H, P, hd] first;
    mask [C, P + C] is True where attention is blocked. Returns (x, k, v) of x's positions."""
    N, C, _ = x.shape
    c, hd = block.c, block.hd
    h = block.attn_norm(x)
    q = apply_rope(block.wq(h).view(N, C, c.n_head, hd).transpose(1, 2), cos, sin)
    k = apply_rope(block.wk(h).view(N, C, c.n_head_kv, hd).transpose(1, 2), cos, sin)
    v = block.wv(h).view(N, C, c.n_head_kv, hd).transpose(1, 2)
    keys, values = k, v
    if past is not None:
        keys, values = torch.cat((past[0], k), dim=2), torch.cat((past[1], v), dim=2)
    if c.n_head_kv != c.n_head:
        rep = c.n_head // c.n_head_kv
        keys, values = keys.repeat_interleave(rep, dim=1), values.repeat_interleave(rep, dim=1)
    scores = (q @ keys.transpose(-1, -2)) / math.sqrt(hd)
    a = torch.softmax(scores.masked_fill(mask, float("-inf")), dim=-1) @ values
    x = x + block.wo(a.transpose(1, 2).reshape(N, C, c.n_head * hd))
    h = block.ffn_norm(x)
    return x + block.w_down(F.silu(block.w_gate(h)) * block.w_up(h)), k, v


def _run(model, x, start, past, mask):
    """Blocks over x [N, C, d] at positions start.. after `past` (list of per-layer (k, v) or
    None); returns the final hidden states and the per-layer (k, v) including x's."""
    C = x.shape[1]
    out = []
    for i, b in enumerate(model.blocks):
        p = past[i] if past else None
        if p is not None and p[0].shape[0] != x.shape[0]:
            p = (p[0].expand(x.shape[0], -1, -1, -1), p[1].expand(x.shape[0], -1, -1, -1))
        x, k, v = _attend(b, x, model.cos[start:start + C], model.sin[start:start + C], p, mask)
        out.append((torch.cat((p[0], k), 2), torch.cat((p[1], v), 2)) if p is not None else (k, v))
    return model.norm(x), out


def _mask(P, C):
    return torch.cat((torch.zeros(C, P, dtype=torch.bool),
                      torch.triu(torch.ones(C, C, dtype=torch.bool), diagonal=1)), dim=1)


@torch.no_grad()
def prefix_cache(model, tokens):
    """Keys and values of a prompt prefix (e.g. BOS + the few-shot header), to share."""
    x = F.embedding(torch.tensor([tokens]), model.embedding_table())
    _, past = _run(model, x, 0, None, _mask(0, len(tokens)))
    return len(tokens), past


@torch.no_grad()
def score_candidates(model, prompt, candidates, cache=None):
    """Sum of log p of each candidate's tokens after the prompt (lists of token ids). `cache`
    from prefix_cache() covers the prompt's first tokens."""
    c = model.c
    emb = model.embedding_table()
    start, past = cache if cache else (0, None)
    rest = prompt[start:]
    x = F.embedding(torch.tensor([rest]), emb)
    h, past = _run(model, x, start, past, _mask(start, len(rest)))
    first = torch.log_softmax(model.output(h[0, -1]), dim=-1)            # [V]
    P = len(prompt)
    N, C = len(candidates), max(len(t) for t in candidates)
    if P + C > c.n_ctx:
        raise ValueError(f"prompt of {P} tokens and a candidate of {C} exceed n_ctx {c.n_ctx}")
    toks = torch.zeros(N, C, dtype=torch.long)
    for i, t in enumerate(candidates):
        toks[i, :len(t)] = torch.tensor(t)
    h, _ = _run(model, F.embedding(toks, emb), P, past, _mask(P, C))
    logp = torch.log_softmax(model.output(h), dim=-1)                    # [N, C, V]
    out = []
    for i, t in enumerate(candidates):
        s = first[t[0]].item()
        for j in range(1, len(t)):
            s += logp[i, j - 1, t[j]].item()
        out.append(s)
    return out
