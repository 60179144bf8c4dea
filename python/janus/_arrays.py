"""NumPy arrays at the C boundary: C-contiguous float64 vectors, passed by
pointer. An input that already is one is passed as it is (no copy); any
other array-like is converted once. Outputs are arrays this package
allocates, or the caller's (``out=``), which must be writable C-contiguous
float64 vectors of the right length and are filled in place.
"""

from __future__ import annotations

import ctypes
from typing import Any, Optional, Tuple

import numpy as np

from .errors import InvalidParameterError, LengthMismatchError

DoublePointer = ctypes.POINTER(ctypes.c_double)


def vector(name: str, values: Any, n: Optional[int] = None) -> np.ndarray:
    """``values`` as a 1-D C-contiguous float64 array (itself when it is
    one), of length ``n`` when given; errors name ``name``."""
    try:
        a = np.ascontiguousarray(values, dtype=np.float64)
    except (TypeError, ValueError) as e:
        raise InvalidParameterError(f"{name} is not an array of numbers ({e})") from None
    if a.ndim != 1:
        raise InvalidParameterError(f"{name} must be 1-dimensional, has shape {a.shape}")
    if n is not None and a.shape[0] != n:
        raise LengthMismatchError(f"{name} has {a.shape[0]} values, expected {n}")
    return a


def per_particle(name: str, values: Any, n: int) -> np.ndarray:
    """``vector(name, values, n)``, a scalar standing for ``n`` equal values."""
    if np.ndim(values) == 0:
        return vector(name, np.full(n, values, dtype=np.float64), n)
    return vector(name, values, n)


def targets(tx: Any, ty: Any) -> Tuple[np.ndarray, np.ndarray, Tuple[int, ...]]:
    """Target points of a field: coordinates of one shape (a vector, a
    ``meshgrid``...), as two flat float64 arrays (views where they already
    are C-contiguous float64) and that shape."""
    arrays = []
    for name, values in (("tx", tx), ("ty", ty)):
        try:
            arrays.append(np.ascontiguousarray(values, dtype=np.float64))
        except (TypeError, ValueError) as e:
            raise InvalidParameterError(f"{name} is not an array of numbers ({e})") from None
    if arrays[0].shape != arrays[1].shape:
        raise LengthMismatchError(
            f"tx has shape {arrays[0].shape}, ty has shape {arrays[1].shape}"
        )
    return arrays[0].reshape(-1), arrays[1].reshape(-1), arrays[0].shape


def output(name: str, out: Optional[np.ndarray], shape: Tuple[int, ...]) -> np.ndarray:
    """A new float64 array of ``shape``, or ``out`` after checking it can
    receive the values in place."""
    if out is None:
        return np.empty(shape, dtype=np.float64)
    if not isinstance(out, np.ndarray):
        raise InvalidParameterError(f"{name} must be a numpy.ndarray, is {type(out).__name__}")
    if out.dtype != np.float64 or not out.flags.c_contiguous:
        raise InvalidParameterError(
            f"{name} must be a C-contiguous float64 array, is {out.dtype}"
            f"{'' if out.flags.c_contiguous else ', not contiguous'}"
        )
    if not out.flags.writeable:
        raise InvalidParameterError(f"{name} is read-only")
    if out.shape != shape:
        raise LengthMismatchError(f"{name} has shape {out.shape}, expected {shape}")
    return out


def pointer(a: np.ndarray) -> Any:
    """The address of a float64 array's first value, for a ``double *``."""
    return a.ctypes.data_as(DoublePointer)
