"""The one conversion of the values users pass into what the library takes.

Every function of the package sends its arguments through here, so that
``float``, ``int``, ``bool``, NumPy scalars (``np.float64``, ``np.float32``,
``np.int64``, ``np.bool_``, ...) and 0-d arrays all give the same result as
the plain Python number, and anything else is refused with a message that
names the key and the type.
"""

from __future__ import annotations

import numbers
import operator
from collections.abc import Mapping
from typing import Any

import numpy as np

Plain = bool | int | float | str | list[Any]


def plain(key: str, value: Any, where: str, noun: str = "key") -> Plain:
    """The value as Python's own bool, int, float or str, or a list of them
    (a list, tuple or 1-d array); raises TypeError naming the key and the type
    for anything else."""
    if isinstance(value, np.ndarray):
        if value.ndim == 0:
            return plain(key, value[()], where, noun)
        if value.ndim == 1:
            return [_scalar(key, item, where, noun) for item in value.tolist()]
        raise TypeError(
            f"{where}: {noun} '{key}' is a {value.ndim}-d array; expected a number or a 1-d list"
        )
    if isinstance(value, (list, tuple)):
        return [_scalar(key, item, where, noun) for item in value]
    return _scalar(key, value, where, noun)


def _scalar(key: str, value: Any, where: str, noun: str) -> bool | int | float | str:
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, str):
        return value
    if isinstance(value, np.ndarray) and value.ndim == 0:
        return _scalar(key, value[()], where, noun)
    if isinstance(value, numbers.Integral):
        return operator.index(value)
    if isinstance(value, numbers.Real):
        return float(value)
    raise TypeError(
        f"{where}: {noun} '{key}' has a value of type {type(value).__name__}; "
        "expected a number, a bool, a string or a list of them"
    )


def text(key: str, value: Any, where: str, noun: str = "key") -> str:
    """The library's text of one value: the shortest text that reads back to
    the same double ('nan' and 'inf' for those, which the library refuses
    or takes as the key says, with the command line's words),
    'true'/'false', a string as it is, and comma-separated lists."""
    converted = plain(key, value, where, noun)
    items = converted if isinstance(converted, list) else [converted]
    return ",".join(_item_text(item) for item in items)


def _item_text(item: bool | int | float | str) -> str:
    if isinstance(item, bool):
        return "true" if item else "false"
    return repr(item) if isinstance(item, float) else str(item)


def key_values(values: Mapping[str, Any], where: str) -> list[str]:
    """``key=value`` tokens of a mapping, as the command line takes them."""
    return [f"{key}={text(key, value, where)}" for key, value in values.items()]


def number(key: str, value: Any, where: str) -> float:
    """A real number as a Python float (the library checks its range)."""
    converted = plain(key, value, where)
    if isinstance(converted, (bool, str, list)):
        raise TypeError(
            f"{where}: key '{key}' has a value of type {type(value).__name__}; expected a number"
        )
    return float(converted)


def optional_number(key: str, value: Any, where: str) -> float | None:
    """None, or a number as ``number`` converts it."""
    return None if value is None else number(key, value, where)


def integer(key: str, value: Any, where: str) -> int:
    """A whole number as a Python int (int and NumPy integer types)."""
    converted = plain(key, value, where)
    if not isinstance(converted, int) or isinstance(converted, bool):
        raise TypeError(
            f"{where}: key '{key}' has a value of type {type(value).__name__}; expected an integer"
        )
    return converted


def flag(key: str, value: Any, where: str) -> bool:
    """A switch: bool or np.bool_."""
    converted = plain(key, value, where)
    if not isinstance(converted, bool):
        kind = type(value).__name__
        raise TypeError(f"{where}: key '{key}' has a value of type {kind}; expected True or False")
    return converted


def tree(value: Any, path: str, where: str) -> Any:
    """A nested spec (dicts of values and lists) with every value plain;
    ``path`` names a value in messages (``spec.foils.cl``)."""
    if isinstance(value, Mapping):
        return {str(k): tree(v, f"{path}.{k}", where) for k, v in value.items()}
    if isinstance(value, (list, tuple)) or (isinstance(value, np.ndarray) and value.ndim > 0):
        return [tree(item, f"{path}[]", where) for item in value]
    return plain(path, value, where, noun="spec key")
