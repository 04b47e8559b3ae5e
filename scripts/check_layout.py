#!/usr/bin/env python3
"""Checks the size rules of docs/architecture.md ("Size rules") on src/:
no file over 300 lines, no function over 80 lines unless it is one of the vectorised hot
loops that docs/architecture.md names (its "Long functions" list). Functions are found the
braces they open: a body whose header ends in a parameter list (and qualifiers or a
constructor's initialisers) at namespace or class scope; lambdas and blocks inside it
count towards it.

usage: check_layout.py SOURCE_DIR   (exit 1 and a list when a rule is broken)
"""
import os
import re
import sys

MAX_FILE_LINES = 300
MAX_FUNCTION_LINES = 80
def strip_comments_and_literals(text):
    """The text with comments, string and character literals blanked (newlines kept)."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if c == "#" and (i == 0 or text[i - 1] == "\n" or text[:i].rsplit("\n", 1)[-1].strip() == ""):
            j = text.find("\n", i)
            while j > 0 and text[j - 1] == "\\":
                j = text.find("\n", j + 1)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
            out.append(" " * (j - i))
            i = j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("".join(ch if ch == "\n" else " " for ch in text[i:j]))
            i = j
        elif c in "\"'" and not (c == "'" and i > 0 and text[i - 1].isalnum()):
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == "\\" else 1
            out.append(c + " " * (j - i - 1) + c)
            i = j + 1
        else:
            out.append(c)
            i += 1
    return "".join(out)


SCOPE = re.compile(r"(\[\[.*?\]\]\s*)?(inline\s+)?(namespace|struct|class|union|enum|extern)\b")
FUNCTION_HEADER = re.compile(r"\)\s*(const|noexcept|override|final|mutable|\s|->\s*[\w:<>,*& ]+)*$")


NOT_NAMES = {"__attribute__", "alignas", "requires", "decltype", "template", "noexcept"}


def function_name(definition):
    """The first name followed by a parameter list outside any parentheses."""
    depth = 0
    for m in re.finditer(r"([~\w:]+)\s*\(|[()]", definition):
        if m.group(0) == "(":
            depth += 1
        elif m.group(0) == ")":
            depth -= 1
        else:
            if depth == 0 and m.group(1) not in NOT_NAMES:
                return m.group(1)
            depth += 1
    return "?"


def function_spans(text):
    """(name, first line, length in lines) of every function body at namespace or class
    scope; lambdas and blocks inside a function count towards it."""
    code = strip_comments_and_literals(text)
    spans, stack = [], []  # stack of (kind, header start offset)
    header_start = 0
    for pos, c in enumerate(code):
        if c in ";":
            if not stack or stack[-1][0] in ("scope",):
                header_start = pos + 1
        elif c == "{":
            inside_function = any(kind == "function" for kind, _ in stack)
            header = code[header_start:pos].strip()
            if inside_function:
                kind = "block"
            elif SCOPE.match(re.sub(r"^template\s*<.*?>\s*", "", header, flags=re.S)):
                kind = "scope"
            elif FUNCTION_HEADER.search(header) or re.search(r"\)\s*:\s*[\w:]+\s*[({]", header) or \
                    re.search(r"\)\s*$", header):
                kind = "function"
            else:
                kind = "init"
            stack.append((kind, header_start))
            if kind == "scope":
                header_start = pos + 1
        elif c == "}" and stack:
            kind, start = stack.pop()
            if kind == "function":
                first = start + len(code[start:]) - len(code[start:].lstrip())
                line0 = code.count("\n", 0, first) + 1
                line1 = code.count("\n", 0, pos) + 1
                spans.append((function_name(code[first:pos]), line0, line1 - line0 + 1))
            if not stack or stack[-1][0] == "scope":
                header_start = pos + 1
    return spans


def allowed_long_functions(source_dir):
    """Names listed under '## Long functions' in docs/architecture.md, as `name`."""
    path = os.path.join(source_dir, "docs", "architecture.md")
    names, inside = set(), False
    with open(path, encoding="utf-8") as f:
        for line in f:
            if line.startswith("## "):
                inside = line.strip() == "## Long functions"
            elif inside and line.startswith("- "):
                names.update(re.findall(r"`([~\w:]+)`", line.split(":")[0]))
    return names


def main():
    source_dir = sys.argv[1] if len(sys.argv) > 1 else "."
    allowed = allowed_long_functions(source_dir)
    problems = []
    for root, _, files in os.walk(os.path.join(source_dir, "src")):
        for name in sorted(files):
            if not name.endswith((".cpp", ".hpp")):
                continue
            path = os.path.join(root, name)
            rel = os.path.relpath(path, source_dir)
            with open(path, encoding="utf-8") as f:
                text = f.read()
            lines = text.count("\n")
            if lines > MAX_FILE_LINES:
                problems.append(f"{rel}: {lines} lines (at most {MAX_FILE_LINES})")
            for func, first, length in function_spans(text):
                short = func.split("::")[-1]
                if length > MAX_FUNCTION_LINES and func not in allowed and short not in allowed:
                    problems.append(f"{rel}:{first}: function {func} has {length} lines "
                                    f"(at most {MAX_FUNCTION_LINES}, or list it in "
                                    "docs/architecture.md 'Long functions')")
    for p in problems:
        print(p)
    if problems:
        return 1
    print(f"check_layout: src/ keeps the size rules (files <= {MAX_FILE_LINES} lines, "
          f"functions <= {MAX_FUNCTION_LINES} lines but {len(allowed)} named hot loops)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
