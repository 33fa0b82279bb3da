"""The keys of finwing's requests, declared once in the C++ libraries.

Each function that runs a command of the ``finwing`` program (``tunnel``,
...) takes that command's keys as keyword arguments. Their names, ranges,
units and defaults come from the library's declaration
(``request_keys(name)``, ``finwing keys NAME`` on the command line), the
values are checked there, and a bad value gets the program's own message.
A keyword left at ``None`` takes the declared default.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Mapping
from typing import Any, TypeVar

from ._library import _finwing
from ._values import text

F = TypeVar("F", bound=Callable[..., Any])


def request_keys(name: str) -> list[dict[str, Any]]:
    """The keys of a request (``"tunnel"``, ...): for each its ``name``,
    ``option`` (the command line's), ``kind``, ``unit``, ``range``,
    ``expected``, ``default`` and ``help``. Raises ValueError naming the
    known requests for another name."""
    keys: list[dict[str, Any]] = json.loads(_finwing.request_keys(name))
    return keys


def key_texts(request: str, values: Mapping[str, Any]) -> dict[str, str]:
    """The library's text of each value given (None: the default)."""
    return {key: text(key, value, request) for key, value in values.items() if value is not None}


def documented(request: str, *, skip: tuple[str, ...] = ()) -> Callable[[F], F]:
    """Appends the request's keys, as declared, to a function's docstring
    (but those in ``skip``, which the function takes otherwise)."""

    def decorate(function: F) -> F:
        keys = [k for k in request_keys(request) if k["name"] not in skip]
        lines = [f"    {k['name']}: {k['help']}; {k['expected']} ({_default(k)})" for k in keys]
        function.__doc__ = (
            (function.__doc__ or "")
            + "\n\nKeys (finwing keys "
            + request
            + "):\n"
            + "\n".join(lines)
            + "\n"
        )
        return function

    return decorate


def _default(key: Mapping[str, Any]) -> str:
    if key["required"]:
        return "required"
    return str(key["unset"] or key["default"] or "none")
