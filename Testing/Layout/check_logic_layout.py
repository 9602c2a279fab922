#!/usr/bin/env python3
"""The house rules of Logic/ (Docs/Design.md), checked on the sources.

- Every kernel file sits in one stage folder; Logic/'s top holds only the VTK filters.
- A file includes only headers of its own stage or of earlier ones, in the order the pipeline
  runs them; no kernel includes a VTK filter of the top (they are built on the kernels).
- No include cycle among Logic/'s files.
- No function longer than 150 lines outside fixtures/ (a long algorithm is written as named
  passes). The scan is lexical: comments and string literals are blanked, then a brace that
  follows a parameter list at namespace scope opens a function, lambdas inside counting towards
  it.

Usage: check_logic_layout.py LOGIC_DIR; exits 1 and lists every breach.
       check_logic_layout.py --self-test; a made-up tree with one breach of each kind must
       give exactly those breaches (so that the check itself cannot silently pass).
"""
import os
import re
import sys

STAGES = ["core", "io", "validation", "arrangement", "exploration", "selection", "surfacing",
          "pipeline", "fixtures"]
LONG_FUNCTION_EXEMPT = {"fixtures"}
MAX_FUNCTION_LINES = 150
TOP_FILES = {"CMakeLists.txt", "vtk.module"}
TOP_FOLDERS = {"Slicer"}

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def blank(text):
    """The text with comments and string/char literals replaced by spaces (newlines kept)."""
    out = []
    i, n = 0, len(text)
    while i < n:
        if text.startswith("//", i):
            j = text.find("\n", i)
            j = n if j < 0 else j
        elif text.startswith("/*", i):
            j = text.find("*/", i + 2)
            j = n if j < 0 else j + 2
        elif text.startswith('R"', i) and re.match(r'R"[^(\s]*\(', text[i:]):
            delim = re.match(r'R"([^(\s]*)\(', text[i:]).group(1)
            j = text.find(")" + delim + '"', i)
            j = n if j < 0 else j + len(delim) + 2
        elif text[i] in "\"'" and not (text[i] == "'" and i > 0 and text[i - 1].isalnum()):
            quote, j = text[i], i + 1
            while j < n and text[j] != quote and text[j] != "\n":
                j += 2 if text[j] == "\\" else 1
            j = min(j + 1, n)
        else:
            out.append(text[i])
            i += 1
            continue
        out.append("".join(c if c == "\n" else " " for c in text[i:j]))
        i = j
    return "".join(out)


SIGNATURE_END = re.compile(
    r"\)\s*(?:const|noexcept|override|final|mutable|->\s*[\w:<>,\s*&]+|\s)*$")
INITIALISER_LIST = re.compile(r"\)\s*:\s*[^;{}]*$")
SCOPE = re.compile(r"\b(?:namespace\b[\w:\s]*|extern\s*\"C\"\s*)$")
TYPE = re.compile(r"\b(?:struct|class|union|enum)\b[^;{}()]*$")


def long_functions(path):
    """(lines, name, first line) of each namespace-scope function body longer than the limit."""
    text = blank(open(path, encoding="utf-8").read())
    found, stack = [], []
    for m in re.finditer(r"[{}]", text):
        pos = m.start()
        if text[pos] == "{":
            before = text[max(0, pos - 600):pos].rstrip()
            kind, name = "block", ""
            if not any(k == "function" for k, _, _ in stack):
                if SCOPE.search(before) or TYPE.search(before):
                    kind = "scope"
                elif SIGNATURE_END.search(before) or INITIALISER_LIST.search(before):
                    kind = "function"
                    head = re.split(r"[;}]", before)[-1]
                    called = re.search(r"([~\w:]+)\s*\(", head)
                    name = called.group(1) if called else "?"
            stack.append((kind, text.count("\n", 0, pos) + 1, name))
        elif stack:
            kind, first, name = stack.pop()
            lines = text.count("\n", 0, pos) + 1 - first + 1
            if kind == "function" and lines > MAX_FUNCTION_LINES:
                found.append((lines, name, first))
    return found


def check(logic):
    problems = []
    files = {}  # path relative to Logic/ -> stage index (len(STAGES) for the top)
    for entry in sorted(os.listdir(logic)):
        full = os.path.join(logic, entry)
        if os.path.isdir(full):
            if entry in STAGES:
                for f in sorted(os.listdir(full)):
                    if f.endswith((".h", ".cxx")):
                        files[entry + "/" + f] = STAGES.index(entry)
            elif entry not in TOP_FOLDERS:
                problems.append("Logic/%s: a folder that is no stage" % entry)
        elif entry.endswith((".h", ".cxx")):
            if entry.startswith("vtk"):
                files[entry] = len(STAGES)
            else:
                problems.append("Logic/%s: a kernel outside the stage folders" % entry)
        elif entry not in TOP_FILES:
            problems.append("Logic/%s: unexpected file at the top" % entry)

    graph = {}
    for rel, stage in files.items():
        text = open(os.path.join(logic, rel), encoding="utf-8").read()
        targets = set()
        for inc in INCLUDE.findall(text):
            if inc == "vtkTopoReconLogicModule.h":
                continue  # generated export header
            if inc in files:
                target = inc
            else:
                if "/" not in inc and os.path.exists(os.path.join(logic, os.path.dirname(rel),
                                                                  inc)) and "/" in rel:
                    problems.append("Logic/%s: includes \"%s\" without its stage folder"
                                    % (rel, inc))
                continue
            if files[target] > stage:
                problems.append("Logic/%s (%s) includes %s, a later stage"
                                % (rel, (STAGES + ["top"])[stage], target))
            targets.add(target)
        graph[rel] = targets
        folder = rel.split("/")[0] if "/" in rel else ""
        if rel.endswith(".cxx") and folder not in LONG_FUNCTION_EXEMPT:
            for lines, name, first in long_functions(os.path.join(logic, rel)):
                problems.append("Logic/%s:%d: %s is %d lines (limit %d)"
                                % (rel, first, name, lines, MAX_FUNCTION_LINES))

    # Include cycles (depth-first search; only headers are ever included, so only they close one).
    state = {}

    def visit(node, path):
        state[node] = "open"
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == "open":
                cycle = path[path.index(nxt):] + [nxt]
                problems.append("include cycle: " + " -> ".join(cycle))
            elif nxt not in state:
                visit(nxt, path + [nxt])
        state[node] = "done"

    for node in sorted(graph):
        if node not in state:
            visit(node, [node])

    return files, problems


def self_test():
    import tempfile
    long_body = "".join("  x += %d;\n" % k for k in range(MAX_FUNCTION_LINES))
    tree = {
        "vtkFilter.h": '#include "surfacing/late.h"\n',
        "core/early.h": '#include "surfacing/late.h"\n#include "vtkFilter.h"\n',
        "surfacing/late.h": '#include "surfacing/loop.h"\n',
        "surfacing/loop.h": '#include "surfacing/late.h"\n',
        "surfacing/late.cxx": '#include "late.h"\nnamespace tcr\n{\nint long_pass(int x)\n{\n'
                              + long_body + '  return x; // "}" in a comment\n}\n'
                              'int short_pass(int x)\n{\n  return x;\n}\n}\n',
        "fixtures/shape.cxx": "int long_fixture(int x)\n{\n" + long_body + "  return x;\n}\n",
        "stray.cxx": "",
        "notastage/x.h": "",
    }
    expected = [
        "Logic/stray.cxx: a kernel outside the stage folders",
        "Logic/notastage: a folder that is no stage",
        "Logic/core/early.h (core) includes surfacing/late.h, a later stage",
        "Logic/core/early.h (core) includes vtkFilter.h, a later stage",
        'Logic/surfacing/late.cxx: includes "late.h" without its stage folder',
        "Logic/surfacing/late.cxx:5: long_pass is %d lines (limit %d)"
        % (MAX_FUNCTION_LINES + 3, MAX_FUNCTION_LINES),
        "include cycle: surfacing/late.h -> surfacing/loop.h -> surfacing/late.h",
    ]
    with tempfile.TemporaryDirectory() as root:
        for rel, text in tree.items():
            os.makedirs(os.path.dirname(os.path.join(root, rel)), exist_ok=True)
            with open(os.path.join(root, rel), "w", encoding="utf-8") as f:
                f.write(text)
        _, problems = check(root)
    missing = [e for e in expected if e not in problems]
    extra = [p for p in problems if p not in expected]
    for m in missing:
        print("not found:", m)
    for e in extra:
        print("found but not a breach:", e)
    print("self-test: %d breaches expected, %d found, %d missing, %d extra"
          % (len(expected), len(problems), len(missing), len(extra)))
    return 1 if missing or extra else 0


def main(argv):
    if argv == ["--self-test"]:
        return self_test()
    if len(argv) != 1:
        sys.exit(__doc__)
    files, problems = check(argv[0])
    for p in problems:
        print(p)
    print("%d files, %d problems" % (len(files), len(problems)))
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
