"""The bad-input catalogue's command lines through the Python package.

Each case of tests/bad_inputs/ whose command is one of those with a Python
function (``model fish``, ``model ornithopter``, ``run``, ``sweep``, ``tunnel``) is translated into
that function's call, option by option through the command's declared keys
(``finwing.request_keys``), and must fail with the program's own words: a
ValueError for a bad value, a RuntimeError for a failed simulation (exit
code 3) or an output that cannot be written, whose message holds every
``expect:`` text of the case. Cases whose options have no keyword in Python
(the program's ``--out`` of ``run``, the meshes of ``model fish``) and
cases refused by the command line's parser itself are left to the program.
"""

from __future__ import annotations

import os
import shlex
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

import finwing

CASES = Path(__file__).resolve().parent.parent / "bad_inputs"
sys.path.insert(0, str(CASES))
from run_catalogue import fill, read_case, read_commands  # noqa: E402

# command words -> (request, Python function, keys the function lacks)
FUNCTIONS: dict[tuple[str, ...], tuple[str, Callable[..., Any], set[str]]] = {
    ("model", "fish"): ("fish", finwing.fish, {"out", "meshes", "morphology"}),
    ("model", "ornithopter"): ("ornithopter", finwing.ornithopter, {"out"}),
    ("run",): ("run", finwing.run, {"out"}),
    ("sweep",): ("sweep", finwing.sweep, set()),
    ("tunnel",): ("tunnel", finwing.tunnel, set()),
}
PRESENTATION = {"--quiet", "--no-plots"}  # the program's own, not keys


def _translate(words: list[str]) -> tuple[Callable[..., Any], list[Any], dict[str, Any]] | None:
    """The Python call of a command line, or None where it has none."""
    found = [(c, entry) for c, entry in FUNCTIONS.items() if tuple(words[: len(c)]) == c]
    if not found:
        return None
    command, (request, function, lacks) = found[0]
    keys = finwing.request_keys(request)
    options = {k["option"]: k for k in keys}
    positional = [k for k in keys if not k["option"].startswith("-")]
    args: list[Any] = []
    kwargs: dict[str, Any] = {}
    lists: dict[str, dict[str, str]] = {"--gait": {}, "--set": {}}
    rest = words[len(command) :]
    i = 0
    while i < len(rest):
        word = rest[i]
        if word in PRESENTATION:
            i += 1
            continue
        if word in lists:
            i += 1
            while i < len(rest) and not rest[i].startswith("--"):
                key, sep, value = rest[i].partition("=")
                if not sep:
                    return None  # a malformed pair: the program's parser
                lists[word][key] = value
                i += 1
            continue
        if not word.startswith("-"):
            if not positional:
                return None
            args.append(word)
            positional.pop(0)
            i += 1
            continue
        key = options.get(word)
        if key is None or key["name"] in lacks:
            return None
        if key["kind"] == "flag":
            kwargs[key["name"]] = key["default"] != "true"
            i += 1
        else:
            kwargs[key["name"]] = rest[i + 1]
            i += 2
    if lists["--gait"]:
        kwargs["gait"] = lists["--gait"]
    if lists["--set"]:
        kwargs.update(lists["--set"])
    return function, args, kwargs


def _cases() -> list[Any]:
    commands = read_commands(CASES / "commands.txt")
    params = []
    for expect in sorted(CASES.glob("*/*.expect")):
        case = read_case(expect)
        if case["exit"] not in (1, 3):
            continue  # refused by the command line's parser
        input_path = expect.with_suffix("")
        lines = case["command"] or commands.get(expect.parent.name, [])
        for line in lines:
            values = {"input": str(input_path), "cases": str(CASES)}
            words = [fill(w, out="{out}", **values) for w in shlex.split(line)]
            if _translate(words) is not None:
                label = f"{expect.parent.name}/{expect.stem}: {' '.join(words[:2])}"
                params.append(pytest.param(words, case, values, id=label))
    return params


CASE_PARAMS = _cases()


def test_the_catalogue_reaches_python() -> None:
    assert len(CASE_PARAMS) >= 40


@pytest.mark.parametrize(("words", "case", "values"), CASE_PARAMS)
def test_python_refuses_with_the_programs_words(
    words: list[str], case: dict[str, Any], values: dict[str, str], tmp_path: Path
) -> None:
    out = str(tmp_path / "out")
    call = _translate([w.replace("{out}", out) for w in words])
    assert call is not None
    function, args, kwargs = call
    # Bad values are ValueErrors; a folder or file that cannot be written is
    # a RuntimeError (exit 1 as well); a failed simulation (exit 3) too.
    error = RuntimeError if case["exit"] == 3 else (ValueError, RuntimeError)
    cwd = os.getcwd()
    os.chdir(tmp_path)
    try:
        with pytest.raises(error) as raised:
            function(*args, **kwargs)
    finally:
        os.chdir(cwd)
    message = str(raised.value)
    for text in case["expect"]:
        assert fill(text, **values) in message
    assert not (tmp_path / "out").exists()
