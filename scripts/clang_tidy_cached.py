#!/usr/bin/env python3
"""clang-tidy over the project's translation units, skipping the clean ones.

    scripts/clang_tidy_cached.py BUILD_DIR SOURCE_ROOT FILE_REGEX
        [--checks C] [--jobs N] [--cache DIR] [--no-cache]

Runs clang-tidy-14 (with the checked-in .clang-tidy, plus --checks) on every
file of BUILD_DIR/compile_commands.json that matches FILE_REGEX, N at a
time, and exits 1 if any reports a finding. A translation unit that came out
clean is remembered by a key: the SHA-256 of clang-tidy's version, the
.clang-tidy file, --checks, the compile command and the unit preprocessed
with its comments (so a changed NOLINT changes the key too), with
SOURCE_ROOT replaced so that clones in other folders share keys. The next run
skips a unit whose key is remembered: the same input to clang-tidy gives the
same clean result. Findings are never remembered. Keys are empty files in
DIR (default ${XDG_CACHE_HOME:-~/.cache}/finwing/clang-tidy), which can be
deleted at any time. This is what ctcache does for clang-tidy; checking all
160 units costs about 26 min of CPU on this project, the keys under 1.
"""

import argparse
import concurrent.futures
import hashlib
import json
import os
import re
import shlex
import subprocess
import sys

TIDY = "clang-tidy-14"


def drop_output(args):
    """The compile arguments without -o FILE and -c (to preprocess them)."""
    out, skip = [], False
    for a in args:
        if skip:
            skip = False
        elif a == "-o":
            skip = True
        elif a != "-c":
            out.append(a)
    return out


def unit_key(entry, root, salt):
    args = entry.get("arguments") or shlex.split(entry["command"])
    args = drop_output(args)
    pre = subprocess.run(
        args + ["-E", "-C"], cwd=entry["directory"], capture_output=True, check=False
    )
    if pre.returncode != 0:
        return None  # clang-tidy will report the error itself
    h = hashlib.sha256(salt)
    h.update("\0".join(args).replace(root, "@ROOT@").encode())
    h.update(pre.stdout.replace(root.encode(), b"@ROOT@"))
    return h.hexdigest()


def check_unit(entry, args, salt, root):
    path = entry["file"]
    key = None if args.no_cache else unit_key(entry, root, salt)
    if key and os.path.exists(os.path.join(args.cache, key)):
        return path, True, "", True
    cmd = [TIDY, "-p", args.build, "--quiet"]
    if args.checks:
        cmd.append("--checks=" + args.checks)
    run = subprocess.run(cmd + [path], capture_output=True, text=True, check=False)
    text = run.stdout + run.stderr
    clean = run.returncode == 0 and not re.search(r"(warning|error):", text)
    if clean and key:
        open(os.path.join(args.cache, key), "w").close()
    return path, clean, text, False


def main():
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("build")
    p.add_argument("root")
    p.add_argument("regex")
    p.add_argument("--checks", default="")
    p.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    cache_home = os.environ.get("XDG_CACHE_HOME", os.path.expanduser("~/.cache"))
    p.add_argument("--cache", default=os.path.join(cache_home, "finwing", "clang-tidy"))
    p.add_argument("--no-cache", action="store_true")
    args = p.parse_args()
    root = os.path.realpath(args.root)
    os.makedirs(args.cache, exist_ok=True)

    with open(os.path.join(args.build, "compile_commands.json")) as f:
        entries = [e for e in json.load(f) if re.search(args.regex, e["file"])]
    version = subprocess.run([TIDY, "--version"], capture_output=True, check=True).stdout
    with open(os.path.join(root, ".clang-tidy"), "rb") as f:
        salt = version + f.read() + args.checks.encode()

    failed, skipped = 0, 0
    with concurrent.futures.ThreadPoolExecutor(max(1, args.jobs)) as pool:
        jobs = [pool.submit(check_unit, e, args, salt, root) for e in entries]
        for job in concurrent.futures.as_completed(jobs):
            path, clean, text, cached = job.result()
            skipped += cached
            if not clean:
                failed += 1
                print(f"clang-tidy: {os.path.relpath(path, root)}:\n{text}")
    print(
        f"clang-tidy: {len(entries)} units, {len(entries) - skipped} "
        f"checked, {skipped} unchanged since a clean check, {failed} with "
        f"findings"
    )
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
