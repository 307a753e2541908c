#!/usr/bin/env python3
"""Lists C++ functions longer than a limit (default 120 lines) and files longer than a limit.

A lexical scan, good enough for this code base's style: a function body is a '{' that follows a
')' (optionally followed by const, noexcept, override, a trailing return type or an initialiser
list) at namespace or class scope, up to its matching '}'. Lambdas inside a function count toward
that function. Comments, strings and character literals are skipped.

usage: scripts/function_lengths.py [--max-lines N] [--max-file-lines M --file-glob GLOB] PATH...
Exits 1 when anything is over the limits.
"""
import argparse
import fnmatch
import pathlib
import re
import sys


def strip(text):
    """Replaces comments and string/char literals by spaces, keeping newlines."""
    out = []
    i, n = 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append(re.sub(r"[^\n]", " ", text[i:j]))
            i = j
        elif c == 'R' and text.startswith('R"', i):
            m = re.match(r'R"([^(]*)\(', text[i:])
            if m:
                end = ")" + m.group(1) + '"'
                j = text.find(end, i + m.end())
                j = n if j < 0 else j + len(end)
                out.append(re.sub(r"[^\n]", " ", text[i:j]))
                i = j
            else:
                out.append(c)
                i += 1
        elif c in "\"'":
            if c == "'" and i > 0 and (text[i - 1].isalnum()):
                out.append(c)  # digit separator 1'000
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(" " * (j + 1 - i))
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


HEAD = re.compile(r"\)\s*(const\s*)?(noexcept\s*)?(override\s*)?(final\s*)?(->\s*[\w:<>,\s&*]+)?\s*$")


def functions(path):
    text = strip(path.read_text(errors="replace"))
    stack = []  # (kind, line, name)
    line = 1
    found = []
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        elif c == "{":
            before = text[max(0, i - 400):i]
            in_function = any(k == "f" for k, _, _ in stack)
            kind = "b"
            name = ""
            if not in_function:
                # strip a constructor initialiser list: ") : a_(x), b_{y} {"
                head = re.sub(r"\)\s*:\s*[\w\s:,()<>.{}\[\]*&+\-/\"]*$", ")", before)
                if HEAD.search(head):
                    kind = "f"
                    m = re.search(r"([\w:~]+(?:operator\s*\S+)?)\s*\([^()]*(?:\([^()]*\)[^()]*)*\)[^()]*$", head)
                    name = m.group(1) if m else "?"
            stack.append((kind, line, name))
        elif c == "}" and stack:
            kind, start, name = stack.pop()
            if kind == "f":
                found.append((name, start, line, line - start + 1))
    return found


def self_test():
    """The scanner finds a long function through lambdas, strings and comments with braces."""
    import tempfile
    body = "\n".join(["  x += 1;  // } {"] * 125)
    text = ('namespace a {\nconst char* s = "{{{";\nint Long(int x) {\n  auto f = [&](int y) {\n    return y;\n  };\n'
            + body + '\n  return f(x);\n}\nint Short() { return 1; }\n}  // namespace a\n')
    with tempfile.NamedTemporaryFile("w", suffix=".cc", delete=False) as f:
        f.write(text)
    found = {name: length for name, _, _, length in functions(pathlib.Path(f.name))}
    pathlib.Path(f.name).unlink()
    ok = found.get("Long", 0) == 131 and found.get("Short") == 1 and len(found) == 2
    print("self-test", "passed" if ok else "FAILED", found)
    return 0 if ok else 1


def main():
    if sys.argv[1:] == ["--self-test"]:
        return self_test()
    parser = argparse.ArgumentParser()
    parser.add_argument("paths", nargs="+")
    parser.add_argument("--max-lines", type=int, default=120)
    parser.add_argument("--max-file-lines", type=int, default=0)
    parser.add_argument("--file-glob", default="*")
    args = parser.parse_args()
    bad = 0
    files = []
    for p in args.paths:
        p = pathlib.Path(p)
        files += sorted(p.rglob("*.cc")) + sorted(p.rglob("*.h")) if p.is_dir() else [p]
    for f in files:
        for name, start, end, length in functions(f):
            if length > args.max_lines:
                print(f"{f}:{start}: {name} is {length} lines (limit {args.max_lines})")
                bad = 1
        if args.max_file_lines and fnmatch.fnmatch(str(f), args.file_glob):
            n = f.read_text(errors="replace").count("\n")
            if n > args.max_file_lines:
                print(f"{f}: {n} lines (limit {args.max_file_lines})")
                bad = 1
    return bad


if __name__ == "__main__":
    sys.exit(main())
