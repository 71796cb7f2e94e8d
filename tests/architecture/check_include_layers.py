#!/usr/bin/env python3
"""Holds the code to the dependency table of docs/architecture.md ("Parts and their direction").

Every part (a top-level folder with C or C++ sources) has a row naming the parts it includes
headers from. The check fails when a source includes from a part its row does not name, when a
row names a part that nothing includes from any more (the table says exactly what the code
does), when a folder with sources has no row, and when the table has a circle.

    check_include_layers.py [REPOSITORY]
"""
import pathlib
import re
import sys

SOURCES = {".c", ".h", ".cpp", ".hpp", ".idl"}
# Not parts of the product: the tests may include any part, build output is generated.
NOT_PARTS = {"tests", "build", "docs", "tools", "scripts", "models", "cmake"}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/', re.MULTILINE)
ROW = re.compile(r"^\|\s*`([a-z_]+)/`\s*\|\s*([^|]*)\|", re.MULTILINE)
SECTION = "## Parts and their direction"


def table(doc: str) -> dict[str, set[str]]:
    start = doc.find(SECTION)
    if start < 0:
        sys.exit(f"docs/architecture.md has no section '{SECTION}'")
    end = doc.find("\n## ", start + len(SECTION))
    rows = {}
    for part, includes in ROW.findall(doc[start:end if end > 0 else None]):
        rows[part] = set(re.findall(r"`([a-z_]+)/`", includes))
    if not rows:
        sys.exit(f"docs/architecture.md: '{SECTION}' has no table of parts")
    return rows


def actual(root: pathlib.Path, parts: set[str]) -> tuple[dict[str, set[str]], dict[tuple[str, str], str]]:
    found: dict[str, set[str]] = {}
    where: dict[tuple[str, str], str] = {}
    for folder in sorted(p for p in root.iterdir() if p.is_dir() and not p.name.startswith(".")):
        if folder.name in NOT_PARTS:
            continue
        files = [f for f in folder.rglob("*") if f.suffix in SOURCES and f.is_file()]
        if not files:
            continue
        found[folder.name] = set()
        for f in files:
            for target in INCLUDE.findall(f.read_text(errors="replace")):
                if target != folder.name and (target in parts or (root / target).is_dir()):
                    found[folder.name].add(target)
                    where.setdefault((folder.name, target), str(f.relative_to(root)))
    return found, where


def circle(rows: dict[str, set[str]]) -> list[str] | None:
    state: dict[str, int] = {}

    def visit(part: str, path: list[str]) -> list[str] | None:
        if state.get(part) == 1:
            return path[path.index(part):] + [part]
        if state.get(part) == 2:
            return None
        state[part] = 1
        for nxt in sorted(rows.get(part, ())):
            if (c := visit(nxt, path + [part])) is not None:
                return c
        state[part] = 2
        return None

    for p in sorted(rows):
        if (c := visit(p, [])) is not None:
            return c
    return None


def main() -> int:
    root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else pathlib.Path(__file__).resolve().parents[2])
    rows = table((root / "docs" / "architecture.md").read_text())
    found, where = actual(root, set(rows))
    problems = []
    for part, includes in sorted(found.items()):
        if part not in rows:
            problems.append(f"{part}/ holds sources but has no row in the table")
            continue
        for target in sorted(includes - rows[part]):
            problems.append(f"{where[(part, target)]} includes from {target}/, which the row of {part}/ does not name")
        for target in sorted(rows[part] - includes):
            problems.append(f"the row of {part}/ names {target}/, but nothing in {part}/ includes from it")
    for part in sorted(set(rows) - set(found)):
        problems.append(f"the table has a row for {part}/, which holds no sources")
    if (c := circle(rows)) is not None:
        problems.append("the table has a circle: " + " -> ".join(c))
    for p in problems:
        print(f"docs/architecture.md: {p}")
    if not problems:
        print(f"docs/architecture.md: the {len(rows)} parts include as the table says")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
