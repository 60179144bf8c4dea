"""Running a scene file (``docs/scenes.md``) with the scene runner, the
program ``pip install`` built (``cargo run --release --example scene``) and
put into the package (or ``$JANUS_SCENE``), as a subprocess; its time
series and summary are read back into NumPy arrays and a dict.
"""

from __future__ import annotations

import csv
import dataclasses
import json
import os
import subprocess
from pathlib import Path
from typing import Any, Dict, List, Optional, Union

import numpy as np

from .errors import SceneError

PathLike = Union[str, "os.PathLike[str]"]


def runner_path() -> Path:
    """``$JANUS_SCENE`` when set, else the runner inside the package."""
    default = Path(__file__).resolve().parent / "janus-scene"
    return Path(os.environ.get("JANUS_SCENE") or default)


@dataclasses.dataclass
class SceneRun:
    """What a scene run wrote: its folder ``out``, the time series
    (``series.csv``: one float64 array per column, NaN where a cell is
    empty), the summary (``summary.json``) and the runner's messages."""

    out: Path
    series: Dict[str, np.ndarray]
    summary: Dict[str, Any]
    log: str


def read_series(path: PathLike) -> Dict[str, np.ndarray]:
    """A ``series.csv`` as one float64 array per column (empty cells NaN).
    Numbers are read back exactly: the runner prints each ``f64`` in the
    shortest form that round-trips."""
    with open(path, newline="") as f:
        rows: List[List[str]] = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {
        name: np.array([float(r[k]) if r[k] else np.nan for r in body], dtype=np.float64)
        for k, name in enumerate(header)
    }


def read_particles(path: PathLike) -> Dict[str, np.ndarray]:
    """A runner ``particles/step_NNNNNNN.csv`` (columns ``i, x, y, theta, b,
    radius, vx, vy, omega, fx, fy, torque``) as one float64 array per
    column, read back exactly like ``read_series``."""
    return read_series(path)


def run_scene(
    scene: Optional[PathLike] = None,
    *,
    out: PathLike,
    steps: Optional[int] = None,
    resume: Optional[PathLike] = None,
    quiet: bool = True,
) -> SceneRun:
    """Runs ``scene`` (a scene TOML file; ``None``: the embedded default, 60
    particles relaxing for 300 steps) into the folder ``out``, up to step
    ``steps`` if given, continuing from the checkpoint ``resume`` if given.

    Relative paths inside the scene (a ``checkpoint`` particle source) are
    relative to the working directory, as for the runner. Raises
    ``SceneError`` with the runner's message when it exits non-zero (2:
    nothing ran, e.g. a wrong key, named with its section; 1: the run
    failed after it began).
    """
    command = [str(runner_path())]
    if scene is not None:
        command.append(os.fspath(scene))
    command += ["--out", os.fspath(out)]
    if steps is not None:
        command += ["--steps", str(int(steps))]
    if resume is not None:
        command += ["--resume", os.fspath(resume)]
    if quiet:
        command.append("--quiet")
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        raise SceneError(done.stderr.strip() or done.stdout.strip(), done.returncode)
    folder = Path(out)
    summary = json.loads((folder / "summary.json").read_text())
    return SceneRun(folder, read_series(folder / "series.csv"), summary, done.stdout + done.stderr)
