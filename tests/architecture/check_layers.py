#!/usr/bin/env python3
"""Fails on an include that points up the room order (docs/architecture.md, "Rooms").

Inside core/ a file's room is its folder under core/src or core/include/gaittrust (a file at the
top, error.hpp or error.cpp, is in `base`); a room includes only its own and the rooms below it.
Across layers core includes neither render/ nor app/ nor ros/ nor physics/, render/ includes no
app/, ros/ or physics/ header, ros/ no render/, app/ or physics/ one, physics/ only core. Prints every upward arrow as FILE:LINE: INCLUDE.

usage: check_layers.py SOURCE_DIR
"""
import os
import re
import sys

# Each core room and the rooms it may include besides itself. The order:
# base < text < model < trust < timing < slam < sim < io; vision sits beside, on text.
ORDER = ["base", "text", "model", "trust", "timing", "slam", "sim", "io"]
ALLOWED = {room: set(ORDER[: i + 1]) for i, room in enumerate(ORDER)}
ALLOWED["vision"] = {"base", "text", "vision"}
CORE_ROOMS = set(ALLOWED)
# Layers: core < render, core < ros (the bag readers and the gate), core < physics (MuJoCo
# locomotion), app on top of all four.
LAYER_ALLOWED = {
    "core": {"core"},
    "render": {"core", "render"},
    "ros": {"core", "ros"},
    "physics": {"core", "physics"},
    "app": {"core", "render", "ros", "physics", "app"},
}
# Upward includes still there, each to be removed (docs/architecture.md says how): listed so that
# no new one comes in meanwhile. One that is gone must leave the list too (the test says so).
# Upward includes that are known and on their way out (none left).
KNOWN_UPWARD: set = set()
INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^>"]+)[>"]')
SOURCE_EXT = (".cpp", ".hpp", ".h", ".cpp.in", ".hpp.in")


def layer_of(rel):
    top = rel.split("/", 1)[0]
    return top if top in LAYER_ALLOWED else None


def core_room(rel):
    """The room of a file under core/, or None outside core/."""
    for prefix in ("core/src/", "core/include/gaittrust/"):
        if rel.startswith(prefix):
            rest = rel[len(prefix):]
            return rest.split("/", 1)[0] if "/" in rest else "base"
    return None


def target_of(root, rel, kind, inc):
    """(layer, core room or None) of an included file, or None for a header of no layer."""
    candidates = []
    if kind == '"':
        candidates.append(os.path.normpath(os.path.join(os.path.dirname(rel), inc)))
    # The include directories of the targets: core's public and private ones, render's, the bag's,
    # app's own folder (app/gui/..., app/cli/..., app/sim/...).
    for base in ("core/include", "core/src", "render/include", "render/src",
                 "render/kinect/include", "ros/bag/include", "ros/bag/src", "physics/include",
                 "physics/src", "app"):
        candidates.append(os.path.normpath(os.path.join(base, inc)))
    for cand in candidates:
        if os.path.isfile(os.path.join(root, cand)):
            return layer_of(cand), core_room(cand)
    # Generated headers: <gaittrust/version.hpp> is core's base room.
    if inc == "gaittrust/version.hpp":
        return "core", "base"
    return None


def main():
    root = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
    arrows, files, known_seen = [], 0, set()
    for layer in LAYER_ALLOWED:
        for folder, dirs, names in os.walk(os.path.join(root, layer)):
            dirs.sort()
            for name in sorted(names):
                if not name.endswith(SOURCE_EXT):
                    continue
                path = os.path.join(folder, name)
                rel = os.path.relpath(path, root)
                room = core_room(rel)
                files += 1
                with open(path, encoding="utf-8") as f:
                    for number, line in enumerate(f, 1):
                        m = INCLUDE.match(line)
                        if not m:
                            continue
                        target = target_of(root, rel, m.group(1), m.group(2))
                        if target is None:
                            continue
                        t_layer, t_room = target
                        if t_layer not in LAYER_ALLOWED[layer]:
                            why = f"{layer}/ includes {t_layer}/"
                        elif room is not None and t_room is not None and t_room not in ALLOWED[room]:
                            why = f"room {room} includes room {t_room}"
                        else:
                            continue
                        key = (rel, m.group(2))
                        if key in KNOWN_UPWARD:
                            known_seen.add(key)
                            continue
                        arrows.append(f"{rel}:{number}: {line.strip()}  ({why})")
    for rel, inc in sorted(KNOWN_UPWARD - known_seen):
        arrows.append(f"{rel}: no longer includes {inc}: take it off KNOWN_UPWARD in {__file__}")
    for arrow in arrows:
        print(arrow)
    if files == 0:
        print(f"no source files under {root}", file=sys.stderr)
        return 1
    print(f"{files} files, {len(arrows)} problems, {len(known_seen)} known upward includes left",
          file=sys.stderr)
    return 1 if arrows else 0


if __name__ == "__main__":
    sys.exit(main())
