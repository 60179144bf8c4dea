"""The two Python examples run (shortened) and write what they promise."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import matplotlib.image
import numpy as np

from conftest import ROOT

EXAMPLES = ROOT / "examples" / "python"


def run(script: str, *args: str) -> str:
    done = subprocess.run([sys.executable, str(EXAMPLES / script), *args],
                          capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stdout + done.stderr
    return done.stdout


def picture(path: Path) -> np.ndarray:
    """A PNG decoded by Matplotlib's reader (Pillow), as an RGBA array."""
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", path
    return matplotlib.image.imread(path)


def test_relax_writes_the_snapshot_and_the_series(tmp_path: Path) -> None:
    out = tmp_path / "relax"
    log = run("relax.py", "--steps", "3", "--every", "1", "--out", str(out))
    assert "step    3" in log
    series = np.genfromtxt(out / "series.csv", delimiter=",", names=True)
    np.testing.assert_allclose(series["t_ns"], [0.0, 0.2, 0.4, 0.6], rtol=1e-15)
    # The free energy of the relaxation falls from its first step on.
    assert np.all(np.diff(series["F_kBT_per_nm"]) < 0)
    snapshot = picture(out / "snapshot.png")
    assert snapshot.shape[0] > 600 and snapshot.shape[1] > 600
    # Colour bars and the field: the picture is far from one colour.
    assert np.unique(snapshot.reshape(-1, snapshot.shape[-1]), axis=0).shape[0] > 1000
    for name in ["free_energy", "local_order"]:
        assert picture(out / f"{name}.png").shape[1] > 400
        assert (out / f"{name}.pdf").read_bytes()[:5] == b"%PDF-"


def test_host_loop_runs_its_own_loop_and_resumes_bit_for_bit(tmp_path: Path) -> None:
    out = tmp_path / "host"
    log = run("host_loop.py", "--steps", "50", "--out", str(out))
    assert "restored checkpoint continues bit for bit: True" in log
    series = np.genfromtxt(out / "series.csv", delimiter=",", names=True)
    assert series.shape == (50,)
    # The rate and the trap's focus recorded are the loop's at the start of
    # each step; the trap force is on (it pulls particle 0 by 20 pN/nm).
    start = series["t_ns"] - 0.05
    np.testing.assert_allclose(series["shear_rate_per_ns"],
                               0.05 * np.sin(2 * np.pi * start / 5), rtol=0, atol=1e-12)
    np.testing.assert_allclose(series["trap_x_nm"], -0.2 * start, rtol=0, atol=1e-12)
    assert np.abs(series["trap_fx_pN"][1:]).min() > 0
    assert picture(out / "host_loop.png").shape[1] > 400
