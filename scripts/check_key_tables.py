#!/usr/bin/env python3
"""Checks that the key tables of docs/ are those the program declares.

Each command's keys are declared once in the libraries; ``finwing keys NAME
--markdown`` prints their table. A table in docs/ sits between the lines

    <!-- keys: NAME -->
    <!-- /keys -->

and must be that output exactly. Every request the program declares must
have its table somewhere in docs/.

    scripts/check_key_tables.py FINWING [DOCS_DIR] [--update]

--update rewrites the tables in place instead of failing.
"""

import argparse
import json
import re
import subprocess
import sys
from pathlib import Path

BLOCK = re.compile(r"(<!-- keys: (\S+) -->\n)(.*?)(<!-- /keys -->)", re.S)


def declared(finwing):
    text = subprocess.run(
        [finwing, "keys", "--json"], check=True, capture_output=True, text=True
    ).stdout
    return list(json.loads(text))


def table(finwing, name):
    return subprocess.run(
        [finwing, "keys", name, "--markdown"], check=True, capture_output=True, text=True
    ).stdout


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("finwing")
    parser.add_argument(
        "docs", nargs="?", default=str(Path(__file__).resolve().parent.parent / "docs")
    )
    parser.add_argument("--update", action="store_true")
    args = parser.parse_args()
    names = declared(args.finwing)
    tables = {name: table(args.finwing, name) for name in names}
    documented, problems = set(), []
    for path in sorted(Path(args.docs).glob("*.md")):
        text = path.read_text(encoding="utf-8")

        def replace(match, path=path):
            name = match.group(2)
            documented.add(name)
            if name not in tables:
                problems.append(
                    f"{path}: a table of keys of '{name}', which the program does not declare"
                )
                return match.group(0)
            if match.group(3) != tables[name]:
                problems.append(
                    f"{path}: the table of '{name}' differs from `finwing keys {name} --markdown`"
                )
            return match.group(1) + tables[name] + match.group(4)

        updated = BLOCK.sub(replace, text)
        if args.update and updated != text:
            path.write_text(updated, encoding="utf-8")
    problems += [
        f"no table of the keys of '{n}' in {args.docs} (<!-- keys: {n} -->)"
        for n in names
        if n not in documented
    ]
    if args.update:
        problems = [p for p in problems if "differs" not in p]
    for problem in problems:
        print(problem, file=sys.stderr)
    print(f"key tables: {len(names)} requests, {len(problems)} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
