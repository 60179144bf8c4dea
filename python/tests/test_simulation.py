"""The rest of the Python API: state save and restore, the accuracy knob,
a Python flow, fields on grids and into the caller's arrays, defaults,
the handle's lifetime."""

from __future__ import annotations

import gc
import weakref

import numpy as np
import pytest

import janus
from janus import _arrays
from conftest import assert_bits

X, Y, THETA = [0.0, 3.0, 1.4], [0.0, 0.2, 2.6], [0.3, 2.0, -1.2]
B = [0.0, 0.2, -0.1]


def observe(s: janus.Simulation) -> np.ndarray:
    d, st = s.dynamics(), s.state
    return np.concatenate([d.fx, d.fy, d.torque, d.vx, d.vy, d.omega,
                           [d.energy_hydrophobic, d.energy_repulsion], st.x, st.y, st.theta])


def test_a_restored_state_continues_bit_for_bit() -> None:
    a = janus.Simulation(X, Y, THETA, B, flow="shear", options={"shear_rate": 0.05})
    for _ in range(3):
        a.step(0.01)
    saved = a.state
    for _ in range(3):
        a.step(0.02)
    b = janus.Simulation(X, Y, THETA, B, flow="shear", options={"shear_rate": 0.05})
    b.set_state(saved)
    for _ in range(3):
        b.step(0.02)
    assert_bits(observe(b), observe(a), "resumed run")
    assert b.state.steps == 6 and b.state.time == a.state.time


def test_a_warm_started_run_continues_bit_for_bit_with_its_guesses() -> None:
    opts = {"shear_rate": 0.05, "warm_start": 1}
    a = janus.Simulation(X, Y, THETA, B, flow="shear", options=opts)
    assert a.solver_guess == janus.SolverGuess(None, None)
    cold = janus.Simulation(X, Y, THETA, B, flow="shear", options={"shear_rate": 0.05})
    for _ in range(3):
        a.step(0.01)
        cold.step(0.01)
    saved, guess = a.state, a.solver_guess
    n = a.resolution.points * len(a)
    assert guess.hydrophobic.shape == (n,) and guess.mobility.shape == (2 * n,)
    warm_its = [a.step(0.02) for _ in range(3)]
    cold_its = [cold.step(0.02) for _ in range(3)]
    assert sum(r.mobility_iterations for r in warm_its) < sum(r.mobility_iterations for r in cold_its)
    b = janus.Simulation(X, Y, THETA, B, flow="shear", options=opts)
    b.set_state(saved)
    assert b.solver_guess == janus.SolverGuess(None, None), "set_state drops the guesses"
    b.set_solver_guess(guess)
    for _ in range(3):
        b.step(0.02)
    assert_bits(observe(b), observe(a), "resumed warm run")
    # bad guesses are refused, the kept ones stay
    kept = b.solver_guess
    with pytest.raises(janus.LengthMismatchError):
        b.set_solver_guess(janus.SolverGuess(kept.hydrophobic[1:], None))
    spoiled = kept.mobility.copy()
    spoiled[3] = np.nan
    with pytest.raises(janus.NonFiniteError):
        b.set_solver_guess(janus.SolverGuess(kept.hydrophobic, spoiled))
    assert_bits(b.solver_guess.mobility, kept.mobility, "unchanged after a refused guess")
    # without the warm start no guess is taken
    with pytest.raises(janus.InvalidParameterError):
        cold.set_solver_guess(kept)
    assert cold.solver_guess == janus.SolverGuess(None, None)


def test_a_python_flow_equals_the_built_in_shear_bit_for_bit() -> None:
    built_in = janus.Simulation(X, Y, THETA, B, flow="shear", options={"shear_rate": 0.05})
    python = janus.Simulation(X, Y, THETA, B, flow=lambda x, y: (0.05 * y, 0.0))
    for _ in range(3):
        r1, r2 = built_in.step(0.01), python.step(0.01)
    assert r2.flow_samples > 0 and r1.flow == r2.flow == 1
    assert_bits(observe(python), observe(built_in), "Python flow against the shear")
    tx, ty = np.meshgrid(np.linspace(-4, 6, 5), np.linspace(5, 8, 3))
    for u, v in zip(python.fluid_velocity(tx, ty), built_in.fluid_velocity(tx, ty)):
        assert u.shape == (3, 5)
        assert_bits(u, v, "fluid velocity")


def test_fields_fill_the_callers_arrays_and_inputs_are_not_copied() -> None:
    s = janus.Simulation(X, Y, THETA, B)
    tx, ty = np.meshgrid(np.linspace(5, 9, 4), np.linspace(5, 9, 4))
    out = np.empty_like(tx)
    u = s.order_parameter(tx, ty, out=out)
    assert u is out
    assert_bits(out, s.order_parameter(tx.ravel(), ty.ravel()).reshape(tx.shape), "u")
    ux, uy = np.empty(16), np.empty(16)
    got = s.fluid_velocity(tx.ravel(), ty.ravel(), out=(ux, uy))
    assert got[0] is ux and got[1] is uy
    # A C-contiguous float64 vector goes to the library as it is.
    row = tx[0]
    assert _arrays.vector("x", row) is row
    flat_x, _, shape = _arrays.targets(tx, ty)
    assert np.shares_memory(flat_x, tx) and shape == tx.shape
    assert _arrays.vector("x", [1, 2]).dtype == np.float64
    # The field decays away from the particles: |u| below its boundary values.
    assert np.all(np.abs(u) < 1.0) and np.all(np.isfinite(u))


def test_the_accuracy_knob_picks_the_points_and_refine_follows_pairs() -> None:
    s = janus.Simulation(X, Y, THETA, B, tolerance=1e-4)
    points, gmres, series = s.resolution
    assert points > 16 and points % 2 == 0
    assert gmres == pytest.approx(1e-8) and series == pytest.approx(1e-6)
    assert s.diagnostics().predicted_error <= 1e-4
    assert s.refine() == 0  # nothing closer than designed yet
    plain = janus.Simulation(X, Y, THETA, B)
    assert plain.resolution == (16, 1e-13, 1e-17)
    assert plain.refine() == 0


def test_adapt_refines_as_a_pair_closes_and_coarsens_as_it_opens() -> None:
    s = janus.Simulation(X, Y, THETA, B, tolerance=1e-4)
    start = s.resolution.points
    assert s.adapt() == 0  # resolved at creation
    state = s.state
    state.x = np.array([0.0, 2.56, 1.4])  # particle 1 at a 0.07 nm gap
    s.set_state(state)
    refined = s.adapt()
    assert refined > start and s.resolution.points == refined
    assert s.diagnostics().predicted_error <= 1e-4
    state.x = np.array(X)
    s.set_state(state)
    assert s.refine() == 0  # refine never lowers the points
    coarsened = s.adapt()
    assert 0 < coarsened <= 0.75 * refined
    assert s.diagnostics().predicted_error <= 1e-4
    assert s.adapt() == 0
    assert janus.Simulation(X, Y, THETA, B).adapt() == 0  # without the knob


def test_defaults_come_from_the_library_and_change_by_keyword() -> None:
    p = janus.default_params()
    assert (p.rho, p.gamma, p.repulsion_modulus, p.repulsion_distance, p.mu) == (5, 4.1, 2, 0.5, 1)
    o = janus.default_options(points=24, flow="taylor_green", taylor_green_amplitude=0.1)
    assert (o.points, o.flow, o.gmres_tol, o.threads) == (24, janus.FLOWS["taylor_green"], 1e-13, 1)
    s = janus.Simulation(X, Y, THETA, B, params=janus.default_params(rho=3.0), options=o)
    assert s.resolution.points == 24 and s.params.rho == 3.0
    assert s.options.taylor_green_amplitude == 0.1


def test_the_interactions_switch_by_name_keyword_or_mapping() -> None:
    """``interactions`` (Rust ``Options::interactions``, C
    ``janus_options.interactions``): by name as a keyword or in the options;
    the tree's far field is accurate to the GMRES tolerance (1e-13), so its
    dynamics are the direct path's to round-off amplified by the solves'
    conditioning (1e-9 relative); a bad name or value is refused, naming
    the field."""
    direct = janus.Simulation(X, Y, THETA, B, interactions="direct")
    tree = janus.Simulation(X, Y, THETA, B, options={"interactions": "tree"})
    auto = janus.Simulation(X, Y, THETA, B)
    assert direct.options.interactions == janus.INTERACTIONS["direct"] == 1
    assert tree.options.interactions == janus.INTERACTIONS["tree"] == 2
    assert auto.options.interactions == janus.INTERACTIONS["auto"] == 0
    # Auto below the crossover is the direct path bit for bit.
    assert_bits(observe(auto), observe(direct), "auto against direct")
    d, t = observe(direct), observe(tree)
    assert np.allclose(t, d, rtol=1e-9, atol=1e-9 * np.abs(d).max())
    with pytest.raises(janus.InvalidParameterError, match="options.interactions"):
        janus.Simulation(X, Y, THETA, B, interactions="fast")
    with pytest.raises(janus.InvalidParameterError, match="options.interactions"):
        janus.Simulation(X, Y, THETA, B, options={"interactions": 99})


def test_a_square_root_beyond_its_bound_is_no_convergence_and_changes_nothing() -> None:
    """``Options.sqrt_max_products``: a thermal step whose Lanczos square
    root needs more than 2 products is refused (``NoConvergenceError``,
    naming the products), the state unchanged: continued at the default
    bound it is a fresh run's first step bit for bit."""
    hot = {"kbt": 4.11}
    short = janus.Simulation(X, Y, THETA, B, params=hot, options={"sqrt_max_products": 2})
    before = short.state
    with pytest.raises(janus.NoConvergenceError, match="after 2 mobility products"):
        short.step(0.01)
    after = short.state
    assert (after.steps, after.time) == (0, 0.0)
    assert_bits(np.concatenate([after.x, after.y, after.theta]),
                np.concatenate([before.x, before.y, before.theta]), "refused step")
    resumed = janus.Simulation(X, Y, THETA, B, params=hot)
    resumed.set_state(after)
    resumed.step(0.01)
    fresh = janus.Simulation(X, Y, THETA, B, params=hot)
    fresh.step(0.01)
    assert_bits(observe(resumed), observe(fresh), "continued after the refusal")
    with pytest.raises(janus.InvalidParameterError, match="sqrt_max_products"):
        janus.Simulation(X, Y, THETA, B, params=hot, options={"sqrt_max_products": 0})


def test_the_hard_core_rejects_moves_and_keeps_the_particles() -> None:
    """With the temperature on and pair 1-2 already closer (0.384 nm) than
    the contact gap (0.45 nm), some moves are rejected: the report says so,
    positions and angles stay bit for bit, time and the count advance."""
    hot = {"kbt": 4.11, "contact_gap": 0.45}
    s = janus.Simulation(X, Y, THETA, B, params=hot, options={"thermal_seed": 3})
    rejected = 0
    for _ in range(20):
        before = s.state
        report = s.step(0.01)
        after = s.state
        assert (after.steps, after.time) == (before.steps + 1, before.time + 0.01)
        moved = np.concatenate([after.x, after.y, after.theta])
        if report.rejected:
            rejected += 1
            assert_bits(moved, np.concatenate([before.x, before.y, before.theta]), "rejected")
    assert 0 < rejected < 20


def test_the_handle_is_freed_by_close_with_and_the_collector() -> None:
    with janus.Simulation(X, Y, THETA, B) as s:
        assert len(s) == 3 and not s.closed
    assert s.closed
    s = janus.Simulation(X, Y, THETA, B, flow=lambda x, y: (0.0, 0.0))
    finalizer = s._finalizer
    ref = weakref.ref(s)
    del s
    gc.collect()
    assert ref() is None and not finalizer.alive


def test_diagnostics_and_dynamics_agree() -> None:
    s = janus.Simulation(X, Y, THETA, B)
    d, diag = s.dynamics(), s.diagnostics()
    assert d.energy_hydrophobic == diag.energy_hydrophobic
    assert d.energy == d.energy_hydrophobic + d.energy_repulsion
    x, y = np.array(X), np.array(Y)
    gaps = [np.hypot(x[i] - x[j], y[i] - y[j]) - 2.5 for i in range(3) for j in range(i)]
    assert diag.closest_gap == pytest.approx(min(gaps), rel=1e-14)
    assert 0.25 <= diag.s2 <= 1.0
    s.set_reference()
    assert abs(s.diagnostics().strain) < 1e-12
