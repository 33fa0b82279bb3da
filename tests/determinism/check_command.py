#!/usr/bin/env python3
"""Checks a long-running command's two promises: same bytes whatever the
thread count, and a run killed part-way then restarted ends with the same
bytes as an uninterrupted one (nothing lost, nothing duplicated).

    check_command.py threads [--threads-list 1,2,3] [--ignore F,...] -- COMMAND...
    check_command.py resume --kill-when FILE:LINES [--threads N] [--ignore F,...]
                     -- COMMAND...
    check_command.py resume --kill-when-files DIR:FILES ... -- COMMAND...
    check_command.py repeat [--ignore F,...] -- COMMAND...

In COMMAND (the program and its arguments) {out} is the output folder (a
fresh, empty one per run, made before the run) and {threads} the thread
count. `threads` runs it once per count of --threads-list (default 1,2,3)
and compares every file of the output folders. `resume` runs it once
uninterrupted; then again into a second folder, sends SIGKILL to its process
group once FILE (relative to the output folder) holds LINES lines, runs it
again into that folder to the end, and compares the two folders.
--kill-when-files kills instead once the folder DIR (relative to the output
folder) holds FILES entries, for a command that writes its work as whole
files into a folder it removes at the end. `repeat` runs it twice, for a
command without threads that must still give the same bytes every time. The
command must exit 0 on every full run; a run that finished before it could
be killed fails the check (make it longer or lower LINES). --ignore names
files (relative to the output folder) whose bytes may differ, such as
timings and provenance: every run must still write them, but their content
is not compared. --make-out is accepted for compatibility (the output
folder is always made before each run).
"""

import argparse
import os
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

TIMEOUT_S = 900
POLL_S = 0.01


def command_line(command, out, threads):
    return [w.replace("{out}", str(out)).replace("{threads}", str(threads)) for w in command]


def run_to_end(command, out, threads):
    out.mkdir(parents=True, exist_ok=True)
    cmd = command_line(command, out, threads)
    result = subprocess.run(
        cmd,
        capture_output=True,
        text=True,
        errors="replace",
        timeout=TIMEOUT_S,
        stdin=subprocess.DEVNULL,
    )
    if result.returncode != 0:
        raise CheckFailed(f"`{' '.join(cmd)}` exited {result.returncode}:\n{result.stderr[-3000:]}")


def snapshot(folder):
    """{relative path: bytes} of every file below folder."""
    files = {}
    for path in sorted(Path(folder).rglob("*")):
        if path.is_file():
            files[str(path.relative_to(folder))] = path.read_bytes()
    return files


def first_difference(a, b):
    for n, (x, y) in enumerate(zip(a.splitlines(), b.splitlines()), 1):
        if x != y:
            return f"line {n}: {x[:200]!r} vs {y[:200]!r}"
    return f"lengths {len(a)} vs {len(b)} bytes"


def compare(label_a, a, label_b, b, ignore=()):
    problems = []
    for name in sorted(set(a) | set(b)):
        if name not in a or name not in b:
            where = label_b if name not in b else label_a
            problems.append(f"{name}: missing from the {where} run")
        elif name not in ignore and a[name] != b[name]:
            problems.append(
                f"{name}: {label_a} and {label_b} differ at {first_difference(a[name], b[name])}"
            )
    if not a:
        problems.append(f"the {label_a} run wrote no files")
    if problems:
        raise CheckFailed("\n".join(problems))


class CheckFailed(Exception):
    pass


def count_lines(path):
    try:
        with open(path, "rb") as f:
            return f.read().count(b"\n")
    except OSError:
        return 0


def count_entries(path):
    try:
        return len(os.listdir(path))
    except OSError:
        return 0


def kill_part_way(command, out, threads, watch, lines, count=count_lines):
    out.mkdir(parents=True, exist_ok=True)
    cmd = command_line(command, out, threads)
    process = subprocess.Popen(
        cmd,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        stdin=subprocess.DEVNULL,
        start_new_session=True,
    )
    deadline = time.monotonic() + TIMEOUT_S
    while count(out / watch) < lines:
        if process.poll() is not None:
            err = process.stderr.read().decode(errors="replace")
            raise CheckFailed(
                f"`{' '.join(cmd)}` exited {process.returncode} before "
                f"{watch} held {lines} lines or entries, so it was never "
                f"killed part-way; lower the count or lengthen the run\n"
                f"{err[-2000:]}"
            )
        if time.monotonic() > deadline:
            os.killpg(process.pid, signal.SIGKILL)
            raise CheckFailed(f"{watch} did not reach {lines}")
        time.sleep(POLL_S)
    os.killpg(process.pid, signal.SIGKILL)
    process.wait()
    process.stderr.close()
    return count(out / watch)


def main():
    argv = sys.argv[1:]
    if "--" not in argv:
        print(__doc__)
        return 2
    split = argv.index("--")
    command = argv[split + 1 :]
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mode", choices=["threads", "resume", "repeat"])
    parser.add_argument("--threads-list", default="1,2,3")
    parser.add_argument("--threads", default="2", help="thread count of the resume runs")
    parser.add_argument("--kill-when", default=None, help="FILE:LINES, for resume")
    parser.add_argument(
        "--ignore",
        default="",
        help="FILE,...: files whose content is not compared "
        "(timings, provenance); they must still exist",
    )
    parser.add_argument("--kill-when-files", default=None, help="DIR:FILES, for resume")
    parser.add_argument(
        "--make-out", action="store_true", help="accepted; the output folder is always made"
    )
    opts = parser.parse_args(argv[:split])
    if not command:
        parser.error("no command after --")
    ignore = {f for f in opts.ignore.split(",") if f}

    with tempfile.TemporaryDirectory(prefix="finwing-determinism-") as tmp:
        tmp = Path(tmp)
        if opts.mode == "repeat":
            first, second = tmp / "first", tmp / "second"
            run_to_end(command, first, 1)
            run_to_end(command, second, 1)
            a = snapshot(first)
            compare("first", a, "second", snapshot(second), ignore)
            print(f"same bytes twice ({len(a) - len(ignore)} files compared)")
        elif opts.mode == "threads":
            counts = [int(c) for c in opts.threads_list.split(",")]
            outputs = {}
            for n in counts:
                out = tmp / f"threads{n}"
                if opts.make_out:
                    out.mkdir()
                run_to_end(command, out, n)
                outputs[n] = snapshot(out)
            for n in counts[1:]:
                compare(
                    f"{counts[0]}-thread", outputs[counts[0]], f"{n}-thread", outputs[n], ignore
                )
            print(
                f"same bytes with {opts.threads_list} threads "
                f"({len(outputs[counts[0]]) - len(ignore)} files compared, "
                f"{len(ignore)} ignored)"
            )
        else:
            trigger = opts.kill_when or opts.kill_when_files
            if not trigger or ":" not in trigger or (opts.kill_when and opts.kill_when_files):
                parser.error("resume needs --kill-when FILE:LINES or --kill-when-files DIR:FILES")
            watch, lines = trigger.rsplit(":", 1)
            count = count_lines if opts.kill_when else count_entries
            whole, resumed = tmp / "whole", tmp / "resumed"
            if opts.make_out:
                whole.mkdir()
                resumed.mkdir()
            run_to_end(command, whole, opts.threads)
            killed_at = kill_part_way(command, resumed, opts.threads, watch, int(lines), count)
            if opts.kill_when:
                total = count_lines(whole / watch)
                if killed_at >= total:
                    raise CheckFailed(
                        f"killed only after all {total} lines of {watch} were written"
                    )
                at = f"{killed_at} of {total} lines of {watch}"
            else:
                if snapshot(resumed) == snapshot(whole):
                    raise CheckFailed("killed only after the run had written all its output")
                at = f"{killed_at} entries in {watch}"
            run_to_end(command, resumed, opts.threads)
            compare(
                "uninterrupted", snapshot(whole), "killed-and-resumed", snapshot(resumed), ignore
            )
            print(f"killed with {at}; the resumed run gave the same bytes")
    return 0


if __name__ == "__main__":
    try:
        sys.exit(main())
    except CheckFailed as e:
        print(f"FAIL: {e}")
        sys.exit(1)
