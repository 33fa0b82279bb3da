#!/usr/bin/env python3
"""Runs every finwing subcommand over the bad-input catalogue.

The catalogue (this folder) holds one case per kind of bad input a user can
give. A case is a file NAME.expect in a folder KIND/, with the input itself
beside it as NAME when the bad input is a file. NAME.expect has lines

    why: what is wrong with the input (required, one line)
    exit: the expected exit code (default 1)
    expect: a text the error message must contain (repeatable)
    absent: a text the error message must not contain (repeatable), e.g. a
            misleading hint that once followed the right message
    command: a command line for this case alone (repeatable; replaces the
             command lines of its KIND from commands.txt)

commands.txt gives, for each KIND, the command lines that read an input of
that kind. In a command line {input} is the case's input file, {cases} this
folder and {out} an output path inside a fresh, empty working folder.

For every case and command line the run must: exit with the expected
non-zero code, not by a signal; print no sanitizer report; print an error
naming the input file (when the case has one), containing every `expect`
text and no `absent` text; and leave the working folder empty (no partial
output). Every subcommand that `finwing --help` lists must be run by at
least one case.
"""

import argparse
import concurrent.futures
import os
import re
import shlex
import subprocess
import sys
import tempfile
from pathlib import Path

SANITIZER_REPORTS = (
    "ERROR: AddressSanitizer",
    "ERROR: LeakSanitizer",
    "runtime error:",
    "UndefinedBehaviorSanitizer",
    "ThreadSanitizer",
)
TIMEOUT_S = 120


class CatalogueError(Exception):
    pass


def fill(text, **values):
    """Replaces {input}, {cases} and {out}; other braces stay as they are."""
    for key, value in values.items():
        text = text.replace("{" + key + "}", value)
    return text


def read_commands(path):
    commands = {}
    for number, line in enumerate(path.read_text().splitlines(), 1):
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        kind, sep, command = line.partition(":")
        if not sep or not command.strip():
            raise CatalogueError(f"{path}:{number}: expected 'KIND: command'")
        commands.setdefault(kind.strip(), []).append(command.strip())
    return commands


def read_case(path):
    case = {"why": None, "exit": 1, "expect": [], "absent": [], "command": []}
    for number, line in enumerate(path.read_text().splitlines(), 1):
        if not line.strip() or line.lstrip().startswith("#"):
            continue
        key, sep, value = line.partition(":")
        key, value = key.strip(), value.strip()
        if not sep or key not in case:
            raise CatalogueError(f"{path}:{number}: expected one of {', '.join(case)}: VALUE")
        if key == "exit":
            case["exit"] = int(value)
        elif key == "why":
            case["why"] = value
        else:
            case[key].append(value)
    if not case["why"]:
        raise CatalogueError(f"{path}: lacks a 'why:' line")
    if case["exit"] == 0:
        raise CatalogueError(f"{path}: a bad input must not exit 0")
    return case


def subcommands(finwing):
    """The subcommands `finwing --help` lists."""
    out = subprocess.run(
        [finwing, "--help"], capture_output=True, text=True, timeout=TIMEOUT_S
    ).stdout
    names, in_list = [], False
    for line in out.splitlines():
        if line.strip().upper().startswith("SUBCOMMANDS"):
            in_list = True
            continue
        if in_list:
            match = re.match(r"^\s+(\S+)\s", line + " ")
            if not match:
                break
            names.append(match.group(1))
    return names


def run_one(finwing, cases_dir, input_path, command, case):
    """Runs one command line of one case; returns a list of problems."""
    with tempfile.TemporaryDirectory(prefix="finwing-bad-input-") as work:
        words = [
            fill(
                w, input=str(input_path or ""), cases=str(cases_dir), out=os.path.join(work, "out")
            )
            for w in shlex.split(command)
        ]
        try:
            result = subprocess.run(
                [finwing] + words,
                cwd=work,
                capture_output=True,
                text=True,
                errors="replace",
                timeout=TIMEOUT_S,
                stdin=subprocess.DEVNULL,
            )
        except subprocess.TimeoutExpired:
            return [f"hung: no exit within {TIMEOUT_S} s"]
        left = sorted(os.listdir(work))
    problems = []
    err = result.stderr
    if result.returncode < 0:
        problems.append(f"killed by signal {-result.returncode}")
    elif result.returncode != case["exit"]:
        problems.append(f"exit {result.returncode}, expected {case['exit']}")
    for report in SANITIZER_REPORTS:
        if report in err:
            problems.append(f"sanitizer report '{report}'")
    if input_path and str(input_path) not in err:
        problems.append(f"the message does not name the file {input_path}")
    for text in case["expect"]:
        text = fill(text, input=str(input_path or ""), cases=str(cases_dir))
        if text not in err:
            problems.append(f"the message lacks '{text}'")
    for text in case["absent"]:
        text = fill(text, input=str(input_path or ""), cases=str(cases_dir))
        if text in err:
            problems.append(f"the message contains '{text}'")
    if left:
        problems.append(f"left output behind: {', '.join(left)}")
    if problems:
        problems.append("stderr was:\n    " + "\n    ".join(err.strip().splitlines()[-15:]))
    return problems


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--finwing", required=True, help="the finwing program")
    parser.add_argument(
        "--cases",
        default=Path(__file__).parent,
        type=Path,
        help="the catalogue folder (default: this one)",
    )
    parser.add_argument(
        "--jobs",
        default=os.cpu_count() or 1,
        type=int,
        help="runs at once (default: one per core); each has its own working folder",
    )
    parser.add_argument(
        "--only",
        nargs="+",
        metavar="SUBCOMMAND",
        help="run only the command lines of these "
        "subcommands (a quick loop; the full run checks "
        "that every subcommand is covered)",
    )
    args = parser.parse_args()
    cases_dir = args.cases.resolve()
    args.finwing = str(Path(args.finwing).resolve())
    commands = read_commands(cases_dir / "commands.txt")
    before = sorted(p for p in cases_dir.rglob("*"))

    failures = []
    used = set()
    jobs = []  # (label, why, arguments of run_one)
    expect_files = sorted(cases_dir.glob("*/*.expect"))
    for expect in expect_files:
        kind = expect.parent.name
        case = read_case(expect)
        input_path = expect.with_suffix("")
        if not input_path.exists():
            input_path = None
        lines = case["command"] or commands.get(kind, [])
        if not lines:
            raise CatalogueError(
                f"{expect}: no 'command:' line and no '{kind}:' line in commands.txt"
            )
        if input_path is None and not case["command"]:
            raise CatalogueError(
                f"{expect}: no input file {expect.stem} beside it and no 'command:' line"
            )
        for command in lines:
            if args.only and shlex.split(command)[0] not in args.only:
                continue
            used.add(shlex.split(command)[0])
            jobs.append(
                (
                    f"{expect.relative_to(cases_dir)} [{command}]",
                    case["why"],
                    (args.finwing, cases_dir, input_path, command, case),
                )
            )

    # The runs are independent processes in folders of their own; the
    # failures are reported in the catalogue's order.
    with concurrent.futures.ThreadPoolExecutor(max(1, args.jobs)) as pool:
        results = list(pool.map(lambda job: run_one(*job[2]), jobs))
    runs = len(jobs)
    passed = 0
    for (label, why, _), problems in zip(jobs, results):
        if problems:
            failures.append((label, why, problems))
        else:
            passed += 1

    known = subcommands(args.finwing)
    if not known:
        raise CatalogueError("`finwing --help` lists no subcommands")
    missing = [c for c in known if c not in used and not args.only]
    for name in missing:
        failures.append(
            (
                f"subcommand '{name}'",
                "no bad-input case runs it",
                ["add a case or a commands.txt line for it"],
            )
        )
    after = sorted(p for p in cases_dir.rglob("*"))
    if after != before:
        new = sorted(set(after) - set(before))
        failures.append(
            ("the catalogue folder", "a command wrote into it", [", ".join(str(p) for p in new)])
        )

    for label, why, problems in failures:
        print(f"FAIL {label}: {why}")
        for p in problems:
            print(f"  - {p}")
    print(
        f"bad inputs: {len(expect_files)} cases, {runs} runs over "
        f"{len(known) - len(missing)} of {len(known)} subcommands"
    )
    print(f"{passed} passed, {runs - passed} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except CatalogueError as e:
        print(f"run_catalogue: {e}", file=sys.stderr)
        sys.exit(2)
