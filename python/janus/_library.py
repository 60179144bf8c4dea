"""Loading ``libjanus``: the copy ``pip install`` put into the package, or the
file named by the environment variable ``JANUS_LIB``.

The library is loaded once, its prototypes bound from ``_abi.PROTOTYPES``, and
its ABI version compared with the header's the bindings were generated from.
"""

from __future__ import annotations

import ctypes
import os
from pathlib import Path
from typing import Optional

from . import _abi

_PACKAGE = Path(__file__).resolve().parent

_lib: Optional[ctypes.CDLL] = None


def library_path() -> Path:
    """``$JANUS_LIB`` when set, else ``libjanus.so`` inside the package."""
    return Path(os.environ.get("JANUS_LIB") or _PACKAGE / "libjanus.so")


def lib() -> ctypes.CDLL:
    """The bound library, loaded on first use.

    Raises ``OSError`` when it cannot be loaded and ``ImportError`` when its
    ABI version is not the one ``_abi.py`` was generated for.
    """
    global _lib
    if _lib is None:
        try:
            loaded = _abi.bind(ctypes.CDLL(str(library_path())))
        except OSError as e:
            raise OSError(
                f"{e}: build and install the library with python3 -m pip install ./python "
                "from the janus checkout, or set JANUS_LIB to a libjanus.so"
            ) from e
        version = loaded.janus_abi_version()
        if version != _abi.JANUS_ABI_VERSION:
            raise ImportError(
                f"{library_path()} has ABI {version}, the bindings ABI "
                f"{_abi.JANUS_ABI_VERSION}: rebuild with pip install ./python"
            )
        _lib = loaded
    return _lib


def version() -> str:
    """The library's version, ``"major.minor.patch"``."""
    return lib().janus_version().decode()
