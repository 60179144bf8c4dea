"""Shared by the tests: the repository root, bit patterns of float arrays,
and the state in a checkpoint of the scene runner (the Rust API), whose
every f64 is written as the hex digits of its bits."""

from __future__ import annotations

import tomllib
from pathlib import Path
from typing import Any, Dict

import numpy as np

ROOT = Path(__file__).resolve().parents[2]


def bits(values: Any) -> np.ndarray:
    """The IEEE bits of float64 values, to compare bit for bit (NaN too)."""
    return np.atleast_1d(np.asarray(values, dtype=np.float64)).view(np.uint64)


def assert_bits(got: Any, want: Any, what: str) -> None:
    g, w = bits(got), bits(want)
    assert g.shape == w.shape, f"{what}: shapes {g.shape} and {w.shape}"
    differ = np.flatnonzero(g != w)
    assert differ.size == 0, (
        f"{what}: {differ.size} of {g.size} values differ, first at {differ[0]}: "
        f"{np.atleast_1d(got)[differ[0]]!r} vs {np.atleast_1d(want)[differ[0]]!r}"
    )


def hex_floats(values: Any) -> np.ndarray:
    """The f64 values of a checkpoint's hex strings (one or a list)."""
    words = [values] if isinstance(values, str) else values
    return np.array([int(w, 16) for w in words], dtype=np.uint64).view(np.float64)


def checkpoint_state(path: Path) -> Dict[str, Any]:
    """The ``[state]`` of a runner checkpoint, every f64 decoded from its bits."""
    with open(path, "rb") as f:
        c = tomllib.load(f)
    s, p = c["state"], c["state"]["previous"]
    return {
        "steps": s["steps"],
        "time": hex_floats(s["time"])[0],
        "x": hex_floats(s["x"]),
        "y": hex_floats(s["y"]),
        "theta": hex_floats(s["theta"]),
        "previous_dt": hex_floats(p["dt"])[0],
        "previous_vx": hex_floats(p["vx"]),
        "previous_vy": hex_floats(p["vy"]),
        "previous_omega": hex_floats(p["omega"]),
    }

