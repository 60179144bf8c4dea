"""Every error path raises the JanusError subclass of its status, carrying
the library's message, and leaves the simulation as it was.

Failures the library detects: the exception's ``detail`` is exactly
``janus_last_error_message`` after the call, its text ``"<status message>:
<detail>"``, and the detail names the parameter. Failures only this package
can see (lengths, shapes, types, unknown names, a closed handle) raise the
status the library gives that kind of failure, naming the argument.
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path
from typing import Any, Callable

import numpy as np
import pytest

import janus
from janus import _abi
from janus._library import lib
from janus.errors import ERRORS, last_error_message
from conftest import assert_bits

X, Y, THETA = [0.0, 3.0, 1.4], [0.0, 0.2, 2.6], [0.3, 2.0, -1.2]


def sim(**kw: Any) -> janus.Simulation:
    return janus.Simulation(X, Y, THETA, **kw)


def library_raises(cls: type, call: Callable[[], Any], named: str) -> janus.JanusError:
    """``call()`` raises ``cls`` with the library's own detail naming ``named``."""
    with pytest.raises(cls) as info:
        call()
    e = info.value
    assert type(e) is cls and e.status == cls.status
    assert e.detail == last_error_message() and named in e.detail, e.detail
    assert e.message == lib().janus_status_message(cls.status).decode()
    assert str(e) == f"{e.message}: {e.detail}"
    return e


def package_raises(cls: type, call: Callable[[], Any], named: str) -> None:
    with pytest.raises(cls) as info:
        call()
    assert named in info.value.detail, info.value.detail
    assert str(info.value).startswith(lib().janus_status_message(cls.status).decode())


def test_every_failure_status_has_its_class() -> None:
    statuses = {v for k, v in vars(_abi).items() if k.startswith("JANUS_STATUS_")}
    assert set(ERRORS) == statuses - {_abi.JANUS_STATUS_OK}
    for status, cls in ERRORS.items():
        assert issubclass(cls, janus.JanusError) and cls.status == status


@pytest.mark.parametrize(
    "cls, make, named",
    [
        (janus.NoParticlesError, lambda: janus.Simulation([], [], []), "nb"),
        (janus.BadPointCountError, lambda: sim(options={"points": 15}), "points"),
        (janus.NonFiniteError, lambda: janus.Simulation([0, 3, math.nan], Y, THETA), "x[2]"),
        (janus.NonFiniteError, lambda: janus.Simulation(X, Y, [0, math.inf, 0]), "theta[1]"),
        (janus.NonPositiveError, lambda: sim(radius=[1.25, -1, 1.25]), "radius[1]"),
        (janus.OverlapError, lambda: janus.Simulation([0, 1, 5], Y, THETA), "particles 0 and 1"),
        (janus.InvalidParameterError, lambda: sim(threads=-1), "threads"),
        (janus.InvalidParameterError, lambda: sim(threads=100000), "threads"),
        (janus.InvalidParameterError, lambda: sim(tolerance=2.0), "tolerance"),
        (janus.InvalidParameterError, lambda: sim(design_gap=0.3), "design_gap"),
        (janus.InvalidParameterError, lambda: sim(options={"flow": 7}), "flow"),
        (janus.NullPointerError, lambda: sim(options={"flow": _abi.JANUS_FLOW_CALLBACK}),
            "flow_callback"),
        (janus.NonPositiveError, lambda: sim(params={"rho": -1.0}), "rho"),
        (janus.NonFiniteError, lambda: sim(params={"mu": math.inf}), "mu"),
        (janus.InvalidParameterError, lambda: sim(params={"mu": 1e-305}), "mu"),
        (janus.InvalidParameterError, lambda: sim(params={"kbt": -1.0}), "kbt"),
        (janus.NonFiniteError, lambda: sim(params={"kbt": math.nan}), "kbt"),
        (janus.InvalidParameterError, lambda: sim(params={"contact_gap": -0.1}), "contact_gap"),
        (janus.NonFiniteError, lambda: sim(params={"contact_gap": math.nan}), "contact_gap"),
        (janus.InvalidParameterError, lambda: sim(options={"thermal_seed": -1}), "thermal_seed"),
        (janus.InvalidParameterError, lambda: sim(b=1e200), "b[0]"),
        (janus.InvalidParameterError, lambda: sim(options={"gmres_tol": 2.0}), "GMRES tol"),
    ],
)
def test_creation_failures_carry_the_library_message(cls: type, make: Callable, named: str) -> None:
    library_raises(cls, make, named)


def test_failed_calls_leave_the_simulation_as_it_was() -> None:
    s = sim()
    s.step(0.01)
    before = s.state
    library_raises(janus.NonFiniteError, lambda: s.step(math.nan), "dt")
    library_raises(janus.NonPositiveError, lambda: s.step(0.0), "dt")
    bad = dataclasses.replace(before, steps=-1)
    library_raises(janus.InvalidParameterError, lambda: s.set_state(bad), "steps")
    bad = dataclasses.replace(before, x=np.array([0.0, 3.0, math.nan]))
    library_raises(janus.NonFiniteError, lambda: s.set_state(bad), "x[2]")
    bad = dataclasses.replace(before, x=np.array([0.0, 1.0, 5.0]))
    library_raises(janus.OverlapError, lambda: s.set_state(bad), "particles 0 and 1")
    bad = dataclasses.replace(before, previous_dt=0.0)
    library_raises(janus.NonPositiveError, lambda: s.set_state(bad), "previous dt")
    library_raises(janus.InvalidParameterError, lambda: s.order_parameter([0.1], [0.1]),
                   "inside a particle")
    library_raises(janus.NonFiniteError, lambda: s.order_parameter([math.nan], [0.0]), "x[0]")
    library_raises(janus.NonFiniteError, lambda: s.fluid_velocity([9.0], [math.nan]), "y[0]")
    after = s.state
    for name in ["x", "y", "theta", "previous_vx", "previous_vy", "previous_omega"]:
        assert_bits(getattr(after, name), getattr(before, name), name)
    assert (after.time, after.steps, after.previous_dt) == (
        before.time, before.steps, before.previous_dt)


def test_an_overlapping_step_and_a_failed_solve_change_nothing() -> None:
    # Without repulsion, free draining moves the attracting pair 0.16 nm
    # closer per ns: one step of 10 ns would overlap it.
    pair = janus.Simulation([0.0, 2.6], [0.0, 0.0], [0.0, math.pi],
                            options={"hydrodynamics": False, "repulsion": False})
    before = pair.state
    library_raises(janus.OverlapError, lambda: pair.step(10.0), "overlap")
    assert_bits(pair.state.x, before.x, "x after the refused step")
    assert pair.state.steps == 0
    s = sim(options={"gmres_max_iters": 1})
    library_raises(janus.NoConvergenceError, lambda: s.step(0.01), "GMRES")
    library_raises(janus.NoConvergenceError, s.dynamics, "GMRES")
    library_raises(janus.NoConvergenceError, s.diagnostics, "GMRES")
    assert s.state.steps == 0


def test_fields_need_their_effects() -> None:
    s = sim(options={"hydrophobic": False, "hydrodynamics": False})
    library_raises(janus.InvalidParameterError, lambda: s.order_parameter([9.0], [9.0]),
                   "hydrophobic")
    library_raises(janus.InvalidParameterError, lambda: s.fluid_velocity([9.0], [9.0]),
                   "hydrodynamics")


@pytest.mark.parametrize(
    "cls, make, named",
    [
        (janus.LengthMismatchError, lambda: janus.Simulation(X, [0.0, 1.0], THETA), "y"),
        (janus.LengthMismatchError, lambda: sim(b=[1.0, 1.0]), "b"),
        (janus.InvalidParameterError, lambda: janus.Simulation([X], [Y], [THETA]), "x"),
        (janus.InvalidParameterError, lambda: janus.Simulation(["a", "b"], X, X), "x"),
        (janus.InvalidParameterError, lambda: sim(options={"pointz": 16}), "pointz"),
        (janus.InvalidParameterError, lambda: sim(options={"points": 16.5}), "options.points"),
        (janus.InvalidParameterError, lambda: sim(params={"rho": "big"}), "params.rho"),
        (janus.InvalidParameterError, lambda: sim(options={"threads": 2**70}), "threads"),
        (janus.InvalidParameterError, lambda: sim(flow="vortex"), "vortex"),
        (janus.InvalidParameterError, lambda: sim(options=[("points", 16)]), "mapping"),
    ],
)
def test_arguments_the_library_cannot_see_are_refused_by_name(
    cls: type, make: Callable, named: str
) -> None:
    package_raises(cls, make, named)


def test_field_arguments_and_outputs_are_checked() -> None:
    s = sim()
    package_raises(janus.LengthMismatchError, lambda: s.order_parameter([9.0, 8.0], [9.0]), "ty")
    package_raises(janus.InvalidParameterError,
                   lambda: s.order_parameter([9.0], [9.0], out=np.empty(1, np.float32)), "out")
    package_raises(janus.LengthMismatchError,
                   lambda: s.order_parameter([9.0], [9.0], out=np.empty(2)), "out")
    frozen = np.empty(1)
    frozen.flags.writeable = False
    package_raises(janus.InvalidParameterError,
                   lambda: s.order_parameter([9.0], [9.0], out=frozen), "read-only")
    strided = np.empty(4)[::2]
    package_raises(janus.InvalidParameterError,
                   lambda: s.fluid_velocity([9.0, 8.0], [9.0, 8.0], out=(strided, strided)),
                   "out[0]")
    package_raises(janus.LengthMismatchError,
                   lambda: s.set_state(dataclasses.replace(s.state, y=np.zeros(2))), "y")


def test_a_closed_simulation_refuses_every_call() -> None:
    s = sim()
    s.close()
    s.close()
    assert s.closed
    for call in [lambda: s.step(0.01), s.dynamics, s.diagnostics, lambda: s.state,
                 lambda: s.set_state(None), s.refine, s.adapt, s.set_reference, lambda: s.resolution,
                 lambda: s.order_parameter([9.0], [9.0]), lambda: s.fluid_velocity([9.0], [9.0])]:
        package_raises(janus.NullPointerError, call, "closed")


class Boom(Exception):
    pass


def test_a_failing_python_flow_is_raised_and_changes_nothing() -> None:
    calls = []

    def flow(x: float, y: float) -> tuple:
        calls.append((x, y))
        if len(calls) > 3:
            raise Boom("the flow failed")
        return 0.01 * y, 0.0

    s = sim(flow=flow)
    before = s.state
    with pytest.raises(Boom):
        s.step(0.01)
    assert_bits(s.state.x, before.x, "x after the failed flow")
    assert s.state.steps == 0
    calls.clear()
    with pytest.raises(Boom):
        s.fluid_velocity(np.linspace(5, 9, 10), np.full(10, 5.0))

    s = sim(flow=lambda x, y: (math.nan, 0.0))
    with pytest.raises(janus.NonFiniteError) as info:
        s.step(0.01)
    assert "flow(" in info.value.detail
    assert s.state.steps == 0


def test_a_flow_calling_back_into_its_handle_is_reentrant() -> None:
    holder = {}

    def flow(x: float, y: float) -> tuple:
        holder["sim"].step(0.01)
        return 0.0, 0.0

    s = holder["sim"] = sim(flow=flow)
    # The flow runs on the handle's worker thread, whose last error this is.
    package_raises(janus.ReentrantError, lambda: s.step(0.01), "inside another call")
    assert s.state.steps == 0
    del holder["sim"]


def test_a_bad_scene_raises_the_runners_message(tmp_path: Path) -> None:
    scene = tmp_path / "bad.toml"
    scene.write_text('[particles]\nkind = "list"\nx = [0.0]\ny = [0.0]\ntheta = [0.0]\n'
                     'b = 1.0\n[run]\nsteps = 2\ndt = -0.1\n')
    with pytest.raises(janus.SceneError) as info:
        janus.run_scene(scene, out=tmp_path / "out")
    e = info.value
    assert e.exit_code == 2 and e.status is None
    assert "[run] dt" in e.detail and "bad.toml" in e.detail, e.detail
    assert not (tmp_path / "out").exists()
    with pytest.raises(janus.SceneError) as info:
        janus.run_scene(out=tmp_path / "out", steps=0)
    assert "--steps" in info.value.detail
