"""Trains the SentencePiece BPE tokenizer on the dialogues and an English word list.

The word list makes whole-word tokens of words the dialogues never use, so that each such word
gets its own embedding, initialised from its GloVe vector: the most frequent GloVe words, and
the GloVe neighbours of every word the instructions do use ("thirsty" brings "hungry",
"sleepy", ...).

Newlines are left out of the vocabulary on purpose: they become the byte token <0x0A>, so no
token spans a line break and a prompt tokenizes line by line, the same way in training, in our
engine and in llama.cpp. No space is added in front of the text (add_space_prefix false): a
dialogue tokenizes the same at the start of a prompt as after a blank line.
"""
import argparse
import re

import numpy as np
import sentencepiece as spm

import material

WORD = re.compile(r"^[a-z]+$")


def instruction_words(corpus_text):
    words = set()
    for line in corpus_text.split("\n"):
        if line.startswith("Human: "):
            words.update(re.findall(r"[a-z]+", line[7:].lower()))
    return words


def english_words(corpus_words, top=8000, neighbours=40, within=60000):
    words, vectors = material.glove()
    rank = {w: i for i, w in enumerate(words[:within])}
    alpha = [i for i, w in enumerate(words[:within]) if WORD.match(w)]
    chosen = {words[i] for i in alpha[:top]}
    unit = vectors[alpha] / np.linalg.norm(vectors[alpha], axis=1, keepdims=True)
    for w in sorted(corpus_words):
        if w not in rank:
            continue
        v = vectors[rank[w]] / np.linalg.norm(vectors[rank[w]])
        best = np.argsort(-(unit @ v))[:neighbours]
        chosen.update(words[alpha[i]] for i in best)
    return sorted(chosen)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--corpus", required=True)
    ap.add_argument("--out", required=True, help="model prefix")
    ap.add_argument("--vocab", type=int, default=16000)
    ap.add_argument("--sample-lines", type=int, default=200000)
    ap.add_argument("--word-weight", type=int, default=40)
    args = ap.parse_args()

    with open(args.corpus) as f:
        text = f.read()
    lines = [l for l in text.split("\n") if l][: args.sample_lines]
    extra = english_words(instruction_words(text))
    tsv = args.out + ".input.tsv"
    with open(tsv, "w") as f:
        for l in lines:
            f.write(l.replace("\t", " ") + "\t1\n")
        for w in extra:
            f.write(f" {w}\t{args.word_weight}\n")
    print(f"tokenizer: {len(lines)} dialogue lines, {len(extra)} English words", flush=True)
    spm.SentencePieceTrainer.train(
        input=tsv, input_format="tsv", model_prefix=args.out, model_type="bpe",
        vocab_size=args.vocab, character_coverage=1.0, byte_fallback=True,
        normalization_rule_name="identity", remove_extra_whitespaces=False,
        add_dummy_prefix=False, split_digits=True, max_sentence_length=4096,
        unk_id=0, bos_id=1, eos_id=2, pad_id=-1, num_threads=2, minloglevel=2,
        train_extremely_large_corpus=False)
    sp = spm.SentencePieceProcessor(model_file=args.out + ".model")
    whole = sum(1 for w in extra if len(sp.encode(" " + w)) == 1)
    print(f"tokenizer: {sp.get_piece_size()} pieces; {whole}/{len(extra)} listed words are one token", flush=True)


if __name__ == "__main__":
    main()
