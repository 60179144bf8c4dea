"""Runs one member of an ensemble, resuming an interrupted run.

`run_member.py RUNNER SCENE OUT` runs `RUNNER SCENE --out OUT --quiet`
(the scene runner, docs/scenes.md). When `OUT/checkpoint.toml` exists and
holds this very scene text (the checkpoint stores the scene that wrote it),
the run continues from it with `--resume OUT/checkpoint.toml`, bit for bit
the run that was never interrupted; the runner keeps the series and the
trajectory up to the checkpoint. Any other folder content (another scene's
run, a checkpoint that cannot be read) is removed first, so that a fresh
run never mixes with an old one. The runner's exit status is this
program's (0 done, 1 the run failed after it began, 2 nothing ran).
"""

import shutil
import subprocess
import sys
import tomllib
from pathlib import Path


def resumable(out, scene_text):
    """Whether `out` holds a checkpoint of the scene `scene_text`."""
    try:
        with open(Path(out) / "checkpoint.toml", "rb") as f:
            return tomllib.load(f).get("scene") == scene_text
    except (OSError, tomllib.TOMLDecodeError):
        return False


def command(runner, scene, out):
    """The runner's command line for this member; clears `out` unless the
    run resumes."""
    args = [str(runner), str(scene), "--out", str(out), "--quiet"]
    if resumable(out, Path(scene).read_text()):
        return args + ["--resume", str(Path(out) / "checkpoint.toml")]
    shutil.rmtree(out, ignore_errors=True)
    return args


def main(argv):
    if len(argv) != 3:
        sys.exit("usage: run_member.py RUNNER SCENE OUT")
    args = command(*argv)
    print("+ " + " ".join(args), file=sys.stderr, flush=True)
    sys.exit(subprocess.run(args).returncode)


if __name__ == "__main__":
    main(sys.argv[1:])
