"""A janus simulation: one ``janus_simulation`` handle of the C ABI.

Particles are five arrays of ``nb`` values: centres ``x, y`` (nm), director
angles ``theta`` (rad), boundary shifts ``b`` (``g = a (b + cos alpha)``, eq.
bc-type) and radii (nm). Units throughout: nm, ns, pN. Every method is one
or two library calls; results equal the Rust API's bit for bit (for every
thread count). A failed call raises the ``JanusError`` subclass of its
status and leaves the simulation as it was.
"""

from __future__ import annotations

import ctypes
import dataclasses
import weakref
from typing import Any, Callable, List, Mapping, NamedTuple, Optional, Tuple, Union

import numpy as np

from . import _abi
from ._arrays import output, per_particle, pointer, targets, vector
from ._library import lib
from .errors import NullPointerError, check
from .flow import CallbackFlow, VelocityField
from .settings import Options, Params, resolve

StepReport = _abi.StepReport
Diagnostics = _abi.Diagnostics
GmresInfo = _abi.GmresInfo


@dataclasses.dataclass
class Dynamics:
    """Forces ``fx, fy`` (pN), torques (pN nm), velocities ``vx, vy`` (nm/ns)
    and angular velocities ``omega`` (1/ns) of every particle at the current
    state, and the free energy (eq. free_energy, pN) in its two parts."""

    fx: np.ndarray
    fy: np.ndarray
    torque: np.ndarray
    vx: np.ndarray
    vy: np.ndarray
    omega: np.ndarray
    energy_hydrophobic: float
    energy_repulsion: float

    @property
    def energy(self) -> float:
        """The free energy ``energy_hydrophobic + energy_repulsion``, pN."""
        return self.energy_hydrophobic + self.energy_repulsion


@dataclasses.dataclass
class State:
    """Everything a run needs to continue bit for bit: time (ns), steps,
    positions and angles, and Adams–Bashforth's memory (the previous step's
    ``dt`` and velocities; zeros when ``has_previous`` is false)."""

    time: float
    steps: int
    x: np.ndarray
    y: np.ndarray
    theta: np.ndarray
    has_previous: bool
    previous_dt: float
    previous_vx: np.ndarray
    previous_vy: np.ndarray
    previous_omega: np.ndarray


class SolverGuess(NamedTuple):
    """The solutions a warm-started step's solves start from
    (``Simulation.solver_guess``): the screened-Laplace unknown at each
    particle's ``N`` nodes, particle after particle, and the Stokes traces
    (``2 N`` values a particle: real parts, then imaginary ones); ``None``
    where none is kept."""

    hydrophobic: Optional[np.ndarray]
    mobility: Optional[np.ndarray]


class Resolution(NamedTuple):
    """The numerics in effect: points per particle ``N``, the GMRES tolerance
    and the force stage's series tolerance (given, or chosen by the
    accuracy knob)."""

    points: int
    gmres_tol: float
    series_tol: float


@dataclasses.dataclass
class Forces:
    """One part of the forces at the current configuration: ``fx, fy`` (pN)
    and torques (pN nm) per particle, its energy (pN), and for the
    hydrophobic part the GMRES report of its solve."""

    fx: np.ndarray
    fy: np.ndarray
    torque: np.ndarray
    energy: float
    gmres: Optional[GmresInfo]


@dataclasses.dataclass
class Motion:
    """Rigid velocities ``vx, vy`` (nm/ns) and angular velocities ``omega``
    (1/ns) of a mobility solve, with its GMRES report."""

    vx: np.ndarray
    vy: np.ndarray
    omega: np.ndarray
    gmres: GmresInfo


class VelocityGradient(NamedTuple):
    """The fluid velocity ``(ux, uy)`` (nm/ns) and its gradient (1/ns)."""

    ux: np.ndarray
    uy: np.ndarray
    dudx: np.ndarray
    dudy: np.ndarray
    dvdx: np.ndarray
    dvdy: np.ndarray


class Densities(NamedTuple):
    """The solved boundary densities, arrays ``(nb, N)`` (``None`` where the
    effect is off): ``sigma`` of ``u = sum_j D_j[sigma_j]``, and the Stokes
    mobility density ``(yx, yy)`` (nm/ns)."""

    sigma: Optional[np.ndarray]
    yx: Optional[np.ndarray]
    yy: Optional[np.ndarray]


def _gmres_info() -> Any:
    """A ``janus_gmres_info`` ready to receive a report."""
    info = _abi.janus_gmres_info(struct_size=ctypes.sizeof(_abi.janus_gmres_info))
    check(lib().janus_gmres_info_default(info))
    return info


def _free(handle: Any, _keep: Any) -> None:
    """Frees ``handle``; ``_keep`` (its flow callback) lives until then."""
    lib().janus_simulation_free(handle)


Handle = ctypes.POINTER(_abi.janus_simulation)


class Simulation:
    """A suspension of Janus particles stepped in time (``janus_simulation``).

    ``Simulation(x, y, theta, b=1.0, radius=1.25, params=..., options=...)``:
    ``b`` and ``radius`` may be one number for every particle. ``params`` and
    ``options`` are ``Params`` / ``Options`` records or mappings of changes to
    the library's defaults (``options={"points": 24}``). ``flow`` is a flow
    by name (``"shear"``, with ``options={"shear_rate": ...}``) or a
    callable ``f(x, y) -> (u, v)``; ``tolerance`` (and ``design_gap``) set
    the accuracy knob, ``threads`` the handle's thread pool,
    ``interactions`` how both solves sum the interactions (``"direct"``,
    ``"tree"`` or ``"auto"``, the default: ``INTERACTIONS``). The handle is
    freed by ``close()``, at the end of a ``with`` block, or when the object
    is collected.
    """

    def __init__(
        self,
        x: Any,
        y: Any,
        theta: Any,
        b: Any = 1.0,
        radius: Any = 1.25,
        *,
        params: Optional[Union[Params, Mapping[str, Any]]] = None,
        options: Optional[Union[Options, Mapping[str, Any]]] = None,
        flow: Optional[Union[str, VelocityField]] = None,
        tolerance: Optional[float] = None,
        design_gap: Optional[float] = None,
        threads: Optional[int] = None,
        interactions: Optional[str] = None,
    ) -> None:
        x = vector("x", x)
        nb = x.shape[0]
        y, theta = vector("y", y, nb), vector("theta", theta, nb)
        b, radius = per_particle("b", b, nb), per_particle("radius", radius, nb)
        self._flow = None if flow is None or isinstance(flow, str) else CallbackFlow(flow)
        kind = _abi.JANUS_FLOW_CALLBACK if self._flow else flow
        p = resolve(Params, params)
        o = resolve(
            Options, options, flow=kind, tolerance=tolerance, design_gap=design_gap,
            threads=threads, interactions=interactions,
        )
        c_options = o.to_c()
        if self._flow is not None:
            c_options.flow_callback = self._flow.c_callback
        handle = Handle()
        check(
            lib().janus_simulation_create(
                p.to_c(), c_options, nb, pointer(x), pointer(y), pointer(theta),
                pointer(b), pointer(radius), ctypes.byref(handle),
            )
        )
        self._handle: Optional[Any] = handle
        self._finalizer = weakref.finalize(self, _free, handle, self._flow)
        self.nb = nb
        self.params = p
        self.options = o
        self.b = b.copy()
        """The boundary shifts ``b`` of the particles (a copy)."""
        self.radius = radius.copy()
        """The radii of the particles, nm (a copy)."""

    # ------------------------------------------------------------ lifetime

    def close(self) -> None:
        """Frees the handle (again: nothing). Later calls raise NullPointerError."""
        self._finalizer()
        self._handle = None

    @property
    def closed(self) -> bool:
        return self._handle is None

    def __enter__(self) -> "Simulation":
        return self

    def __exit__(self, *exc: Any) -> None:
        self.close()

    def __len__(self) -> int:
        return self.nb

    # ------------------------------------------------------------- calls

    def _live(self) -> Any:
        if self._handle is None:
            raise NullPointerError("the simulation is closed")
        return self._handle

    def _call(self, function: Callable[..., int], *args: Any) -> None:
        """``function(handle, *args)``, its status checked. With a Python
        flow, a failure of the flow restores the state of before the call
        (and so drops what it computed) and is raised."""
        handle = self._live()
        saved = self.state if self._flow is not None else None
        status = function(handle, *args)
        error = self._flow.take_error() if self._flow is not None else None
        if error is not None:
            self.set_state(saved)
            raise error
        check(status)

    def step(self, dt: float) -> StepReport:
        """Advances by ``dt`` ns (Adams–Bashforth 2; the first step forward
        Euler) and returns what the step did. Raises OverlapError when the
        step would make particles overlap (retry with a smaller ``dt``)."""
        report = _abi.janus_step_report(struct_size=ctypes.sizeof(_abi.janus_step_report))
        check(lib().janus_step_report_default(report))
        self._call(lib().janus_simulation_step, float(dt), report)
        return StepReport.from_c(report)

    def dynamics(self) -> Dynamics:
        """Forces, torques, velocities and the free energy at the current
        state (computed if the state changed; the next step reuses them)."""
        arrays = [np.empty(self.nb) for _ in range(6)]
        eh, er = ctypes.c_double(), ctypes.c_double()
        self._call(
            lib().janus_simulation_dynamics, *map(pointer, arrays), ctypes.byref(eh),
            ctypes.byref(er),
        )
        return Dynamics(*arrays, eh.value, er.value)

    def diagnostics(self) -> Diagnostics:
        """``S2``, ``S2~``, strain ``E``, energies, area fraction, centre of
        mass, closest gap and the accuracy model's error estimate."""
        d = _abi.janus_diagnostics(struct_size=ctypes.sizeof(_abi.janus_diagnostics))
        check(lib().janus_diagnostics_default(d))
        self._call(lib().janus_simulation_diagnostics, d)
        return Diagnostics.from_c(d)

    @property
    def state(self) -> State:
        """The state (new arrays), for ``set_state`` or a checkpoint."""
        x, y, theta, pvx, pvy, pom = (np.empty(self.nb) for _ in range(6))
        time, pdt = ctypes.c_double(), ctypes.c_double()
        steps, has = ctypes.c_int64(), ctypes.c_int64()
        check(
            lib().janus_simulation_get_state(
                self._live(), ctypes.byref(time), ctypes.byref(steps), pointer(x),
                pointer(y), pointer(theta), ctypes.byref(has), ctypes.byref(pdt),
                pointer(pvx), pointer(pvy), pointer(pom),
            )
        )
        return State(
            time.value, steps.value, x, y, theta, bool(has.value), pdt.value, pvx, pvy, pom
        )

    def set_state(self, state: State) -> None:
        """Replaces the state by one ``state`` returned: the run then
        continues bit for bit as from there."""
        handle = self._live()
        arrays = [
            vector(name, getattr(state, name), self.nb)
            for name in ("x", "y", "theta", "previous_vx", "previous_vy", "previous_omega")
        ]
        check(
            lib().janus_simulation_set_state(
                handle, float(state.time), int(state.steps), *map(pointer, arrays[:3]),
                int(bool(state.has_previous)), float(state.previous_dt),
                *map(pointer, arrays[3:]),
            )
        )

    @property
    def solver_guess(self) -> SolverGuess:
        """The solutions the next step's solves start from
        (``options={"warm_start": 1}``; new arrays, ``None`` where none is
        kept): save them with ``state`` and give them back to
        ``set_solver_guess`` after ``set_state`` (which drops them), and a
        warm-started run continues bit for bit."""
        n = self.resolution.points * self.nb
        y, t = np.empty(n), np.empty(2 * n)
        has_y, has_t = ctypes.c_int64(), ctypes.c_int64()
        check(
            lib().janus_simulation_get_solver_guess(
                self._live(), pointer(y), n, ctypes.byref(has_y), pointer(t), 2 * n,
                ctypes.byref(has_t),
            )
        )
        return SolverGuess(y if has_y.value else None, t if has_t.value else None)

    def set_solver_guess(self, guess: SolverGuess) -> None:
        """Replaces the solutions the next step's solves start from by those
        ``solver_guess`` returned (``None`` drops one)."""
        handle = self._live()
        arrays = [None if v is None else vector(name, v)
                  for name, v in (("hydrophobic", guess.hydrophobic), ("mobility", guess.mobility))]
        args = []
        for a in arrays:
            args += [0, None, 0] if a is None else [1, pointer(a), a.shape[0]]
        check(lib().janus_simulation_set_solver_guess(handle, *args))

    def set_reference(self) -> None:
        """Makes the current positions the reference of the strain ``E``."""
        check(lib().janus_simulation_set_reference(self._live()))

    @property
    def resolution(self) -> Resolution:
        """Points per particle and the two tolerances in effect."""
        points, gmres, series = ctypes.c_int64(), ctypes.c_double(), ctypes.c_double()
        check(
            lib().janus_simulation_resolution(
                self._live(), ctypes.byref(points), ctypes.byref(gmres), ctypes.byref(series)
            )
        )
        return Resolution(points.value, gmres.value, series.value)

    def refine(self) -> int:
        """With the accuracy knob: rebuilds for the closest pair when the
        error model's estimate exceeds the tolerance, keeping the state.
        Returns the new points per particle, 0 when nothing changed."""
        points = ctypes.c_int64()
        check(lib().janus_simulation_refine(self._live(), ctypes.byref(points)))
        return points.value

    def adapt(self) -> int:
        """``refine``, and otherwise coarsening: with the accuracy knob, when
        the current points resolve the closest pair and the knob's design for
        0.8 of its gap needs at most 3/4 of them, rebuilds with those fewer
        points, keeping the state (``janus_simulation_adapt``). Returns the new
        points per particle, 0 when nothing changed."""
        points = ctypes.c_int64()
        check(lib().janus_simulation_adapt(self._live(), ctypes.byref(points)))
        return points.value

    # ------------------------------------------------------ the step's parts

    @property
    def external_forces(self) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The external forces ``(fx, fy)`` (pN) and torques (pN nm) in
        effect, new arrays (zeros unless set)."""
        fx, fy, torque = (np.empty(self.nb) for _ in range(3))
        check(
            lib().janus_simulation_get_external_forces(
                self._live(), pointer(fx), pointer(fy), pointer(torque)
            )
        )
        return fx, fy, torque

    def set_external_forces(self, fx: Any = 0.0, fy: Any = 0.0, torque: Any = 0.0) -> None:
        """Sets the external forces (pN) and torques (pN nm) on the particles
        (arrays of ``nb``, or one number for all), held until changed and
        added to the computed ones by every ``step`` and by ``dynamics``:
        ``F = (F_hydrophobic + F_repulsion) + F_external``. ``set_state``
        leaves them as they are."""
        arrays = self._per_particle(fx=fx, fy=fy, torque=torque)
        check(lib().janus_simulation_set_external_forces(self._live(), *map(pointer, arrays)))

    def hydrophobic_forces(self) -> Forces:
        """The hydrophobic part alone at the current configuration: the
        screened-Laplace solve, its stress forces and torques and the free
        energy, with the solve's GMRES report."""
        return self._forces(lib().janus_simulation_hydrophobic_forces, gmres=True)

    def repulsion_forces(self) -> Forces:
        """The steric repulsion alone at the current configuration (central
        forces: zero torques) and its energy."""
        return self._forces(lib().janus_simulation_repulsion_forces, gmres=False)

    def _forces(self, function: Callable[..., int], gmres: bool) -> Forces:
        fx, fy, torque = (np.empty(self.nb) for _ in range(3))
        energy = ctypes.c_double()
        info = [_gmres_info()] if gmres else []
        check(
            function(self._live(), pointer(fx), pointer(fy), pointer(torque),
                     ctypes.byref(energy), *info)
        )
        return Forces(fx, fy, torque, energy.value, GmresInfo.from_c(info[0]) if gmres else None)

    def mobility(self, fx: Any, fy: Any, torque: Any) -> Motion:
        """The rigid velocities ``vx, vy`` (nm/ns) and angular velocities
        ``omega`` (1/ns) that forces ``fx, fy`` (pN) and torques (pN nm)
        cause at the current configuration, background flow included. The
        external forces are not added: pass the total."""
        forces = self._per_particle(fx=fx, fy=fy, torque=torque)
        vx, vy, omega = (np.empty(self.nb) for _ in range(3))
        info = _gmres_info()
        self._call(
            lib().janus_simulation_mobility, *map(pointer, forces), pointer(vx), pointer(vy),
            pointer(omega), info,
        )
        return Motion(vx, vy, omega, GmresInfo.from_c(info))

    def _per_particle(self, **arrays: Any) -> List[np.ndarray]:
        return [per_particle(name, values, self.nb) for name, values in arrays.items()]

    # ------------------------------------------------------------- fields

    def order_parameter(self, tx: Any, ty: Any, out: Optional[np.ndarray] = None) -> np.ndarray:
        """The water order parameter ``u`` (eq. SL) at the targets ``(tx,
        ty)`` (nm; arrays of one shape, outside every particle), as an array
        of that shape (``out`` if given). Needs hydrophobic attraction."""
        fx, fy, shape = targets(tx, ty)
        u = output("out", out, shape)
        check(
            lib().janus_simulation_order_parameter(
                self._live(), fx.shape[0], pointer(fx), pointer(fy), pointer(u.reshape(-1))
            )
        )
        return u

    def fluid_velocity(
        self, tx: Any, ty: Any, out: Optional[Tuple[np.ndarray, np.ndarray]] = None
    ) -> Tuple[np.ndarray, np.ndarray]:
        """The fluid velocity ``(ux, uy)`` (nm/ns, background flow included;
        inside a particle its rigid velocity) at the targets ``(tx, ty)``,
        arrays of their shape (``out`` if given). Needs hydrodynamics."""
        fx, fy, shape = targets(tx, ty)
        ux = output("out[0]", None if out is None else out[0], shape)
        uy = output("out[1]", None if out is None else out[1], shape)
        self._call(
            lib().janus_simulation_fluid_velocity, fx.shape[0], pointer(fx), pointer(fy),
            pointer(ux.reshape(-1)), pointer(uy.reshape(-1)),
        )
        return ux, uy

    def order_parameter_gradient(
        self, tx: Any, ty: Any
    ) -> Tuple[np.ndarray, np.ndarray, np.ndarray]:
        """``u`` and its gradient ``(du/dx, du/dy)`` (1/nm) at the targets
        ``(tx, ty)`` (arrays of one shape, outside every particle), arrays of
        that shape. Needs hydrophobic attraction."""
        fx, fy, shape = targets(tx, ty)
        out = [np.empty(shape) for _ in range(3)]
        check(
            lib().janus_simulation_order_parameter_gradient(
                self._live(), fx.shape[0], pointer(fx), pointer(fy),
                *(pointer(a.reshape(-1)) for a in out),
            )
        )
        return out[0], out[1], out[2]

    def fluid_velocity_gradient(self, tx: Any, ty: Any) -> VelocityGradient:
        """The fluid velocity and its gradient (closed form) at the targets
        ``(tx, ty)``, arrays of their shape. Needs hydrodynamics and a flow of
        known gradient (none, shear or Taylor–Green; not a Python flow)."""
        fx, fy, shape = targets(tx, ty)
        out = [np.empty(shape) for _ in range(6)]
        check(
            lib().janus_simulation_fluid_velocity_gradient(
                self._live(), fx.shape[0], pointer(fx), pointer(fy),
                *(pointer(a.reshape(-1)) for a in out),
            )
        )
        return VelocityGradient(*out)

    def boundary_normal_derivative(self) -> np.ndarray:
        """``du/dnu`` (1/nm, outward normal) at every particle's nodes: an
        array ``(nb, N)``, node ``k`` of particle ``i`` at angle ``2 pi k /
        N`` from its director. Needs hydrophobic attraction."""
        out = np.empty((self.nb, self.resolution.points))
        check(lib().janus_simulation_boundary_normal_derivative(self._live(), pointer(out)))
        return out

    def densities(self) -> Densities:
        """The solved densities of the current state at every particle's
        nodes, arrays ``(nb, N)``: ``sigma`` (screened Laplace, ``None``
        without hydrophobic attraction) and ``yx, yy`` (Stokes, ``None``
        without hydrodynamics)."""
        shape = (self.nb, self.resolution.points)
        o = self.options
        sigma = np.empty(shape) if o.hydrophobic else None
        yx, yy = (np.empty(shape), np.empty(shape)) if o.hydrodynamics else (None, None)
        self._call(
            lib().janus_simulation_densities, *(None if a is None else pointer(a)
                                                for a in (sigma, yx, yy)),
        )
        return Densities(sigma, yx, yy)

    def local_order(self) -> Tuple[np.ndarray, np.ndarray]:
        """Each particle's term of ``S2~`` (in [-1/2, 1]; 0 when isolated)
        and its number of neighbours within ``4c``."""
        s2 = np.empty(self.nb)
        neighbours = np.empty(self.nb, dtype=np.int64)
        check(
            lib().janus_simulation_local_order(
                self._live(), pointer(s2), neighbours.ctypes.data_as(ctypes.POINTER(ctypes.c_int64))
            )
        )
        return s2, neighbours
