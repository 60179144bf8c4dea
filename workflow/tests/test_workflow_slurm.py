"""The tiny sweep (tiny_sweep.py) through Snakemake's Slurm executor
(snakemake-executor-plugin-slurm, with the repository's profile
workflow/profiles/slurm) on a one-node Slurm cluster that
workflow/slurm/one_node.sh starts on this machine: every member is a Slurm
job, and the members' summary.json and the aggregated table are, byte for
byte, those of the same sweep with the local executor (the runs are
deterministic).

What the profile is given beyond its own settings: the cluster's partition
(`one_node`) for the members, and job states from `squeue` (the cluster
keeps no accounting, so `sacct`, the plugin's default, knows no job), first
asked 2 s after a submission rather than 40 s.

Needs Slurm and munge (`apt-get install slurmctld slurmd slurm-client
munge`), the plugin and root, to start the daemons: it skips without them,
saying which is missing (but fails under CI=true, where .ci/run installs
them). The daemons it started it stops at the end, the others it leaves
running; a Snakemake run that has not finished in SWEEP_TIMEOUT seconds
fails, and stopping slurmctld cancels its jobs.
"""

import importlib.util
import os
import shutil
import subprocess

import pytest
from tiny_sweep import ROOT, run_tiny_sweep

SCRIPT = ROOT / "workflow" / "slurm" / "one_node.sh"
TOOLS = ("munged", "munge", "unmunge", "mungekey", "slurmctld", "slurmd", "scontrol", "sinfo", "squeue",
         "srun", "sbatch", "scancel")
SWEEP_TIMEOUT = 240
# one_node.sh gives up on each wait after 60 s: start, restarting two
# daemons after a change of its configuration, waits up to six times (360 s
# and its 10 s probes), stop for the jobs and three daemons
SCRIPT_TIMEOUT = 420


def missing():
    """What this test needs and this machine lacks (an empty list when
    nothing)."""
    lack = [t for t in TOOLS if shutil.which(t) is None]
    if importlib.util.find_spec("snakemake_executor_plugin_slurm") is None:
        lack.append("snakemake-executor-plugin-slurm (pip)")
    if os.geteuid() != 0:
        lack.append("root (to start munged, slurmctld and slurmd)")
    return lack


def one_node(*args):
    return subprocess.run(["bash", str(SCRIPT), *args], capture_output=True, text=True,
                          timeout=SCRIPT_TIMEOUT)


@pytest.fixture(scope="module")
def cluster():
    lack = missing()
    if lack:
        message = ("no one-node Slurm here, it lacks: " + ", ".join(lack)
                   + " (apt-get install slurmctld slurmd slurm-client munge;"
                   + " pip install snakemake-executor-plugin-slurm)")
        if os.environ.get("CI") == "true":
            pytest.fail(message + " (.ci/run installs them)")
        pytest.skip(message)
    started = []
    try:
        try:
            done = one_node("start")
        except subprocess.TimeoutExpired as e:
            # stop what it had started before the time ran out
            out = e.stdout.decode() if isinstance(e.stdout, bytes) else (e.stdout or "")
            started = out.split()
            raise
        started = done.stdout.split()
        assert done.returncode == 0, done.stderr
        yield
    finally:
        if started:
            done = one_node("stop", *started)
            assert done.returncode == 0, done.stderr


def test_the_tiny_sweep_through_slurm_gives_the_local_summaries(cluster, tmp_path):
    local, slurm = tmp_path / "local", tmp_path / "slurm"
    local.mkdir()
    slurm.mkdir()
    run_tiny_sweep(local)
    log = run_tiny_sweep(slurm, "--profile", str(ROOT / "workflow" / "profiles" / "slurm"),
                         "--set-resources", "run:slurm_partition=one_node", "--slurm-status-command", "squeue",
                         "--slurm-init-seconds-before-status-checks", "2", timeout=SWEEP_TIMEOUT)
    assert log.count("rule run:") == 4 and log.count("has been submitted with SLURM jobid") == 4
    outputs = sorted(p.relative_to(local) for p in (local / "runs").rglob("summary.json"))
    assert len(outputs) == 4
    for name in [*outputs, "report/tiny.csv", "report/tiny_members.csv"]:
        assert (slurm / name).read_bytes() == (local / name).read_bytes(), name
