"""A background flow written in Python: ``u_inf(x, y) = f(x, y)``, called by
the library (``JANUS_FLOW_CALLBACK``) at every point where it samples the
flow, from the handle's worker thread.

An exception raised by ``f``, or a value that is not two finite numbers,
must not cross the C boundary: the wrapper records it and returns zero
velocity for the rest of the call, and ``Simulation`` then restores the
state it had before the call and raises it.
"""

from __future__ import annotations

import math
from typing import Any, Callable, Optional, Tuple

from . import _abi
from .errors import NonFiniteError

VelocityField = Callable[[float, float], Tuple[float, float]]
"""``f(x, y) -> (u, v)``: the background velocity (nm/ns) at a point (nm)."""


class CallbackFlow:
    """The C callback of a Python velocity field, with the first failure of
    the current call kept for ``take_error``."""

    def __init__(self, f: VelocityField) -> None:
        if not callable(f):
            raise TypeError(f"flow must be callable as f(x, y) -> (u, v), is {f!r}")
        self.f = f
        self.error: Optional[BaseException] = None
        # Kept alive as long as this object: the library holds its address.
        self.c_callback = _abi.janus_velocity_fn(self._velocity)

    def _velocity(self, x: float, y: float, u: Any, v: Any, _user: Any) -> None:
        u[0] = v[0] = 0.0
        if self.error is not None:
            return
        try:
            fu, fv = self.f(x, y)
            fu, fv = float(fu), float(fv)
            if not (math.isfinite(fu) and math.isfinite(fv)):
                raise NonFiniteError(f"flow({x!r}, {y!r}) = ({fu!r}, {fv!r})")
            u[0], v[0] = fu, fv
        except BaseException as e:  # noqa: B036 -- nothing may unwind into C
            self.error = e

    def take_error(self) -> Optional[BaseException]:
        """The failure recorded since the last call, cleared."""
        e, self.error = self.error, None
        return e
