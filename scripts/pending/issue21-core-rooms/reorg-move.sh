#!/bin/bash
# issue 21 §1: move core/src and core/include/gaittrust into rooms, rewrite every include and path.
# Run at the top of a clean checkout of main: bash /work/wt/reorg-move.sh
set -euo pipefail
test -f core/CMakeLists.txt
git diff --quiet && git diff --cached --quiet || { echo "tree not clean" >&2; exit 1; }
python3 - <<'PY'
import os, re, subprocess, sys

# old path (relative to core/) -> new path
MAP_TEXT = """
# model: the robot, its gait and the curve
include/gaittrust/model/gait.hpp               include/gaittrust/model/gait.hpp
include/gaittrust/model/presets.hpp            include/gaittrust/model/presets.hpp
include/gaittrust/model/parameter_registry.hpp include/gaittrust/model/parameter_registry.hpp
include/gaittrust/model/kinematics.hpp         include/gaittrust/model/kinematics.hpp
include/gaittrust/model/virtual_chassis.hpp    include/gaittrust/model/virtual_chassis.hpp
include/gaittrust/model/curve.hpp              include/gaittrust/model/curve.hpp
include/gaittrust/model/curve_spikes.hpp       include/gaittrust/model/curve_spikes.hpp
include/gaittrust/model/pose.hpp               include/gaittrust/model/pose.hpp
src/gait.cpp                             src/model/gait.cpp
src/presets.cpp                          src/model/presets.cpp
src/parameter_registry.cpp               src/model/parameter_registry.cpp
src/kinematics.cpp                       src/model/kinematics.cpp
src/virtual_chassis.cpp                  src/model/virtual_chassis.cpp
src/curve.cpp                            src/model/curve.cpp
src/curve_kernel.cpp                     src/model/curve_kernel.cpp
src/curve_kernel.hpp                     src/model/curve_kernel.hpp
src/curve_spikes.cpp                     src/model/curve_spikes.cpp
src/pose.cpp                             src/model/pose.cpp
# trust: the trust rule, its table, the filters' use of G, sweeps of both
include/gaittrust/trust/trust.hpp              include/gaittrust/trust/trust.hpp
include/gaittrust/trust/trust_lookup.hpp       include/gaittrust/trust/trust_lookup.hpp
include/gaittrust/trust/filter.hpp             include/gaittrust/trust/filter.hpp
include/gaittrust/trust/sweep.hpp              include/gaittrust/trust/sweep.hpp
src/trust.cpp                            src/trust/trust.cpp
src/intervals.cpp                        src/trust/intervals.cpp
src/sweep.cpp                            src/trust/sweep.cpp
# timing
include/gaittrust/timing/timing.hpp             include/gaittrust/timing/timing.hpp
include/gaittrust/timing/timing_design.hpp      include/gaittrust/timing/timing_design.hpp
include/gaittrust/timing/timing_lookup.hpp      include/gaittrust/timing/timing_lookup.hpp
include/gaittrust/timing/timing_settings.hpp    include/gaittrust/timing/timing_settings.hpp
include/gaittrust/timing/timing_table.hpp       include/gaittrust/timing/timing_table.hpp
src/timing.cpp                           src/timing/timing.cpp
src/timing_design.cpp                    src/timing/timing_design.cpp
src/timing_settings.cpp                  src/timing/timing_settings.cpp
src/timing_table.cpp                     src/timing/timing_table.cpp
# slam: the recorded curve is computed from slam's Trajectory and PhaseLog
include/gaittrust/slam/recorded_curve.hpp     include/gaittrust/slam/recorded_curve.hpp
src/recorded_curve.cpp                   src/slam/recorded_curve.cpp
# io: the replay inputs read files of every kind
include/gaittrust/io/replay_inputs.hpp include/gaittrust/io/replay_inputs.hpp
src/slam/replay_inputs.cpp               src/io/replay_inputs.cpp
# text: utilities below every room
include/gaittrust/text/atomic_file.hpp     include/gaittrust/text/atomic_file.hpp
include/gaittrust/text/number_format.hpp   include/gaittrust/text/number_format.hpp
include/gaittrust/text/text_file.hpp       include/gaittrust/text/text_file.hpp
include/gaittrust/text/zip_archive.hpp     include/gaittrust/text/zip_archive.hpp
include/gaittrust/text/npy_array.hpp       include/gaittrust/text/npy_array.hpp
include/gaittrust/text/python_float.hpp    include/gaittrust/text/python_float.hpp
src/io/atomic_file.cpp                   src/text/atomic_file.cpp
src/io/number_format.cpp                 src/text/number_format.cpp
src/io/text_file.cpp                     src/text/text_file.cpp
src/io/zip_archive.cpp                   src/text/zip_archive.cpp
src/io/npy_array.cpp                     src/text/npy_array.cpp
src/io/python_float.cpp                  src/text/python_float.cpp
src/io/tokens.cpp                        src/text/tokens.cpp
src/io/tokens.hpp                        src/text/tokens.hpp
src/io/text_lines.hpp                    src/text/text_lines.hpp
src/io/json_reader.cpp                   src/text/json_reader.cpp
src/io/json_reader.hpp                   src/text/json_reader.hpp
src/io/yaml_document.cpp                 src/text/yaml_document.cpp
src/io/yaml_document.hpp                 src/text/yaml_document.hpp
src/io/nesting_limit.cpp                 src/text/nesting_limit.cpp
src/io/nesting_limit.hpp                 src/text/nesting_limit.hpp
src/io/key_value_line.cpp                src/text/key_value_line.cpp
src/io/key_value_line.hpp                src/text/key_value_line.hpp
src/io/cpp_identifier.cpp                src/text/cpp_identifier.cpp
src/io/cpp_identifier.hpp                src/text/cpp_identifier.hpp
"""
MAP = {}
for line in MAP_TEXT.splitlines():
    line = line.split('#')[0].strip()
    if line:
        a, b = line.split()
        MAP['core/' + a] = 'core/' + b

files = subprocess.run(['git', 'ls-files'], capture_output=True, text=True, check=True).stdout.split()
missing = [o for o in MAP if o not in files]
if missing:
    sys.exit('not in the tree: ' + ' '.join(missing))
clash = [n for n in MAP.values() if n in files]
if clash:
    sys.exit('already there: ' + ' '.join(clash))

SRC = 'core/src/'
PUB = 'core/include/'
# A file new in main in a room-less place would be left behind silently: name it.
for f in files:
    if f in MAP: continue
    if (f.startswith(SRC) and f.count('/') == 2 and f not in ('core/src/error.cpp', 'core/src/version.hpp.in')) or \
       (f.startswith(PUB + 'gaittrust/') and f.count('/') == 3 and f != 'core/include/gaittrust/error.hpp'):
        sys.exit('not mapped (add it to the map): ' + f)

def new_of(path):
    return MAP.get(path, path)

INCLUDE_RE = re.compile(r'^(\s*#\s*include\s*)"([^"]+)"', re.M)

# 1. quoted includes of core's private headers (core/src is on the private include path of core
#    and of the unit tests): resolved as the compiler does, rewritten to the moved file.
def rewrite_quoted(path, text):
    old_dir = os.path.dirname(path)
    new_dir = os.path.dirname(new_of(path))
    roots = [SRC] if path.startswith('core/') or path.startswith('tests/unit/') else []
    def repl(m):
        inc = m.group(2)
        target = None
        for base in [old_dir + '/'] + roots:
            cand = os.path.normpath(base + inc)
            if cand in files:
                target = cand
                break
        if target is None or not target.startswith(SRC):
            return m.group(0)
        tnew = new_of(target)
        # still found as written?
        for base in [new_dir + '/'] + roots:
            if os.path.normpath(base + inc) == tnew:
                return m.group(0)
        return m.group(1) + '"' + os.path.relpath(tnew, SRC) + '"'
    return INCLUDE_RE.sub(repl, text)

# 2. every spelling of a moved path: <gaittrust/x.hpp>, core/src/x.cpp, src/x.cpp in core's CMake.
subs = []
for o, n in MAP.items():
    if o.startswith(PUB):
        subs.append((o[len(PUB):], n[len(PUB):]))      # gaittrust/x.hpp (also core/include/...)
    else:
        subs.append((o, n))                           # core/src/x.cpp
        subs.append(('@CORE@' + o[len('core/'):], n[len('core/'):]))  # src/x.cpp in core/CMakeLists
pattern_cache = {}
def rewrite_paths(path, text):
    for o, n in subs:
        core_rel = o.startswith('@CORE@')
        if core_rel:
            if path != 'core/CMakeLists.txt': continue
            o = o[len('@CORE@'):]
        key = (o, core_rel)
        if key not in pattern_cache:
            pattern_cache[key] = re.compile(r'(?<![A-Za-z0-9_./-])' + ('' if core_rel else r'(?:[A-Za-z0-9_./-]*?/)??') + re.escape(o) + r'(?![A-Za-z0-9_])')
        # only the path itself changes: keep any prefix such as core/include/ or ${..}/include/
        def repl(m, o=o, n=n):
            s = m.group(0)
            return s[: len(s) - len(o)] + n
        text = pattern_cache[key].sub(repl, text)
    return text

TEXT_EXT = ('.cpp', '.hpp', '.h', '.in', '.txt', '.cmake', '.md', '.py', '.sh', '.yaml', '.yml', '.json', '.cfg', '.toml')
changed = []
for f in files:
    if not (f.endswith(TEXT_EXT) or os.path.basename(f) in ('run',)):
        continue
    if not os.path.isfile(f):
        continue
    try:
        text = open(f, encoding='utf-8').read()
    except UnicodeDecodeError:
        continue
    new = text
    if f.endswith(('.cpp', '.hpp', '.h', '.in')):
        new = rewrite_quoted(f, new)
    new = rewrite_paths(f, new)
    if new != text:
        open(f, 'w', encoding='utf-8').write(new)
        a, b = text.split('\n'), new.split('\n')
        assert len(a) == len(b)
        changed.append((f, [i + 1 for i in range(len(a)) if a[i] != b[i]]))

# 3. the moves themselves (after the rewrite, so git sees content + rename)
for o, n in MAP.items():
    os.makedirs(os.path.dirname(n), exist_ok=True)
    subprocess.run(['git', 'mv', o, n], check=True)

# 4. include order of the rewritten C++ files (clang-format on the include lines only)
# and on the other rewritten lines (a comment naming a longer path is reflowed)
for f, lines_changed in changed:
    f = new_of(f)
    if not f.endswith(('.cpp', '.hpp')): continue
    lines = open(f, encoding='utf-8').read().split('\n')
    idx = [i + 1 for i, l in enumerate(lines) if re.match(r'\s*#\s*include', l)]
    ranges = ['--lines=%d:%d' % (idx[0], idx[-1])] if idx else []
    ranges += ['--lines=%d:%d' % (i, i) for i in lines_changed if not re.match(r'\s*#\s*include', lines[i - 1])]
    if ranges:
        subprocess.run(['clang-format', '-i'] + ranges + [f], check=True)
print('moved %d files, rewrote %d' % (len(MAP), len(changed)))
PY
