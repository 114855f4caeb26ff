#!/usr/bin/env python3
"""Lists the C++ functions longer than a limit (default 120 lines), longest first.

A brace counter, not a parser: comments, strings and character literals are
blanked, then every '{' at namespace or class scope whose header (the text
since the previous ';', '{' or '}') holds a ')' opens a function, which ends
at its matching '}'. A function's length runs from its header's first line
to its closing brace. Lambdas and local classes count toward the function
they are in.

  scripts/long_functions.py                 # engine ik scene demos tools
  scripts/long_functions.py --limit 80 ik   # other folders or limit
Exits 1 when a function is over the limit.
"""
import argparse
import pathlib
import re
import subprocess
import sys

DEFAULT_DIRS = ["engine", "ik", "scene", "demos", "tools"]
SUFFIXES = {".cc", ".cpp", ".h", ".hpp"}


def blank(text):
    """The text with comments, strings and char literals replaced by spaces (newlines kept)."""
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
        elif text.startswith('R"', i) and (i == 0 or not (text[i - 1].isalnum() or text[i - 1] == "_")):
            m = re.match(r'R"([^(\s]*)\(', text[i:])
            end = text.find(")" + m.group(1) + '"', i) if m else -1
            j = n if end < 0 else end + len(m.group(1)) + 2
            out.append('""' + re.sub(r"[^\n]", " ", text[i + 2:j]))
            i = j
        elif c in "\"'":
            if c == "'" and i > 0 and text[i - 1].isalnum():  # digit separator 1'000
                out.append(c)
                i += 1
                continue
            j = i + 1
            while j < n and text[j] != c and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (min(j, n) - i - 1) + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


def functions(path):
    """(length, first line, name) of every function defined in the file."""
    text = blank(path.read_text(encoding="utf-8", errors="replace"))
    stack = []  # (kind, start line, name) per open brace
    found = []
    line = 1
    header_start = 0  # offset where the current header began
    for i, c in enumerate(text):
        if c == "\n":
            line += 1
        if c not in "{};":
            continue
        header = text[header_start:i]
        if c == "{":
            at_scope = not stack or stack[-1][0] in ("namespace", "class")
            if not at_scope:  # inside a function or an initializer
                stack.append(("block", line, ""))
            elif re.search(r"\bnamespace\b", header) or re.search(r"\bextern\s+\"", header):
                stack.append(("namespace", line, ""))
            elif re.match(r"\s*(template\s*<.*>\s*)?(class|struct|union|enum)\b", header, re.S):
                stack.append(("class", line, ""))
            elif ")" in header and not re.search(r"=\s*$", header.strip()):
                first = header_start + len(header) - len(header.lstrip())
                start = text.count("\n", 0, first) + 1
                m = re.search(r"(operator\s*\S+|[~\w:]+)\s*\(", header)
                name = m.group(1) if m else "?"
                stack.append(("function", start, name))
            elif re.search(r"\b(class|struct|union|enum)\b", header):
                stack.append(("class", line, ""))
            else:
                stack.append(("block", line, ""))
        elif c == "}" and stack:
            kind, start, name = stack.pop()
            if kind == "function":
                found.append((line - start + 1, start, name))
        header_start = i + 1
    return found


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("dirs", nargs="*", default=DEFAULT_DIRS)
    parser.add_argument("--limit", type=int, default=120)
    args = parser.parse_args()
    root = pathlib.Path(__file__).resolve().parent.parent
    files = subprocess.run(["git", "-C", str(root), "ls-files", "--", *args.dirs],
                           capture_output=True, text=True, check=True).stdout.split()
    rows = []
    for f in files:
        p = root / f
        if p.suffix not in SUFFIXES or not p.is_file():
            continue
        for length, start, name in functions(p):
            if length > args.limit:
                rows.append((length, f"{f}:{start}", name))
    rows.sort(reverse=True)
    for length, where, name in rows:
        print(f"{length:5d}  {where}  {name}")
    print(f"{len(rows)} function(s) over {args.limit} lines in {' '.join(args.dirs)}")
    return 1 if rows else 0


if __name__ == "__main__":
    sys.exit(main())
