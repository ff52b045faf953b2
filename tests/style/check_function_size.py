#!/usr/bin/python3
"""No function in our code longer than a limit (issue 21: 120 lines).

A function's lines run from the first line of its declaration (template and return type included)
to its closing brace, both counted: what a reader scrolls through. That is never fewer than
clang-tidy's readability-function-size counts (closing brace line minus opening brace line), so
the LineThreshold in .clang-tidy holds whenever this does. A lambda counts inside the function
that holds it; a lambda at namespace or class scope counts as a function of its own.

clang-tidy would need every translation unit parsed (minutes on this tree); this scanner reads
the sources alone: comments, string and character literals (raw strings too) and preprocessor
lines are blanked, then braces are matched and each brace at namespace or class scope is told
apart (namespace, class, function body, initializer) by the text before it.

Usage: check_function_size.py [--limit N] [--self-test] ROOT [DIR...]
Prints one line per long function (file:line: function NAME is N lines, limit L) and exits 1 if
there is any, 2 if a file cannot be scanned (unbalanced braces), 0 otherwise.
"""
import bisect
import os
import re
import sys

SOURCE_SUFFIXES = (".cpp", ".cc", ".hpp", ".h")
DEFAULT_DIRS = ("core", "render", "app", "ros", "physics")


class ScanError(Exception):
    pass


def blank(text):
    """The text with comments, literals and preprocessor lines replaced by spaces (newlines kept,
    so offsets and line numbers stay those of the source). String literals keep their quotes."""
    out = list(text)
    n = len(text)
    i = 0
    line_start = True  # only whitespace since the last newline

    def wipe(a, b):
        for k in range(a, b):
            if out[k] != "\n":
                out[k] = " "

    while i < n:
        c = text[i]
        if c == "\n":
            line_start = True
            i += 1
            continue
        if line_start and c == "#":
            # A directive, with its backslash-continued lines.
            j = i
            while j < n and text[j] != "\n":
                if text[j] == "\\" and j + 1 < n and text[j + 1] == "\n":
                    j += 2
                    continue
                if text.startswith("/*", j):  # a block comment may run past the line
                    end = text.find("*/", j + 2)
                    j = n if end < 0 else end + 2
                    continue
                j += 1
            wipe(i, j)
            i = j
            continue
        if not c.isspace():
            line_start = False
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            wipe(i, j)
            i = j
            continue
        if text.startswith("/*", i):
            j = text.find("*/", i + 2)
            if j < 0:
                raise ScanError("unterminated block comment at offset %d" % i)
            wipe(i, j + 2)
            i = j + 2
            continue
        if c == '"':
            # Raw string? The prefix ends in R: R"d(...)d", u8R"...", LR"...".
            k = i - 1
            while k >= 0 and (text[k].isalnum() or text[k] == "_"):
                k -= 1
            prefix = text[k + 1 : i]
            if prefix in ("R", "u8R", "uR", "UR", "LR"):
                paren = text.find("(", i)
                delim = text[i + 1 : paren]
                end = text.find(")" + delim + '"', paren)
                if paren < 0 or end < 0:
                    raise ScanError("unterminated raw string at offset %d" % i)
                wipe(i + 1, end + len(delim) + 1)
                i = end + len(delim) + 2
                continue
            j = i + 1
            while j < n and text[j] != '"':
                if text[j] == "\\":
                    j += 1
                elif text[j] == "\n":
                    raise ScanError("unterminated string at offset %d" % i)
                j += 1
            wipe(i + 1, j)
            i = j + 1
            continue
        if c == "'":
            # A digit separator (1'000'000) or a character literal.
            k = i - 1
            while k >= 0 and (text[k].isalnum() or text[k] in "_."):
                k -= 1
            if k + 1 < i and text[k + 1].isdigit():
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != "'":
                if text[j] == "\\":
                    j += 1
                elif text[j] == "\n":
                    raise ScanError("unterminated character literal at offset %d" % i)
                j += 1
            wipe(i, j + 1)
            i = j + 1
            continue
        i += 1
    return "".join(out)


def strip_balanced_suffix(head, close, open_):
    """If head ends with `close`, the head without that balanced group; else None."""
    if not head.endswith(close):
        return None
    depth = 0
    for k in range(len(head) - 1, -1, -1):
        if head[k] == close:
            depth += 1
        elif head[k] == open_:
            depth -= 1
            if depth == 0:
                return head[:k].rstrip()
    return None


SPECIFIERS = re.compile(r"(?:\b(?:const|volatile|noexcept|override|final|mutable|constexpr|consteval|"
                        r"try)|&&|&)\s*$")


def strip_specifiers(head):
    """The head without the specifiers that may follow a parameter list."""
    while True:
        head = head.rstrip()
        m = SPECIFIERS.search(head)
        if m:
            head = head[: m.start()]
            continue
        # noexcept(...)
        inner = strip_balanced_suffix(head, ")", "(")
        if inner is not None and inner.endswith("noexcept"):
            head = inner[: -len("noexcept")]
            continue
        return head


def top_level(head, pattern):
    """Offsets of regex matches in head outside any (), [] or {} group."""
    depth = 0
    hits = []
    compiled = re.compile(pattern)
    k = 0
    while k < len(head):
        ch = head[k]
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        elif depth == 0:
            m = compiled.match(head, k)
            if m:
                hits.append(m)
                k = m.end()
                continue
        k += 1
    return hits


NAME_BEFORE_PARAMS = re.compile(
    r"((?:[A-Za-z_]\w*\s*(?:<[^;{}]*?>)?\s*::\s*)*(?:~?[A-Za-z_]\w*|operator\s*(?:\(\s*\)|[^\s\w(]+|"
    r"\s[A-Za-z_][\w:<>\s*&]*)))\s*$")


def function_signature(head):
    """(is_function, name) for the text before a `{` at namespace or class scope."""
    h = head.strip()
    # A trailing return type: the signature is what comes before the last top-level `->`.
    arrows = top_level(h, r"->")
    if arrows:
        h = h[: arrows[-1].start()]
    h = strip_specifiers(h)
    # A lambda: `[...] {`, `[...](...) {`, `= [&](int x) mutable {`.
    params_removed = strip_balanced_suffix(h, ")", "(")
    before = params_removed if params_removed is not None else h
    capture_removed = strip_balanced_suffix(before, "]", "[")
    # A capture list follows an operator or an opening bracket, never a name (`int a[3]{...}`).
    if capture_removed is not None and not re.search(r"[\w\])]$", capture_removed):
        var = re.search(r"([A-Za-z_]\w*)\s*=\s*$", capture_removed)
        return True, "lambda" + (" " + var.group(1) if var else "")
    if params_removed is None:
        return False, None
    m = NAME_BEFORE_PARAMS.search(params_removed)
    name = re.sub(r"\s+", "", m.group(1)) if m else "?"
    if name in ("if", "for", "while", "switch", "catch"):
        return False, None
    return True, name


def classify(head, last_char):
    """What a `{` at namespace or class scope opens, given the text before it since the last
    declaration ended: ('namespace'|'class'|'function'|'group', name)."""
    h = re.sub(r"\b(?:public|private|protected)\s*:(?!:)", " ", head)
    h = re.sub(r"\[\[.*?\]\]", " ", h)
    while True:  # template <...> prefixes (nested angles, no braces inside)
        m = re.match(r"\s*template\s*<", h)
        if not m:
            break
        depth, k = 1, m.end()
        while k < len(h) and depth:
            depth += {"<": 1, ">": -1}.get(h[k], 0)
            k += 1
        h = h[k:]
    s = h.strip()
    if re.match(r"^(?:inline\s+)?namespace\b", s) or re.match(r'^extern\s*"\s*"$', s):
        return "namespace", None
    if s == "" or s.endswith("="):
        return "group", None
    if re.match(r"^(?:typedef\s+)?enum\b", s):
        return "group", None
    if re.search(r"\b(?:class|struct|union)\b", s) and not top_level(s, r"\("):
        name = re.search(r"\b(?:class|struct|union)\s+(?:alignas\s*\([^)]*\)\s*)?([A-Za-z_]\w*)", s)
        return "class", name.group(1) if name else None
    # A constructor's member initialisers: `X::X(int a) : a_{a}, b_(b) {`. The body's brace follows
    # a `)` or an initialiser's `{}`; one after a name opens that member's initialiser.
    inits = top_level(s, r"(?<!:):(?!:)")
    if inits and "?" not in s[: inits[0].start()]:
        if last_char in ")}":
            is_function, name = function_signature(s[: inits[0].start()])
            if is_function:
                return "function", name
        return "group", None
    is_function, name = function_signature(s)
    return ("function", name) if is_function else ("group", None)


def head_text(code, start, end, groups):
    """The code between start and end with each initialiser group in it written as `{}`."""
    parts = []
    pos = start
    for a, b in groups:
        parts.append(code[pos:a])
        parts.append("{}")
        pos = b + 1
    parts.append(code[pos:end])
    return "".join(parts)


class Scope:
    def __init__(self, kind, name, open_offset):
        self.kind = kind  # namespace, class, function or group
        self.name = name
        self.open = open_offset


def declaration_start(code, start):
    """The offset of a declaration's first character: after blanks and access labels."""
    label = re.compile(r"\s*(?:(?:public|private|protected)\s*:(?!:))?")
    while True:
        m = label.match(code, start)
        if m.end() == start:
            return start
        start = m.end()


def function_bodies(text):
    """(first line, last line, name) of every function in a C++ source text: from the first line
    of its declaration to its closing brace."""
    code = blank(text)
    newlines = [i for i, ch in enumerate(code) if ch == "\n"]

    def line(offset):
        return bisect.bisect_left(newlines, offset) + 1

    bodies = []
    stack = [Scope("namespace", None, -1)]
    # The declaration being read at namespace or class scope: where it starts, and the
    # initialiser groups (`a_{1}`, `x{...}`) already closed inside it.
    head_start, groups = 0, []
    for i, ch in enumerate(code):
        if ch not in "{};":
            continue
        top = stack[-1]
        if top.kind in ("function", "group"):
            if ch == "{":
                stack.append(Scope("group", None, i))
            elif ch == "}":
                closed = stack.pop()
                if closed.kind == "function":
                    bodies.append((line(closed.first), line(i), closed.name))
                if stack[-1].kind in ("namespace", "class"):
                    if closed.kind == "function":
                        head_start, groups = i + 1, []
                    else:
                        groups.append((closed.open, i))
            continue
        if ch == ";":
            head_start, groups = i + 1, []
        elif ch == "{":
            head = head_text(code, head_start, i, groups)
            stripped = head.rstrip()
            kind, name = classify(head, stripped[-1:])
            if kind == "function":
                owners = [s.name for s in stack if s.kind == "class" and s.name]
                if owners and "::" not in name:
                    name = "::".join(owners + [name])
            stack.append(Scope(kind, name, i))
            stack[-1].first = declaration_start(code, head_start)
            if kind in ("namespace", "class"):
                head_start, groups = i + 1, []
        else:  # the end of a namespace or class
            if len(stack) == 1:
                raise ScanError("unbalanced '}' at line %d" % line(i))
            stack.pop()
            head_start, groups = i + 1, []
    if len(stack) != 1:
        raise ScanError("unbalanced '{' opened at line %d" % line(stack[-1].open))
    return bodies


def source_files(root, dirs):
    for d in dirs:
        for base, subdirs, files in os.walk(os.path.join(root, d)):
            subdirs.sort()
            for name in sorted(files):
                if name.endswith(SOURCE_SUFFIXES):
                    yield os.path.join(base, name)


def self_test():
    """The scanner on the constructs that could fool it; an exception if it is fooled."""
    filler = "  x();\n" * 10
    sample = (
        '#include <a>\n#define M(x) { x\nnamespace n {\nnamespace {\n'
        'struct S : B<int> {\n  S() : a_{1}, b_(2) {\n' + filler + '  }\n'
        '  int a_{0};\npublic:\n  int f() const {\n    auto s = "}{";\n    char c = \'}\';\n'
        '    // }\n    /* { */\n    int big = 1\'000;\n    auto r = R"x(})x";\n    return 1;\n  }\n'
        '  bool operator==(const S& o) const noexcept { return true; }\n};\n'
        'enum class E : int { a, b };\nconst int kTable[2]{1, 2};\n'
        'const auto kLambda = [](int v) -> int {\n' + filler + '  return v;\n};\n'
        '}  // namespace\n'
        'template <typename T, int N>\nauto g(T t) -> decltype(t) {\n'
        '  auto h = [&] {\n    if (t) { return 1; }\n    return 2;\n  };\n' + filler + '  return t;\n}\n'
        'extern "C" { void c_fn(void) { } }\n}  // namespace n\n')
    got = [(name, last - first) for first, last, name in function_bodies(sample)]
    want = [("S::S", 11), ("S::f", 8), ("S::operator==", 0), ("lambda kLambda", 12), ("g", 17),
            ("c_fn", 0)]
    if got != want:
        raise AssertionError("self-test: found %s, expected %s" % (got, want))


def main(argv):
    limit = 120
    args = argv[1:]
    if args[:1] == ["--limit"]:
        limit = int(args[1])
        args = args[2:]
    self_test()
    if not args:
        print(__doc__.strip().splitlines()[-4])
        return 2
    root, dirs = args[0], args[1:] or list(DEFAULT_DIRS)
    long_ones, count, failed = [], 0, False
    for path in source_files(root, dirs):
        with open(path, encoding="utf-8") as f:
            text = f.read()
        rel = os.path.relpath(path, root)
        try:
            bodies = function_bodies(text)
        except ScanError as e:
            print("%s: cannot scan: %s" % (rel, e))
            failed = True
            continue
        count += len(bodies)
        for first, last, name in bodies:
            if last - first + 1 > limit:
                long_ones.append((rel, first, name, last - first + 1))
    for rel, first, name, lines in long_ones:
        print("%s:%d: function %s is %d lines (limit %d)" % (rel, first, name, lines, limit))
    print("%d function bodies in %s, %d longer than %d lines" %
          (count, ", ".join(dirs), len(long_ones), limit))
    if failed:
        return 2
    # Hundreds of bodies are expected: far fewer means the scanner lost its way.
    if count < 100:
        print("expected hundreds of function bodies, found %d" % count)
        return 2
    return 1 if long_ones else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
