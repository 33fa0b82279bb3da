#!/usr/bin/env python3
"""A small resumable, multi-threaded job in the shape of `finwing sweep`, to
test check_command.py itself: it must pass this job and catch each of its
deliberate bugs.

    resumable_writer.py --out DIR --threads N [--points K] [--bug BUG]

Computes K points on N threads and appends one line per point to
DIR/points.csv in point order, flushed and synced line by line. Restarted on
the same DIR it keeps the complete lines already there, drops a last line cut
short by a kill, and computes only the points that are missing.

Bugs: `completion-order` writes the lines in the order the threads finish
(differs with the thread count); `restart` ignores the lines already there
(duplicates them on resume).
"""

import argparse
import concurrent.futures
import math
import os
import time
from pathlib import Path


def point_value(i):
    # Uneven work, so that with several threads the points finish out of order.
    time.sleep(0.002 * ((7 * i) % 5))
    return sum(math.sin(i * k) / k for k in range(1, 500))


def kept_lines(path):
    """The complete lines of an earlier run; a cut-short last line goes."""
    if not path.exists():
        return []
    data = path.read_bytes()
    complete = data[: data.rfind(b"\n") + 1]
    if len(complete) != len(data):
        with open(path, "r+b") as f:
            f.truncate(len(complete))
    return complete.decode().splitlines()


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--out", required=True, type=Path)
    parser.add_argument("--threads", type=int, required=True)
    parser.add_argument("--points", type=int, default=80)
    parser.add_argument("--bug", choices=["completion-order", "restart"])
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    path = args.out / "points.csv"
    if args.bug == "restart":
        done = 0
    else:
        done = max(0, len(kept_lines(path)) - 1)  # less the header
    with open(path, "a") as f:
        if done == 0 and (args.bug == "restart" or f.tell() == 0):
            f.write("point,value\n")

        def write(i, value):
            f.write(f"{i},{value!r}\n")
            f.flush()
            os.fsync(f.fileno())

        with concurrent.futures.ThreadPoolExecutor(args.threads) as pool:
            jobs = {pool.submit(point_value, i): i for i in range(done, args.points)}
            if args.bug == "completion-order":
                for job in concurrent.futures.as_completed(jobs):
                    write(jobs[job], job.result())
            else:
                for job, i in jobs.items():
                    write(i, job.result())


if __name__ == "__main__":
    main()
