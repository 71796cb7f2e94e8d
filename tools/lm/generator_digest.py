"""The SHA-256 over the dialogue generator's inputs in this folder: make_corpus.py and every
module of tools/lm it imports, directly or through another (found by walking the imports, so a
new module is covered by being imported), and the data files here (DATA_FILES). Each file is
hashed with its name and length, in the order of their names. export_gguf.py records it in the
model file (saycan.generator_digest), check_generator_digest.py compares a model's with today's.

    generator_digest.py            prints the digest
    generator_digest.py --files    prints the files it covers, one a line
"""
import argparse
import ast
import glob
import hashlib
import os

HERE = os.path.dirname(os.path.abspath(__file__))
ENTRY = "make_corpus.py"
# The data the generator and the prompt read from this folder: the reserved benchmark phrasings,
# the few-shot header.
DATA_FILES = ("*.json", "*.txt")


def imported_modules(path):
    """The top-level names of the modules a python file imports, wherever in the file."""
    with open(path, encoding="utf-8") as f:
        tree = ast.parse(f.read(), filename=path)
    names = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            names |= {alias.name.split(".")[0] for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and not node.level:
            names.add(node.module.split(".")[0])
    return names


def generator_files(folder=HERE):
    """The file names (relative to folder) the digest covers, sorted."""
    modules, todo = set(), [ENTRY]
    while todo:
        name = todo.pop()
        if name in modules:
            continue
        modules.add(name)
        for module in imported_modules(os.path.join(folder, name)):
            if os.path.isfile(os.path.join(folder, module + ".py")):
                todo.append(module + ".py")
    data = {os.path.basename(p) for pattern in DATA_FILES for p in glob.glob(os.path.join(folder, pattern))}
    return sorted(modules | data)


def generator_digest(folder=HERE):
    h = hashlib.sha256()
    for name in generator_files(folder):
        with open(os.path.join(folder, name), "rb") as f:
            content = f.read()
        encoded = name.encode("utf-8")
        h.update(len(encoded).to_bytes(8, "little") + encoded + len(content).to_bytes(8, "little") + content)
    return h.hexdigest()


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--files", action="store_true", help="print the files the digest covers instead")
    args = ap.parse_args()
    print("\n".join(generator_files()) if args.files else generator_digest())


if __name__ == "__main__":
    main()
