#!/usr/bin/env python3
"""Fails when docs/architecture.md's room table does not name a file of core/ in its room's row.

The table (section "Rooms of core/") has one row per room: `| \`room\` | ... | headers | sources |`,
the headers those under core/include/gaittrust/ROOM/ and the sources those under core/src/ROOM/
(for `base`, the files at the top of both folders). Every file there must be named, in backticks,
in its room's row, and every file the row names must exist. Prints each miss.

usage: check_architecture_doc.py SOURCE_DIR
"""
import os
import re
import sys

ROW = re.compile(r"^\|\s*`([a-z]+)`\s*\|")


def files_by_room(root, top):
    rooms = {}
    base = os.path.join(root, top)
    for folder, dirs, names in os.walk(base):
        dirs.sort()
        rel_dir = os.path.relpath(folder, base)
        room = "base" if rel_dir == "." else rel_dir.split(os.sep)[0]
        inside = "" if rel_dir == "." or "/" not in rel_dir.replace(os.sep, "/") else \
            rel_dir.replace(os.sep, "/").split("/", 1)[1] + "/"
        for name in names:
            rooms.setdefault(room, set()).add(inside + name)
    return rooms


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
    doc_path = os.path.join(root, "docs", "architecture.md")
    with open(doc_path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    named = {}  # room -> (headers, sources)
    in_section = False
    for line in lines:
        if line.startswith("## "):
            in_section = line.strip() == "## Rooms of core/"
            continue
        m = ROW.match(line) if in_section else None
        if not m:
            continue
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if len(cells) < 4:
            continue
        names = lambda cell: set(re.findall(r"`([^`]+)`", cell))
        named[m.group(1)] = (names(cells[-2]), names(cells[-1]))
    if not named:
        print(f"{doc_path}: no row of the section '## Rooms of core/' (| `room` | ... |)")
        return 1
    misses = []
    for kind, top, index in (("header", "core/include/gaittrust", 0), ("source", "core/src", 1)):
        actual = files_by_room(root, top)
        for room, files in sorted(actual.items()):
            listed = named.get(room, (set(), set()))[index]
            for name in sorted(files - listed):
                misses.append(f"{top}/{'' if room == 'base' else room + '/'}{name}: not named in "
                              f"the {kind}s of room `{room}` in docs/architecture.md")
        for room, cells in sorted(named.items()):
            for name in sorted(cells[index] - actual.get(room, set())):
                misses.append(f"docs/architecture.md: room `{room}` names the {kind} {name}, "
                              f"which is not in {top}/{'' if room == 'base' else room + '/'}")
    for miss in misses:
        print(miss)
    return 1 if misses else 0


if __name__ == "__main__":
    sys.exit(main())
