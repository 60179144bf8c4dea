"""The sweep workflow through Snakemake: a tiny sweep (2 rates x 2 seeds x
20 steps of 10 particles in shear), its aggregated table, a second
invocation that runs nothing, and an interrupted member that resumes from
its checkpoint to the uninterrupted run's series (but the wall time of a
step) and final checkpoint, bit for bit.

Needs `snakemake` (`.ci/run` installs it) and the runner
`target/release/examples/scene` (built by the workflow's `build` rule when
missing); the sweep and the Snakemake calls: tiny_sweep.py.
"""

import csv
import shutil
import subprocess

import pytest
from tiny_sweep import RUNNER, run_tiny_sweep, snakemake


def series_without_timing(run):
    """`series.csv` as text without its `step_seconds` column (wall time)."""
    with open(run / "series.csv", newline="") as f:
        return [{k: v for k, v in r.items() if k != "step_seconds"} for r in csv.DictReader(f)]


@pytest.fixture(scope="module")
def sweep(tmp_path_factory):
    work = tmp_path_factory.mktemp("sweep")
    log = run_tiny_sweep(work)
    return work, log


def test_the_tiny_sweep_aggregates_every_point_and_quantity(sweep):
    work, log = sweep
    with open(work / "report" / "tiny.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    got = [(r["point"], r["quantity"], r["n"]) for r in rows]
    quantities = ["F_per_particle_kBT_per_nm", "S2_local", "mu_asm", "F@2", "S2_local@2"]
    assert got == [(p, q, "2") for p in ("rate0.05", "rate0.1") for q in quantities]
    for r in rows:
        assert float(r["min"]) <= float(r["mean"]) <= float(r["max"]) and float(r["sem"]) > 0
    with open(work / "report" / "tiny_members.csv", newline="") as f:
        members = [(r["point"], r["seed"], r["rate"]) for r in csv.DictReader(f)]
    assert members == [("rate0.05", "1", "0.05"), ("rate0.05", "2", "0.05"), ("rate0.1", "1", "0.1"),
                       ("rate0.1", "2", "0.1")]
    for name in ("tiny.md", "tiny_table.md", "img/tiny.png", "img/tiny_series.png"):
        assert (work / "report" / name).stat().st_size > 0
    assert log.count("rule run:") == 4


def test_a_second_invocation_runs_nothing(sweep):
    work, _ = sweep
    stamps = {p: p.stat().st_mtime_ns for p in (work / "runs").rglob("summary.json")}
    assert len(stamps) == 4
    assert "Nothing to be done" in snakemake(work, "-n")
    snakemake(work)
    assert {p: p.stat().st_mtime_ns for p in stamps} == stamps


def test_an_interrupted_member_resumes_from_its_checkpoint(sweep):
    work, _ = sweep
    member = work / "runs" / "tiny" / "rate0.1" / "seed2"
    whole = series_without_timing(member), (member / "checkpoint.toml").read_bytes()
    scene = work / "runs" / "tiny" / "scenes" / "rate0.1_seed2.toml"
    # what an invocation interrupted in this member leaves: its folder with a
    # checkpoint at step 10 and no summary, and no report yet
    shutil.rmtree(member)
    subprocess.run([str(RUNNER), str(scene), "--out", str(member), "--steps", "10", "--quiet"], check=True)
    (member / "summary.json").unlink()
    shutil.rmtree(work / "report")
    log = snakemake(work)
    assert log.count("rule run:") == 1 and log.count("rule aggregate:") == 1
    runner_log = (work / "runs" / "logs" / "tiny" / "rate0.1_seed2.log").read_text()
    assert "--resume runs/tiny/rate0.1/seed2/checkpoint.toml" in runner_log
    assert (series_without_timing(member), (member / "checkpoint.toml").read_bytes()) == whole
