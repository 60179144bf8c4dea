"""janus: two-dimensional suspensions of Janus particles (rigid disks with a
hydrophobic and a hydrophilic side) in a viscous solvent, by boundary
integral equations (Fu, Ryham, Quaife and Young).

A thin ctypes layer over ``libjanus``, the kernel's C ABI:

- ``Simulation(x, y, theta, b, radius, params=..., options=...)`` with
  ``step``, ``dynamics``, ``diagnostics``, ``state`` / ``set_state``,
  ``refine``, ``adapt``; the step's parts (``set_external_forces``,
  ``hydrophobic_forces``, ``repulsion_forces``, ``mobility``) and the fields
  (``order_parameter``, ``fluid_velocity``, their gradients, ``du/dn``, the
  densities, the local order); NumPy arrays in and out; results equal the
  Rust API's bit for bit;
- ``default_params``, ``default_options``: the library's defaults, changed by
  keyword; the accuracy knob is ``tolerance=``;
- ``run_scene``: a scene file through the scene runner, its time series as
  NumPy arrays;
- ``JanusError`` and one subclass per failure status, carrying the
  library's message;
- ``janus._abi``: every declaration of ``janus.h`` (generated from it), for
  the building blocks this layer does not wrap.

Units: nm, ns, pN.
"""

from ._library import version
from .errors import (
    BadPointCountError,
    BadStructSizeError,
    BufferTooSmallError,
    CallbackFailedError,
    InvalidParameterError,
    JanusError,
    LengthMismatchError,
    NoConvergenceError,
    NonFiniteError,
    NonPositiveError,
    NoParticlesError,
    NullPointerError,
    OutOfMemoryError,
    OverlapError,
    PanicError,
    ReentrantError,
    SceneError,
    ThreadPoolError,
)
from .scene import SceneRun, read_particles, read_series, run_scene
from .settings import FLOWS, INTERACTIONS, Options, Params, default_options, default_params
from .simulation import (
    Densities,
    Diagnostics,
    Dynamics,
    Forces,
    GmresInfo,
    Motion,
    Resolution,
    Simulation,
    SolverGuess,
    State,
    StepReport,
    VelocityGradient,
)

__version__ = "0.1.0"

__all__ = [
    "BadPointCountError",
    "BadStructSizeError",
    "BufferTooSmallError",
    "CallbackFailedError",
    "Densities",
    "Diagnostics",
    "Dynamics",
    "FLOWS",
    "Forces",
    "GmresInfo",
    "INTERACTIONS",
    "InvalidParameterError",
    "JanusError",
    "LengthMismatchError",
    "Motion",
    "NoConvergenceError",
    "NonFiniteError",
    "NonPositiveError",
    "NoParticlesError",
    "NullPointerError",
    "Options",
    "OutOfMemoryError",
    "OverlapError",
    "PanicError",
    "Params",
    "ReentrantError",
    "Resolution",
    "SceneError",
    "SceneRun",
    "Simulation",
    "SolverGuess",
    "State",
    "StepReport",
    "ThreadPoolError",
    "VelocityGradient",
    "default_options",
    "default_params",
    "read_particles",
    "read_series",
    "run_scene",
    "version",
]
