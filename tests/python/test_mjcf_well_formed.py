"""Every MJCF that finwing ships or writes is well-formed XML.

Python's expat parser is strict: it refuses, among others, a "--" inside a
comment, which some lenient MJCF readers let through.
"""

from __future__ import annotations

import os
import pathlib
import subprocess
import xml.etree.ElementTree as ElementTree

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
FINWING = os.environ.get("FINWING", str(ROOT / "build" / "bin" / "finwing"))
SHIPPED = sorted(ROOT.glob("models/*.xml")) + sorted(ROOT.glob("tests/bad_inputs/good/*.xml"))


@pytest.mark.parametrize("path", SHIPPED, ids=lambda p: p.name)
def test_shipped_model_is_well_formed(path: pathlib.Path) -> None:
    ElementTree.parse(path)


@pytest.mark.parametrize(
    "command",
    [
        ["model", "fish", "--preset", "text"],
        ["model", "fish", "--preset", "appendix"],
        ["model", "ornithopter"],
    ],
    ids=["fish_text", "fish_appendix", "ornithopter"],
)
def test_generated_model_is_well_formed(command: list[str], tmp_path: pathlib.Path) -> None:
    out = tmp_path / "model.xml"
    subprocess.run([FINWING, *command, "--out", str(out)], check=True)
    root = ElementTree.parse(out).getroot()
    assert root.tag == "mujoco"
    assert root.find("extension") is not None
