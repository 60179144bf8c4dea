"""Builds the Rust parts of the package with cargo and puts them into it.

``pip install ./python`` (from the repository root) runs ``build_py`` below:
``cargo build --release -p janus-capi`` (``libjanus.so``) and ``cargo build
--release --example scene`` (the scene runner), then copies both into the
package, next to its Python files. ``CARGO_TARGET_DIR`` defaults to the
workspace's ``target/``, so a library the test command already built is
reused. Everything else is in ``pyproject.toml``.
"""

import os
import shutil
import subprocess
from pathlib import Path

from setuptools import Distribution, setup
from setuptools.command.build_py import build_py

ROOT = Path(__file__).resolve().parent.parent


class build_rust_py(build_py):
    """``build_py``, then cargo's two artefacts copied into ``janus/``."""

    def run(self) -> None:
        super().run()
        env = dict(os.environ)
        target = Path(env.setdefault("CARGO_TARGET_DIR", str(ROOT / "target")))
        for args in (["-p", "janus-capi"], ["--example", "scene"]):
            subprocess.run(["cargo", "build", "--release", *args], cwd=ROOT, env=env, check=True)
        package = Path(self.build_lib) / "janus"
        shutil.copy2(target / "release" / "libjanus.so", package / "libjanus.so")
        shutil.copy2(target / "release" / "examples" / "scene", package / "janus-scene")


class BinaryDistribution(Distribution):
    """A wheel for this platform: it holds a shared library and a program."""

    def has_ext_modules(self) -> bool:
        return True


setup(cmdclass={"build_py": build_rust_py}, distclass=BinaryDistribution)
