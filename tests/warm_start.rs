//! The warm start (`Options::warm_start`): each step's two solves start from
//! the previous step's solutions. Checked here: fewer iterations, the same
//! results as a cold start to the knob's accuracy, the first step and the
//! parts untouched, a re-solve at the same state returning the kept solution
//! bit for bit, and a run continued bit for bit from its state and guesses.

mod common;

use common::state_bits;
use janus::config::random_box::random_box;
use janus::flow::Flow;
use janus::simulation::accuracy::Accuracy;
use janus::simulation::interactions::Interactions;
use janus::simulation::{Options, Simulation, SolverGuess};
use janus::{Error, Params};

const NB: usize = 30;

/// A random box of `NB` particles (b = 1) in shear, the knob at `1e-2`
/// (GMRES 1e-6), through `interactions`.
fn simulation(warm_start: bool, interactions: Interactions) -> Simulation {
    let c = random_box(NB, 24.0, 24.0, 1.25, 0.5, 3).unwrap();
    let b = vec![1.0; NB];
    let options = Options {
        accuracy: Some(Accuracy {
            tolerance: 1e-2,
            design_gap: None,
        }),
        interactions,
        warm_start,
        ..Options::default()
    };
    Simulation::new(
        Params::default(),
        options,
        Flow::Shear { rate: 0.05 },
        c.particles(&b),
    )
    .unwrap()
}

/// The GMRES iterations of the two solves of a step.
fn iterations(r: &janus::step::StepReport) -> (usize, usize) {
    (
        r.hydrophobic.unwrap().iterations,
        r.mobility.unwrap().iterations,
    )
}

/// The largest difference of the velocities of two simulations at the
/// same state, relative to the largest speed (and angular speed times the
/// radius).
fn velocity_difference(a: &mut Simulation, b: &mut Simulation) -> f64 {
    let (da, db) = (a.dynamics().unwrap().clone(), b.dynamics().unwrap().clone());
    let scale = da
        .vx
        .iter()
        .zip(&da.vy)
        .map(|(x, y)| x.hypot(*y))
        .chain(da.omega.iter().map(|w| 1.25 * w.abs()))
        .fold(0.0, f64::max);
    (0..NB)
        .map(|i| {
            let v = (da.vx[i] - db.vx[i]).hypot(da.vy[i] - db.vy[i]);
            v.max(1.25 * (da.omega[i] - db.omega[i]).abs())
        })
        .fold(0.0, f64::max)
        / scale
}

#[test]
fn warm_steps_take_fewer_iterations_and_agree_with_cold_ones() {
    for interactions in [Interactions::Direct, Interactions::Tree] {
        let (mut cold, mut warm) = (
            simulation(false, interactions),
            simulation(true, interactions),
        );
        // Nothing is kept before the first step: it is the cold step, bit
        // for bit.
        let (c0, w0) = (cold.step(0.05).unwrap(), warm.step(0.05).unwrap());
        assert_eq!(iterations(&c0), iterations(&w0));
        assert_eq!(state_bits(&cold), state_bits(&warm));
        let (mut saved_cold, mut saved_warm) = ((0, 0), (0, 0));
        for _ in 0..4 {
            let (c, w) = (
                iterations(&cold.step(0.05).unwrap()),
                iterations(&warm.step(0.05).unwrap()),
            );
            saved_cold = (saved_cold.0 + c.0, saved_cold.1 + c.1);
            saved_warm = (saved_warm.0 + w.0, saved_warm.1 + w.1);
        }
        assert!(
            saved_warm.0 < saved_cold.0 && saved_warm.1 < saved_cold.1,
            "{interactions:?}: warm {saved_warm:?} against cold {saved_cold:?} iterations"
        );
        // Both meet the knob's 1e-2 on velocities, so they differ by less
        // than twice it (they differ by about the solves' tolerance, 1e-6:
        // measured 2.2e-6 on both paths, after 20 and 45 iterations
        // against the cold steps' 28 and 56).
        cold.set_state(&warm.state()).unwrap();
        let e = velocity_difference(&mut cold, &mut warm);
        assert!(e < 2e-2, "{interactions:?}: velocities differ by {e:e}");
    }
}

#[test]
fn a_solve_at_the_state_of_its_guess_returns_the_kept_solution() {
    let mut sim = simulation(true, Interactions::Direct);
    sim.step(0.05).unwrap();
    // The step from state s1 evaluates there and, advancing, keeps that
    // evaluation's solutions for the next step.
    let s1 = sim.state();
    let at_s1 = sim.dynamics().unwrap().clone();
    sim.step(0.05).unwrap();
    let guess = sim.solver_guess();
    let (y, t) = (
        guess.hydrophobic.unwrap().to_vec(),
        guess.mobility.unwrap().to_vec(),
    );
    // set_state drops the guesses; put back those solved at s1, at s1
    sim.set_state(&s1).unwrap();
    assert_eq!(sim.solver_guess(), SolverGuess::default());
    sim.set_solver_guess(sim_guess(&y, &t)).unwrap();
    // The kept solution meets the residual already: no iteration, the
    // same forces and velocities bit for bit.
    let bits = |d: &janus::simulation::Dynamics| -> Vec<u64> {
        d.fx.iter()
            .chain(&d.fy)
            .chain(&d.torque)
            .chain(&d.vx)
            .chain(&d.vy)
            .chain(&d.omega)
            .map(|v| v.to_bits())
            .collect()
    };
    assert_eq!(bits(sim.dynamics().unwrap()), bits(&at_s1));
    let report = sim.step(0.05).unwrap();
    assert_eq!(iterations(&report), (0, 0));
}

/// Observing a warm run (its dynamics and diagnostics, and a recomputation
/// after the cached results were dropped by new external forces) leaves
/// its steps bit for bit as they were: only a step that advances changes
/// the guesses.
#[test]
fn observing_a_warm_run_leaves_it_as_it_was() {
    let (mut plain, mut observed) = (
        simulation(true, Interactions::Tree),
        simulation(true, Interactions::Tree),
    );
    let zero = vec![0.0; NB];
    for k in 0..4 {
        // external forces that change every step, set in both runs
        let push = vec![0.5 * (k + 1) as f64; NB];
        let external = janus::external::ExternalView {
            fx: &push,
            fy: &zero,
            torque: &zero,
        };
        plain.set_external_forces(external).unwrap();
        plain.step(0.05).unwrap();
        // the observed run evaluates with the old forces first
        observed.dynamics().unwrap();
        observed.diagnostics().unwrap();
        let before = observed.solver_guess().mobility.map(<[f64]>::to_vec);
        observed.set_external_forces(external).unwrap();
        observed.dynamics().unwrap();
        assert_eq!(
            observed.solver_guess().mobility.map(<[f64]>::to_vec),
            before
        );
        observed.step(0.05).unwrap();
    }
    assert_eq!(state_bits(&observed), state_bits(&plain));
}

fn sim_guess<'a>(y: &'a [f64], t: &'a [f64]) -> SolverGuess<'a> {
    SolverGuess {
        hydrophobic: Some(y),
        mobility: Some(t),
    }
}

#[test]
fn a_run_continues_bit_for_bit_from_its_state_and_guesses() {
    let mut whole = simulation(true, Interactions::Tree);
    for _ in 0..3 {
        whole.step(0.05).unwrap();
    }
    let state = whole.state();
    let g = whole.solver_guess();
    let (y, t) = (
        g.hydrophobic.unwrap().to_vec(),
        g.mobility.unwrap().to_vec(),
    );
    for _ in 0..3 {
        whole.step(0.05).unwrap();
    }
    let mut resumed = simulation(true, Interactions::Tree);
    resumed.set_state(&state).unwrap();
    resumed.set_solver_guess(sim_guess(&y, &t)).unwrap();
    for _ in 0..3 {
        resumed.step(0.05).unwrap();
    }
    assert_eq!(state_bits(&resumed), state_bits(&whole));
    // without the guesses the first step starts cold: other bits
    let mut cold = simulation(true, Interactions::Tree);
    cold.set_state(&state).unwrap();
    for _ in 0..3 {
        cold.step(0.05).unwrap();
    }
    assert_ne!(state_bits(&cold), state_bits(&whole));
}

/// The parts (hydrophobic forces, a host's mobility product) start cold and
/// keep nothing: calling them between steps leaves a warm run's steps bit
/// for bit as they were.
#[test]
fn the_parts_leave_the_steps_guesses_alone() {
    let (mut plain, mut probed) = (
        simulation(true, Interactions::Direct),
        simulation(true, Interactions::Direct),
    );
    let mut f = [vec![0.0; NB], vec![0.0; NB], vec![0.0; NB]];
    let mut v = [vec![0.0; NB], vec![0.0; NB], vec![0.0; NB]];
    let mut cold = simulation(false, Interactions::Direct);
    let mut g = [vec![0.0; NB], vec![0.0; NB], vec![0.0; NB]];
    for _ in 0..3 {
        plain.step(0.05).unwrap();
        probed.step(0.05).unwrap();
        let [fx, fy, torque] = &mut f;
        let part = probed.hydrophobic_forces(fx, fy, torque).unwrap();
        // it starts cold: the same iterations and forces as a cold
        // simulation's at the same state
        cold.set_state(&probed.state()).unwrap();
        let [gx, gy, gt] = &mut g;
        let reference = cold.hydrophobic_forces(gx, gy, gt).unwrap();
        assert_eq!(
            part.solve.unwrap().iterations,
            reference.solve.unwrap().iterations
        );
        assert_eq!(f, g, "the part's forces are the cold ones");
        let host = [vec![3.0; NB], vec![-1.0; NB], vec![0.5; NB]];
        let [vx, vy, omega] = &mut v;
        probed
            .mobility(&host[0], &host[1], &host[2], vx, vy, omega)
            .unwrap();
    }
    assert_eq!(state_bits(&probed), state_bits(&plain));
}

#[test]
fn a_bad_guess_is_refused_and_nothing_changes() {
    let mut sim = simulation(true, Interactions::Direct);
    sim.step(0.05).unwrap();
    let g = sim.solver_guess();
    let (y, t) = (
        g.hydrophobic.unwrap().to_vec(),
        g.mobility.unwrap().to_vec(),
    );
    let n = sim.options().points;
    assert_eq!((y.len(), t.len()), (n * NB, 2 * n * NB));
    let short = vec![0.0; n * NB - 1];
    let mut spoiled = t.clone();
    spoiled[7] = f64::INFINITY;
    // valid values beside the bad ones, so that a partial update would show
    let (other_y, other_t) = (vec![0.5; n * NB], vec![0.25; 2 * n * NB]);
    for (bad, what) in [
        (sim_guess(&short, &other_t), "short hydrophobic guess"),
        (sim_guess(&other_y, &spoiled), "non-finite mobility guess"),
    ] {
        let result = sim.set_solver_guess(bad);
        assert!(
            matches!(
                result,
                Err(Error::LengthMismatch { .. }) | Err(Error::NonFinite { .. })
            ),
            "{what}: {result:?}"
        );
        assert_eq!(sim.solver_guess(), sim_guess(&y, &t), "{what}: unchanged");
    }
    // A simulation without hydrophobic attraction makes no screened solve.
    let c = random_box(4, 12.0, 12.0, 1.25, 0.5, 3).unwrap();
    let b = vec![1.0; 4];
    let mut dry = Simulation::new(
        Params::default(),
        Options {
            effects: janus::Effects {
                hydrophobic: false,
                ..janus::Effects::default()
            },
            warm_start: true,
            ..Options::default()
        },
        Flow::None,
        c.particles(&b),
    )
    .unwrap();
    let y = vec![0.0; 16 * 4];
    assert!(matches!(
        dry.set_solver_guess(SolverGuess {
            hydrophobic: Some(&y),
            mobility: None
        }),
        Err(Error::InvalidParameter { .. })
    ));
    // Without the warm start no guess is taken.
    let mut off = simulation(false, Interactions::Direct);
    assert!(matches!(
        off.set_solver_guess(sim_guess(&other_y, &other_t)),
        Err(Error::InvalidParameter { .. })
    ));
    assert_eq!(off.solver_guess(), SolverGuess::default());
}
