"""SIGINT and SIGTERM during finwing.run and finwing.compare: the call stops
after the step in hand and hands the signal on to Python's own handler, so
Ctrl-C raises KeyboardInterrupt with finwing's message."""

from __future__ import annotations

import subprocess
import sys
import textwrap
import time

import pytest

SCRIPT = """
import os, signal, threading, time
import finwing
{setup}
threading.Timer(1.0, os.kill, (os.getpid(), signal.{signal})).start()
sent = time.monotonic() + 1.0
try:
    {call}
except {caught} as error:
    print("caught", type(error).__name__, f"{{time.monotonic() - sent:.3f}}", error, flush=True)
"""


def run_script(call: str, signal: str, caught: str, setup: str = "") -> tuple[str, float]:
    script = SCRIPT.format(call=call, signal=signal, caught=caught, setup=setup)
    started = time.monotonic()
    done = subprocess.run(
        [sys.executable, "-c", textwrap.dedent(script)], capture_output=True, text=True, timeout=60
    )
    assert done.returncode == 0, done.stderr
    return done.stdout, time.monotonic() - started


@pytest.mark.parametrize(
    ("call", "message"),
    [
        ('finwing.run("tuna", duration=1000)', "tuna.xml: SIGINT at t = "),
        ('finwing.compare("text", duration=1000)', ": SIGINT at t = "),
    ],
    ids=["run", "compare"],
)
def test_ctrl_c_raises_keyboard_interrupt_promptly(call: str, message: str) -> None:
    out, _ = run_script(call, "SIGINT", "KeyboardInterrupt")
    words = out.split(maxsplit=3)
    assert words[:2] == ["caught", "KeyboardInterrupt"], out
    assert float(words[2]) < 3.0, out  # seconds from the signal to the exception
    assert message in words[3] and "s of 1000 s" in words[3], out


def test_sigterm_goes_to_pythons_handler() -> None:
    setup = (
        "def on_term(number, frame):\n"
        "    raise SystemExit('terminated')\n"
        "signal.signal(signal.SIGTERM, on_term)"
    )
    out, _ = run_script('finwing.run("tuna", duration=1000)', "SIGTERM", "SystemExit", setup)
    words = out.split(maxsplit=3)
    assert words[:2] == ["caught", "SystemExit"] and float(words[2]) < 3.0, out
    assert words[3].strip() == "terminated", out
