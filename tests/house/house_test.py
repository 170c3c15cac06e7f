#!/usr/bin/env python3
"""The house rules that code review would otherwise have to check by eye:

- the library's headers are included as a consumer of the installed package
  includes them, "rdopt/model/...", and each is either installed (listed in
  its folder's CMakeLists.txt) or marked "Internal to" in its first line;
- dependencies point one way: model <- problems <- solver <- cli, and inside
  solver/ the stages in pipeline order, support <- pareto <- types <-
  structure <- inner <- parallel <- search <- front <- run, and every folder of
  solver/ is one of them;
- no function in model/, problems/, solver/, cli/ or python/ over 80 lines,
  no C++ or Python source file anywhere over 500 lines;
- the library reads no environment variables (configuration flows from the
  command line through options structs) and derives no seed from std::hash
  (the standard leaves it to each library: fronts would differ between them).

  python3 tests/house/house_test.py ROOT
"""
import os
import re
import sys

ROOT = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "..", ".."))
LIBRARY = ["model", "problems", "solver"]
LAYERS = ["model", "problems", "solver", "cli"]  # python/ sits beside cli/
STAGES = ["support", "pareto", "types", "structure", "inner", "parallel", "search", "front", "run"]
MAX_FUNCTION_LINES = 80
MAX_FILE_LINES = 500
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def sources(folders, exts=(".cpp", ".hpp")):
    for folder in folders:
        for dirpath, _, files in os.walk(os.path.join(ROOT, folder)):
            for f in sorted(files):
                if f.endswith(exts):
                    yield os.path.join(dirpath, f)


def rel(path):
    return os.path.relpath(path, ROOT)


def strip_code(src):
    """Comments and string literals blanked (newlines kept)."""
    out, i, n = [], 0, len(src)
    while i < n:
        if src.startswith("//", i):
            j = src.find("\n", i)
            i = n if j < 0 else j
        elif src.startswith("/*", i):
            j = src.find("*/", i + 2)
            j = n if j < 0 else j + 2
            out.append("\n" * src.count("\n", i, j))
            i = j
        elif src.startswith('R"', i) and re.match(r'R"([^(\s]*)\(', src[i:]):
            delim = re.match(r'R"([^(\s]*)\(', src[i:]).group(1)
            j = src.find(")" + delim + '"', i)
            j = n if j < 0 else j + len(delim) + 2
            out.append('""' + "\n" * src.count("\n", i, j))
            i = j
        elif src[i] in "\"'":
            q, j = src[i], i + 1
            while j < n and src[j] != q:
                j += 2 if src[j] == "\\" else 1
            out.append('""')
            i = j + 1
        else:
            out.append(src[i])
            i += 1
    return "".join(out)


def functions(path):
    """(first line, lines) of every function body at namespace or class scope."""
    code = strip_code(open(path).read())
    stack, found, head_start, line = [], [], 0, 1
    for i, c in enumerate(code):
        if c == "\n":
            line += 1
        elif c == "{":
            head = " ".join(code[head_start:i].split())
            if "func" in (k for k, _ in stack):
                kind = "block"
            elif re.search(r"\bnamespace\b", head) or head.startswith("extern"):
                kind = "scope"
            elif re.match(r"^(template\s*<.*>\s*)?(class|struct|union|enum)\b", head) and "(" not in head:
                kind = "scope"
            elif "(" in head and not head.endswith("="):
                kind = "func"
            else:
                kind = "block"
            stack.append((kind, line))
            head_start = i + 1
        elif c == "}":
            if stack:
                kind, start = stack.pop()
                if kind == "func":
                    found.append((start, line - start + 1))
            head_start = i + 1
        elif c == ";":
            head_start = i + 1
    return found


def main():
    problems = []
    # Dependency direction.
    for path in sources(LAYERS + ["python"]):
        r = rel(path)
        top = r.split(os.sep)[0]
        if top == "python":
            top = "cli"
        for inc in INCLUDE.findall(open(path).read()):
            if inc.split("/")[0] in LIBRARY:
                problems.append(f"{r}: includes {inc} (as \"rdopt/{inc}\", the installed spelling)")
            if inc.startswith("rdopt/"):
                inc = inc[len("rdopt/"):]
            target = inc.split("/")[0]
            if top in LAYERS and target in LAYERS and LAYERS.index(target) > LAYERS.index(top):
                problems.append(f"{r}: includes {inc} (the layers are model <- problems <- solver <- cli)")
            if top == "solver" and target == "solver":
                mine, theirs = r.split(os.sep)[1], inc.split("/")[1]
                if mine in STAGES and theirs in STAGES and STAGES.index(theirs) > STAGES.index(mine):
                    problems.append(f"{r}: includes {inc} (solver's stages are {' <- '.join(STAGES)})")
    for entry in sorted(os.listdir(os.path.join(ROOT, "solver"))):
        if os.path.isdir(os.path.join(ROOT, "solver", entry)) and entry not in STAGES:
            problems.append(f"solver/{entry}/: not a stage (solver's stages are {' <- '.join(STAGES)})")
    # The installed headers.
    for folder in LIBRARY:
        cmake = open(os.path.join(ROOT, folder, "CMakeLists.txt")).read()
        listed = set()
        for m in re.finditer(r"rdopt_install_headers\(\s*" + folder + r"\b([^)]*)\)", cmake):
            listed |= set(m.group(1).split())
        for path in sources([folder], (".hpp",)):
            header = os.path.relpath(path, os.path.join(ROOT, folder))
            internal = open(path).readline().startswith("// Internal to")
            if internal == (header in listed):
                problems.append(f"{rel(path)}: " + ("marked internal but installed" if internal else
                                                    f"neither installed (rdopt_install_headers in {folder}/CMakeLists.txt) nor marked \"// Internal to\""))
    # Sizes.
    for path in sources(LIBRARY + ["cli", "python"]):
        for start, n in functions(path):
            if n > MAX_FUNCTION_LINES:
                problems.append(f"{rel(path)}:{start}: a function of {n} lines (at most {MAX_FUNCTION_LINES})")
    for path in sources(LAYERS + ["python", "bench", "tests", "scripts"], (".cpp", ".hpp", ".py")):
        n = sum(1 for _ in open(path))
        if n > MAX_FILE_LINES:
            problems.append(f"{rel(path)}: {n} lines (at most {MAX_FILE_LINES})")
    # Configuration and seeds.
    for path in sources(LIBRARY):
        code = strip_code(open(path).read())
        for what, pattern in [("reads the environment", r"\b(getenv|secure_getenv|environ)\b"),
                              ("derives a value from std::hash", r"\bstd::hash\b")]:
            for m in re.finditer(pattern, code):
                problems.append(f"{rel(path)}:{code.count(chr(10), 0, m.start()) + 1}: {what}")
    for p in problems:
        print(p)
    print(f"house rules: {len(problems)} problem{'' if len(problems) == 1 else 's'}")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
