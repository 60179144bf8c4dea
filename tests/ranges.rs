//! Issue 11: every parameter has a valid range, and what lies outside it is
//! refused at creation (or at the step) with the parameter's name, leaving
//! the state untouched; each case of the hostile-input audit, bounded in
//! time by construction (refused before any work is done).

use janus::flow::Flow;
use janus::simulation::{Effects, Options, Particles, Simulation};
use janus::{Accuracy, Error, Params};

/// Two amphiphilic particles 1 nm apart, tails facing (they attract).
const X: [f64; 2] = [0.0, 3.5];
const Y: [f64; 2] = [0.0, 0.0];
const THETA: [f64; 2] = [0.0, std::f64::consts::PI];

fn pair(params: Params, options: Options, b: [f64; 2]) -> Result<Simulation, Error> {
    let radius = [1.25; 2];
    let particles = Particles {
        x: &X,
        y: &Y,
        theta: &THETA,
        b: &b,
        radius: &radius,
    };
    Simulation::new(params, options, Flow::None, particles)
}

/// The name of the parameter an `OutOfRange` error reports.
fn out_of_range(r: Result<Simulation, Error>) -> &'static str {
    match r {
        Err(Error::OutOfRange { what, .. }) => what,
        Err(e) => panic!("expected OutOfRange, got {e:?}"),
        Ok(_) => panic!("expected OutOfRange, got a simulation"),
    }
}

/// The audit's hang: `rho` at or below 1e-9 nm made the first step run for
/// minutes. Refused at creation; the ends of the range are accepted and
/// step to finite results.
#[test]
fn tiny_and_huge_screening_lengths_are_refused() {
    let at = |rho| {
        pair(
            Params {
                rho,
                ..Params::default()
            },
            Options::default(),
            [1.0; 2],
        )
    };
    for rho in [1e-9, 1e-12, 1e-300, 1.25e-4 * 0.99, 1.25e6 * 1.01, 1e300] {
        assert_eq!(out_of_range(at(rho)), "rho / radius", "rho = {rho:e}");
    }
    let message = format!("{}", at(1e-12).err().unwrap());
    assert!(message.contains("rho / radius[0]"), "{message}");
    for rho in [1.25e-4, 1.25e6] {
        // At rho / c = 1e6 the forces are 1e4 times the paper's, and the
        // particles move at about 5e4 nm/ns: the shortest step.
        let mut sim = at(rho).unwrap();
        sim.step(1e-6).unwrap();
        let d = sim.dynamics().unwrap();
        assert!(d.energy.total().is_finite() && d.vx.iter().all(|v| v.is_finite()));
    }
}

/// `b` from 1e154 made `b * b` overflow and the particle silently neutral;
/// `mu <= 1e-310` with hydrodynamics off gave infinite velocities; a GMRES
/// tolerance of 1 or 2 stopped after no iteration with a wrong energy.
#[test]
fn shifts_viscosities_and_gmres_tolerances_outside_their_ranges_are_refused() {
    let p = Params::default();
    let o = Options::default();
    assert_eq!(out_of_range(pair(p, o, [1.0, 1e154])), "b");
    assert_eq!(out_of_range(pair(p, o, [-1001.0, 1.0])), "b");
    assert!(pair(p, o, [1e3, -1e3]).is_ok());
    let free = Options {
        effects: Effects {
            hydrodynamics: false,
            ..Effects::default()
        },
        ..o
    };
    for mu in [1e-310, 5e-324, 1e-7, 1e7] {
        assert_eq!(out_of_range(pair(Params { mu, ..p }, free, [1.0; 2])), "mu");
    }
    for tol in [1.0, 2.0] {
        let mut options = o;
        options.gmres.tol = tol;
        assert_eq!(
            pair(p, options, [1.0; 2]).err(),
            Some(Error::InvalidParameter {
                what: "GMRES tol must lie in (0, 1)"
            })
        );
    }
}

/// `design_gap = NaN` was reported as not positive; it is not finite.
#[test]
fn a_nan_design_gap_is_non_finite() {
    let options = Options {
        accuracy: Some(Accuracy {
            tolerance: 1e-4,
            design_gap: Some(f64::NAN),
        }),
        ..Options::default()
    };
    assert_eq!(
        pair(Params::default(), options, [1.0; 2]).err(),
        Some(Error::NonFinite {
            what: "design gap",
            index: 0
        })
    );
}

/// Coordinates beyond 1e6 nm, radii outside [1e-3, 1e3] nm and radius ratios
/// above 10 are refused at creation.
#[test]
fn coordinates_and_radii_outside_their_ranges_are_refused() {
    let (theta, b) = ([0.0; 2], [1.0; 2]);
    let make = |x: [f64; 2], radius: [f64; 2]| {
        let y = [0.0; 2];
        let particles = Particles {
            x: &x,
            y: &y,
            theta: &theta,
            b: &b,
            radius: &radius,
        };
        Simulation::new(Params::default(), Options::default(), Flow::None, particles)
    };
    assert_eq!(out_of_range(make([0.0, 1.7e308], [1.25; 2])), "x");
    assert_eq!(out_of_range(make([0.0, 1.1e6], [1.25; 2])), "x");
    assert_eq!(out_of_range(make([0.0, 1e4], [1.25, 2e3])), "radius");
    assert_eq!(
        out_of_range(make([0.0, 5.0], [1.25, 0.1])),
        "largest radius / smallest radius"
    );
    assert!(make([0.0, 5.0], [1.25, 0.125]).is_ok());
}

/// `dt = 1e300` and `dt = 5e-324` left a state on which every later step
/// failed; `dt = 1e6` carried a particle through its neighbour with status
/// OK. Each is refused, the state unchanged, and the run goes on.
#[test]
fn bad_time_steps_are_refused_and_the_run_goes_on() {
    let free = Options {
        effects: Effects {
            hydrodynamics: false,
            repulsion: false,
            ..Effects::default()
        },
        ..Options::default()
    };
    // Attracting, the pair would pass through each other in 1e6 ns and end
    // apart (else the error would be `Overlap`, checked first).
    let mut sim = pair(Params::default(), free, [1.0; 2]).unwrap();
    let start = sim.state();
    let e = sim.step(1e6).unwrap_err();
    assert_eq!(e, Error::StepTooLarge { i: 0, j: 1 });
    assert!(format!("{e}").contains("use a smaller dt"), "{e}");
    assert_eq!(sim.state(), start);
    sim.step(0.01).unwrap();
    let before = sim.state();
    for dt in [1e300, 5e-324, 1e-7, 2e6] {
        let e = sim.step(dt).unwrap_err();
        assert!(
            matches!(e, Error::OutOfRange { what: "dt", .. }),
            "{dt:e}: {e:?}"
        );
        assert_eq!(sim.state(), before);
    }
    // A ratio dt / dt_prev above 1e6 is AB2's to refuse.
    let e = sim.step(2e4).unwrap_err();
    assert!(
        matches!(
            e,
            Error::OutOfRange {
                what: "dt / dt_prev",
                ..
            }
        ),
        "{e:?}"
    );
    assert_eq!(sim.state(), before);
    sim.step(0.01).unwrap();
    assert!(sim.disks().gap(0, 1) > 0.0 && sim.disks().gap(0, 1) < 1.0);
}

/// The fluid velocity and the order parameter at a target of 1.7e308 gave
/// NaN with success; targets outside the coordinate range are refused.
#[test]
fn field_targets_outside_the_coordinate_range_are_refused() {
    let mut sim = pair(Params::default(), Options::default(), [1.0; 2]).unwrap();
    let (mut u, mut v) = ([0.0; 2], [0.0; 2]);
    for t in [1.7e308, -2e6] {
        let tx = [10.0, t];
        let e = sim
            .fluid_velocity(&tx, &[0.0; 2], &mut u, &mut v)
            .unwrap_err();
        assert!(
            matches!(
                e,
                Error::OutOfRange {
                    what: "target x",
                    index: 1,
                    ..
                }
            ),
            "{e:?}"
        );
        let e = sim.order_parameter(&[0.0; 2], &tx, &mut u).unwrap_err();
        assert!(
            matches!(
                e,
                Error::OutOfRange {
                    what: "target y",
                    index: 1,
                    ..
                }
            ),
            "{e:?}"
        );
    }
    assert_eq!((u, v), ([0.0; 2], [0.0; 2]));
    sim.fluid_velocity(&[10.0, 1e6], &[0.0; 2], &mut u, &mut v)
        .unwrap();
    assert!(u.iter().chain(&v).all(|w| w.is_finite()));
}
