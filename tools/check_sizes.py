#!/usr/bin/env python3
"""Keep runtime/ readable: no file over MAX_FILE_LINES lines, no function over
MAX_FUNCTION_LINES lines (from the line of its opening brace to the line of its
closing brace), except what ALLOWED below names with its reason.

Usage: check_sizes.py RUNTIME_DIR
Prints every file and function over the limits that is not allowed, and every
allow-list entry that no longer applies, and exits 1 if there is any; 0 otherwise.
"""

import os
import re
import sys

MAX_FILE_LINES = 800
MAX_FUNCTION_LINES = 120

# What must stay over the limits, each with its reason. Paths are relative to
# runtime/; a function entry is "path:function".
ALLOWED = {
    # 938 lines: being split on another branch; drop this entry when that lands.
    "output/plot.c": "being split elsewhere",
    # 800 lines, at the limit: being edited on another branch, which may take it
    # over until it is split; drop this entry when that lands.
    "solve/solver.c": "being edited elsewhere",
}
# Entries that may be unused (a file at the limit, being edited elsewhere).
MAY_BE_UNUSED = {"solve/solver.c"}

IDENT = re.compile(r"([A-Za-z_][A-Za-z_0-9]*)\s*\($")


def strip_code(text):
    """The text with comments, string and character literals and preprocessor
    lines blanked out (newlines kept, so line numbers still hold)."""
    out = []
    i, n = 0, len(text)
    at_line_start = True
    while i < n:
        c = text[i]
        if at_line_start and c == "#":
            # A preprocessor line, with its continuations.
            while i < n and text[i] != "\n":
                if text[i] == "\\" and i + 1 < n and text[i + 1] == "\n":
                    out.append("\n")
                    i += 2
                    continue
                i += 1
            continue
        if c == "/" and text.startswith("/*", i):
            end = text.find("*/", i + 2)
            end = n if end < 0 else end + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:end]))
            i = end
            continue
        if c == "/" and text.startswith("//", i):
            while i < n and text[i] != "\n":
                i += 1
            continue
        if c in "\"'":
            quote = c
            out.append(" ")
            i += 1
            while i < n and text[i] != quote:
                if text[i] == "\\":
                    i += 1
                out.append("\n" if i < n and text[i] == "\n" else " ")
                i += 1
            out.append(" ")
            i += 1
            continue
        out.append(c)
        if c == "\n":
            at_line_start = True
        elif not c.isspace():
            at_line_start = False
        i += 1
    return "".join(out)


def functions(text):
    """(name, first_line, last_line) of every function definition in C text."""
    code = strip_code(text)
    found = []
    depth = 0
    header = []  # code since the last top-level ';' or '}'
    start_line = None
    name = None
    paren = 0
    line = 1
    for c in code:
        if c == "\n":
            line += 1
        if depth == 0:
            if c == "{":
                head = "".join(header)
                # A function: its header ends with a parameter list and is no
                # initializer or type definition.
                if paren == 0 and head.rstrip().endswith(")") and "=" not in head:
                    name = function_name(head)
                    start_line = line
                else:
                    name = None
                depth = 1
                header = []
                continue
            if c == "(":
                paren += 1
            elif c == ")":
                paren -= 1
            if c == ";":
                header = []
            else:
                header.append(c)
        else:
            if c == "{":
                depth += 1
            elif c == "}":
                depth -= 1
                if depth == 0:
                    if name:
                        found.append((name, start_line, line))
                    name = None
                    header = []
    return found


def function_name(head):
    """The name of the function whose header (up to its closing parenthesis) is head."""
    depth = 0
    for i in range(len(head) - 1, -1, -1):
        if head[i] == ")":
            depth += 1
        elif head[i] == "(":
            depth -= 1
            if depth == 0:
                m = IDENT.search(head[: i + 1])
                return m.group(1) if m else "?"
    return "?"


def main():
    if len(sys.argv) != 2:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    root = sys.argv[1]
    problems = []
    used = set()
    for dirpath, _, names in sorted(os.walk(root)):
        for fname in sorted(names):
            if not fname.endswith((".c", ".h")):
                continue
            path = os.path.join(dirpath, fname)
            rel = os.path.relpath(path, root).replace(os.sep, "/")
            with open(path, encoding="utf-8") as f:
                text = f.read()
            nlines = text.count("\n")
            if nlines > MAX_FILE_LINES:
                if rel in ALLOWED:
                    used.add(rel)
                else:
                    problems.append(f"{rel}: {nlines} lines (at most {MAX_FILE_LINES})")
            for fn, first, last in functions(text):
                length = last - first + 1
                if length <= MAX_FUNCTION_LINES:
                    continue
                key = f"{rel}:{fn}"
                if key in ALLOWED:
                    used.add(key)
                elif rel in ALLOWED:
                    used.add(rel)
                else:
                    problems.append(
                        f"{rel}:{first}: function {fn} is {length} lines "
                        f"(at most {MAX_FUNCTION_LINES})"
                    )
    for key in sorted(set(ALLOWED) - used - MAY_BE_UNUSED):
        problems.append(f"{key}: in the allow-list but no longer over the limits; remove it")
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
