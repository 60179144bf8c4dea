"""The parts of a step and the fields beyond ``u`` and the velocity.

The parts must add up to the step's forces and velocities bit for bit, as
the header states (``F = (F_hydrophobic + F_repulsion) + F_external``, the
velocities the mobility of that total); the gradients must agree with
central differences of the fields to the differences' own truncation error.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import janus
from conftest import assert_bits
from test_errors import library_raises, package_raises

X, Y, THETA = [0.0, 3.0, 1.4], [0.0, 0.2, 2.6], [0.3, 2.0, -1.2]
B = [0.0, 0.2, -0.1]


def shear(**kw) -> janus.Simulation:
    return janus.Simulation(X, Y, THETA, B, flow="shear", options={"shear_rate": 0.05}, **kw)


def test_the_parts_add_up_to_the_step_bit_for_bit() -> None:
    s = shear()
    s.set_external_forces(fx=[0.3, -0.1, 0.0], fy=-0.2, torque=[0.1, 0.0, -0.05])
    ex, ey, et = s.external_forces
    assert_bits(ey, [-0.2] * 3, "external fy")
    for _ in range(2):
        h, r = s.hydrophobic_forces(), s.repulsion_forces()
        assert h.gmres.iterations > 0 and r.gmres is None
        assert_bits(r.torque, np.zeros(3), "repulsion torques")
        fx, fy, torque = h.fx + r.fx + ex, h.fy + r.fy + ey, h.torque + r.torque + et
        m = s.mobility(fx, fy, torque)
        d = s.dynamics()
        for name, got, want in [("fx", d.fx, fx), ("fy", d.fy, fy), ("torque", d.torque, torque),
                                ("vx", d.vx, m.vx), ("vy", d.vy, m.vy),
                                ("omega", d.omega, m.omega)]:
            assert_bits(got, want, name)
        assert (d.energy_hydrophobic, d.energy_repulsion) == (h.energy, r.energy)
        s.step(0.01)
    # set_state leaves the external forces as they are.
    s.set_state(s.state)
    assert_bits(s.external_forces[2], [0.1, 0.0, -0.05], "external torque after set_state")


def test_external_forces_move_the_particles() -> None:
    # Without attraction, repulsion (gaps above rho0 = 0.5 nm: none) or
    # hydrodynamics, a disk moves with the isolated-disk mobility
    # (1/2 - ln c) / (4 pi mu) times its force.
    s = janus.Simulation([0.0, 10.0], [0.0, 0.0], [0.0, 0.0],
                         options={"hydrophobic": False, "repulsion": False,
                                  "hydrodynamics": False})
    s.set_external_forces(fx=[1.0, -2.0])
    mobility = (0.5 - math.log(1.25)) / (4 * math.pi)
    np.testing.assert_allclose(s.dynamics().vx, [mobility, -2 * mobility], rtol=1e-15)


def test_part_and_field_errors_carry_the_library_message() -> None:
    s = shear()
    s.set_external_forces(fx=0.5)
    before = s.external_forces
    library_raises(janus.NonFiniteError, lambda: s.set_external_forces(fx=[0, math.nan, 0]),
                   "fx[1]")
    assert_bits(s.external_forces[0], before[0], "external fx after the refused change")
    package_raises(janus.LengthMismatchError, lambda: s.set_external_forces(fy=[1.0]), "fy")
    library_raises(janus.NonFiniteError, lambda: s.mobility(0.0, [0, 0, math.inf], 0.0), "fy")
    python_flow = janus.Simulation(X, Y, THETA, B, flow=lambda x, y: (0.05 * y, 0.0))
    library_raises(janus.InvalidParameterError,
                   lambda: python_flow.fluid_velocity_gradient([6.0], [6.0]), "known gradient")
    dry = janus.Simulation(X, Y, THETA, B, options={"hydrophobic": False})
    library_raises(janus.InvalidParameterError, dry.boundary_normal_derivative, "hydrophobic")
    library_raises(janus.InvalidParameterError,
                   lambda: dry.order_parameter_gradient([6.0], [6.0]), "hydrophobic")
    assert dry.densities().sigma is None and dry.densities().yx.shape == (3, 16)


def richardson_check(grad: np.ndarray, f, h: float, what: str) -> None:
    """``grad`` against the central difference ``d_h`` of ``f``: the
    truncation error of ``d_h`` is ``(d_2h - d_h) / 3`` to leading order
    (``O(h^2)``), allowed twice over, plus the rounding ``2 eps max|f| / h``."""
    d_h = (f(h) - f(-h)) / (2 * h)
    d_2h = (f(2 * h) - f(-2 * h)) / (4 * h)
    scale = max(np.max(np.abs(f(h))), np.max(np.abs(f(0.0))))
    bound = 2 * np.abs(d_2h - d_h) / 3 + 2 * np.finfo(float).eps * scale / h
    assert np.all(np.abs(grad - d_h) <= bound), (what, np.abs(grad - d_h), bound)


def test_gradients_agree_with_central_differences() -> None:
    s = shear()
    tx, ty = np.array([6.0, -3.5, 1.5, 4.8]), np.array([6.0, 1.0, -2.9, 2.2])
    u, gx, gy = s.order_parameter_gradient(tx, ty)
    assert_bits(u, s.order_parameter(tx, ty), "u of the gradient call")
    h = 1e-3
    richardson_check(gx, lambda d: s.order_parameter(tx + d, ty), h, "du/dx")
    richardson_check(gy, lambda d: s.order_parameter(tx, ty + d), h, "du/dy")
    g = s.fluid_velocity_gradient(tx, ty)
    ux, uy = s.fluid_velocity(tx, ty)
    np.testing.assert_allclose(g.ux, ux, rtol=1e-13, atol=1e-15)
    np.testing.assert_allclose(g.uy, uy, rtol=1e-13, atol=1e-15)
    for grad, component, axis in [(g.dudx, 0, 0), (g.dudy, 0, 1), (g.dvdx, 1, 0),
                                  (g.dvdy, 1, 1)]:
        def f(d: float, component=component, axis=axis) -> np.ndarray:
            return s.fluid_velocity(tx + d * (axis == 0), ty + d * (axis == 1))[component]
        richardson_check(grad, f, h, f"velocity gradient {component} {axis}")
    # Incompressible: du/dx + dv/dy = 0 to rounding.
    np.testing.assert_allclose(g.dudx + g.dvdy, 0.0, atol=1e-12)


def test_boundary_values_densities_and_local_order() -> None:
    s = shear()
    n = s.resolution.points
    dudn = s.boundary_normal_derivative()
    assert dudn.shape == (3, n) and np.all(np.isfinite(dudn))
    d = s.densities()
    assert d.sigma.shape == d.yx.shape == d.yy.shape == (3, n)
    s2, neighbours = s.local_order()
    assert neighbours.dtype == np.int64 and list(neighbours) == [2, 2, 2]
    assert np.all((-0.5 <= s2) & (s2 <= 1.0))
    assert s.diagnostics().local_s2 == pytest.approx(s2.mean(), rel=4 * np.finfo(float).eps)
    # A Python flow through the mobility solve: a failing one is raised and
    # changes nothing.
    def failing(x: float, y: float) -> tuple:
        raise RuntimeError("no flow here")
    f = janus.Simulation(X, Y, THETA, B, flow=failing)
    with pytest.raises(RuntimeError):
        f.mobility(0.0, 0.0, 0.0)
    assert dataclasses.asdict(f.state)["steps"] == 0
