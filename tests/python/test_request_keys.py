"""The Python functions take the keys the program declares, no more, no less."""

from __future__ import annotations

import inspect
from collections.abc import Callable
from typing import Any

import pytest

import finwing

# function -> (request, keys it takes otherwise or not at all, its own keywords)
SURFACES: list[tuple[Callable[..., Any], str, set[str], set[str]]] = [
    (finwing.fish, "fish", {"out", "meshes", "morphology"}, {"gait", "morphology"}),
    (finwing.run, "run", {"out"}, {"gait", "base_dir", "progress"}),
    (finwing.sweep, "sweep", set(), {"progress", "as_frame"}),
    (finwing.tunnel, "tunnel", set(), {"progress"}),
]


@pytest.mark.parametrize(
    ("function", "request_name", "lacks", "own"),
    SURFACES,
    ids=lambda v: getattr(v, "__name__", None),
)
def test_keywords_are_the_declared_keys(
    function: Callable[..., Any], request_name: str, lacks: set[str], own: set[str]
) -> None:
    declared = {k["name"] for k in finwing.request_keys(request_name)}
    parameters = set(inspect.signature(function).parameters) - own
    assert parameters == declared - lacks


@pytest.mark.parametrize(
    ("function", "request_name", "lacks", "own"),
    SURFACES,
    ids=lambda v: getattr(v, "__name__", None),
)
def test_docstrings_carry_the_declared_keys(
    function: Callable[..., Any], request_name: str, lacks: set[str], own: set[str]
) -> None:
    for key in finwing.request_keys(request_name):
        if key["name"] not in lacks and key["option"].startswith("-"):
            assert f"    {key['name']}: {key['help']}" in (function.__doc__ or "")


def test_an_unknown_request_names_the_known_ones() -> None:
    with pytest.raises(
        ValueError, match="no request 'nope' \\(known: fish, ornithopter, run, sweep, tunnel\\)"
    ):
        finwing.request_keys("nope")


def test_keys_describe_themselves() -> None:
    periods = {k["name"]: k for k in finwing.request_keys("tunnel")}["periods"]
    assert periods["option"] == "--periods"
    assert periods["kind"] == "whole"
    assert periods["range"] == [1, 1000]
    assert periods["default"] == "3"


def test_the_ornithopters_keywords_are_its_declared_keys() -> None:
    declared = [k["name"] for k in finwing.request_keys("ornithopter")]
    assert finwing.ornithopter_options() == [k for k in declared if k != "out"]
    with pytest.raises(ValueError, match="ornithopter: key 'out': unknown key"):
        finwing.ornithopter(out="x.xml")
