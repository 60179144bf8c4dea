"""The tiny sweep the workflow tests run (2 rates x 2 seeds x 20 steps of
10 particles in shear) and Snakemake run on it: test_workflow.py with the
local executor, test_workflow_slurm.py through Slurm as well.

Snakemake runs in the sweep's own folder (`--directory`), so the
repository gets no `.snakemake/` and no output.
"""

import subprocess
import textwrap
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
RUNNER = ROOT / "target" / "release" / "examples" / "scene"


def snakemake(work, *args, timeout=None):
    """Snakemake on the sweep of `work` (its config.yaml) with `args`; its
    messages, after asserting it succeeded within `timeout` seconds."""
    cmd = ["snakemake", "-s", str(ROOT / "workflow" / "Snakefile"), "--directory", str(work),
           "--configfile", str(work / "config.yaml"), "--cores", "1", *args]
    done = subprocess.run(cmd, capture_output=True, text=True, cwd=ROOT, timeout=timeout)
    assert done.returncode == 0, done.stdout + done.stderr
    return done.stdout + done.stderr


def run_tiny_sweep(work, *args, timeout=None):
    """Writes the tiny sweep's config.yaml into `work` (an existing folder)
    and runs it: `snakemake(work, *args, timeout=timeout)`."""
    (work / "config.yaml").write_text(textwrap.dedent(f"""\
        runner: {RUNNER}
        runs: runs
        report: report
        ensembles:
          tiny:
            template: {ROOT / "workflow" / "templates" / "shear_box.toml"}
            fixed: {{count: 10, steps: 20}}
            vary: {{rate: [0.05, 0.1]}}
            seeds: [1, 2]
            quantities: [F_per_particle_kBT_per_nm, S2_local, mu_asm]
            series: [F, S2_local]
            times: [2]
            paper: {{F_per_particle_kBT_per_nm: 1.7}}
        """))
    return snakemake(work, *args, timeout=timeout)
