#!/usr/bin/env python3
"""Fails when an #include runs against finwing's layering.

Each folder of the source tree may include only the folders listed for it
below (docs/architecture.md draws the same layers). The most specific
folder prefix of a file decides. Tests (tests/, runner/*/test/) may include
anything but the command line (runner/cli/) and are included by nothing
else.

    scripts/check_layering.py [SOURCE_DIR]
"""

import re
import sys
from pathlib import Path

PLUGINS_PURE = ["plugins/config/", "plugins/gait/"]
# folder -> the folders its files may include (besides their own folder).
ALLOWED = {
    "plugins/config/": [],
    "plugins/gait/": ["plugins/config/"],
    "plugins/laws/": [],
    "plugins/": ["plugins/"],
    "models/": PLUGINS_PURE,
    "models/files/": ["models/", "plugins/", "assets/"],
    "assets/": [],
    "render/": ["plugins/", "assets/"],
    "runner/output/": ["plugins/", "assets/"],
    "runner/run/": ["runner/output/", "plugins/", "models/", "assets/"],
    "runner/analytic/": ["models/"] + PLUGINS_PURE,
    "runner/compare/": [
        "runner/sweep/",
        "runner/run/",
        "runner/analytic/",
        "runner/output/",
        "plugins/",
        "models/",
        "assets/",
    ],
    "runner/averaging/": ["runner/output/", "plugins/", "assets/"],
    "runner/sweep/": ["runner/run/", "runner/output/", "plugins/", "models/", "assets/"],
    "runner/optimize/": [
        "runner/sweep/",
        "runner/run/",
        "runner/output/",
        "plugins/",
        "models/",
        "assets/",
    ],
    "runner/tunnel/": [
        "runner/optimize/",
        "runner/sweep/",
        "runner/run/",
        "runner/output/",
        "plugins/",
        "models/",
        "assets/",
    ],
    "runner/attach/": ["plugins/", "assets/"],
    # Every request's keys: the domains' declarations, for the CLI and Python.
    "runner/requests/": [
        "runner/tunnel/",
        "runner/optimize/",
        "runner/compare/",
        "runner/sweep/",
        "runner/run/",
        "runner/attach/",
        "runner/averaging/",
        "runner/output/",
        "plugins/",
        "models/",
        "assets/",
        "render/",
    ],
    "runner/cli/": ["runner/", "render/", "plugins/", "models/", "assets/"],
}
PROJECT_ROOTS = ("plugins/", "models/", "assets/", "render/", "runner/", "tests/")
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def is_test(path):
    return path.startswith("tests/") or "/test/" in path


def layer_of(path):
    matches = [f for f in ALLOWED if path.startswith(f)]
    return max(matches, key=len) if matches else None


def problems_of(path, text):
    problems = []
    for include in INCLUDE.findall(text):
        if not include.startswith(PROJECT_ROOTS):
            continue  # a system or generated header
        if is_test(path):
            if include.startswith("runner/cli/"):
                problems.append(
                    f"{path}: a test includes {include} (the "
                    "command line is tested through the program)"
                )
            continue
        if is_test(include):
            problems.append(f"{path}: includes the test header {include}")
            continue
        layer = layer_of(path)
        if layer is None:
            problems.append(f"{path}: in no layer of scripts/check_layering.py")
            continue
        if include.startswith(layer):
            continue
        if not any(include.startswith(f) for f in ALLOWED[layer]):
            problems.append(
                f"{path}: includes {include}, but {layer} may "
                "include only " + (", ".join(ALLOWED[layer]) or "itself")
            )
    return problems


def cli_problems(root):
    """runner/cli/ holds main.cc, one cmd_<subcommand>.cc each, and its
    CMakeLists.txt: the command line and nothing else."""
    folder = root / "runner/cli"
    if not folder.is_dir():
        return []
    return [
        f"runner/cli/{p.name}: only main.cc and cmd_*.cc belong in the "
        "command line; put the code in a library of runner/"
        for p in sorted(folder.iterdir())
        if p.name not in ("main.cc", "CMakeLists.txt")
        and not (p.name.startswith("cmd_") and p.suffix == ".cc")
    ]


def main():
    root = Path(sys.argv[1] if len(sys.argv) > 1 else ".").resolve()
    problems = []
    files = 0
    for folder in PROJECT_ROOTS:
        for path in sorted((root / folder).rglob("*")):
            if path.suffix not in (".h", ".cc", ".in"):
                continue
            files += 1
            rel = path.relative_to(root).as_posix()
            if rel.startswith("tests/layering/"):
                continue  # the check's own test: includes against the layers
            problems += problems_of(rel, path.read_text(errors="replace"))
    problems += cli_problems(root)
    for p in problems:
        print(p)
    print(f"layering: {files} files, {len(problems)} findings against the layers")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
