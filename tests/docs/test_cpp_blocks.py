"""Every C++ block of the documentation compiles (docs/*.md and README.md, ```cpp fences), each as
a translation unit of its own against the library's headers, as a reader would paste it. A block
that includes "NAME_trust.hpp" (a header `gaittrust trust --format cpp` writes) gets that header
made first from the preset NAME.

usage: test_cpp_blocks.py SOURCE_DIR CXX CLI INCLUDE_DIR..."""
import glob
import os
import re
import subprocess
import sys
import tempfile


def blocks(path):
    text = open(path, encoding="utf-8").read()
    for m in re.finditer(r"^```(?:cpp|c\+\+|C\+\+)\n(.*?)^```", text, re.S | re.M):
        line = text.count("\n", 0, m.start()) + 1
        yield line, m.group(1)


def main():
    source, cxx, cli, includes = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
    docs = sorted(glob.glob(os.path.join(source, "docs", "*.md"))) + [
        os.path.join(source, "README.md")]
    found, failed = 0, []
    with tempfile.TemporaryDirectory() as d:
        for doc in docs:
            for line, code in blocks(doc):
                found += 1
                name = "%s_%d" % (os.path.basename(doc).replace(".", "_"), line)
                for header in re.findall(r'#include "(\w+)_trust\.hpp"', code):
                    subprocess.run([cli, "trust", "--preset", header, "--window", "0.01",
                                    "--format", "cpp", "--out",
                                    os.path.join(d, header + "_trust.hpp")], check=True)
                unit = os.path.join(d, name + ".cpp")
                with open(unit, "w") as f:
                    f.write(code)
                cmd = [cxx, "-std=c++20", "-Wall", "-Wextra", "-c", unit, "-o",
                       os.path.join(d, name + ".o"), "-I", d]
                for i in includes:
                    cmd += ["-I", i]
                r = subprocess.run(cmd, capture_output=True, text=True)
                where = "%s:%d" % (os.path.relpath(doc, source), line)
                if r.returncode != 0:
                    failed.append(where)
                    print("FAIL %s\n%s" % (where, r.stderr), file=sys.stderr)
                else:
                    print("ok   %s" % where)
    if found < 2:
        print("expected the C++ blocks of conventions.md and formats.md, found %d" % found,
              file=sys.stderr)
        return 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
