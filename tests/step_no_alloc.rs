//! After setup, a step performs no heap allocation: a counting global
//! allocator proves it (see `counting` for how it counts under `rayon`).

mod counting;

use counting::allocations_in;
use janus::config::random_box::random_box;
use janus::flow::Flow;
use janus::simulation::{Options, Simulation};
use janus::Params;

/// Eight disks of a random box, `b = 1`, under `params`.
fn eight(params: Params) -> Simulation {
    let c = random_box(8, 14.0, 14.0, 1.25, 0.5, 11).unwrap();
    let b = vec![1.0; 8];
    Simulation::new(params, Options::default(), Flow::None, c.particles(&b)).unwrap()
}

#[test]
fn steps_do_not_allocate() {
    let c = random_box(8, 14.0, 14.0, 1.25, 0.5, 11).unwrap();
    let b = vec![1.0; 8];
    let particles = c.particles(&b);
    for flow in [
        Flow::None,
        Flow::Shear { rate: 0.05 },
        Flow::TaylorGreen {
            amplitude: 0.1,
            length: 2.0,
        },
    ] {
        let mut sim =
            Simulation::new(Params::default(), Options::default(), flow, particles).unwrap();
        sim.step(0.2).unwrap();
        let (allocations, ()) = allocations_in(|| {
            for _ in 0..3 {
                let report = sim.step(0.2).unwrap();
                assert!(report.hydrophobic.is_some() && report.mobility.is_some());
            }
        });
        assert_eq!(allocations, 0, "allocations during steps");
    }
}

/// With the temperature on, the Euler–Maruyama step (the square root, the
/// drift's displaced solves) allocates nothing either.
#[test]
fn thermal_steps_do_not_allocate() {
    let mut sim = eight(Params {
        kbt: 4.11,
        ..Params::default()
    });
    sim.step(0.05).unwrap();
    let (allocations, ()) = allocations_in(|| {
        for _ in 0..3 {
            let report = sim.step(0.05).unwrap();
            assert!(report.thermal.is_some_and(|t| t.products > 1));
        }
    });
    assert_eq!(allocations, 0, "allocations during thermal steps");
}

/// The step's parts, the external forces and the fields allocate nothing
/// either, with buffers the caller made beforehand.
#[test]
fn parts_and_fields_do_not_allocate() {
    let c = random_box(8, 14.0, 14.0, 1.25, 0.5, 11).unwrap();
    let b = vec![1.0; 8];
    let flow = Flow::Shear { rate: 0.05 };
    let mut sim =
        Simulation::new(Params::default(), Options::default(), flow, c.particles(&b)).unwrap();
    sim.step(0.2).unwrap();
    let (nb, n) = (sim.len(), sim.options().points);
    let ext = [vec![0.5; nb], vec![-0.25; nb], vec![0.125; nb]];
    let mut f = [vec![0.0; nb], vec![0.0; nb], vec![0.0; nb]];
    let mut v = [vec![0.0; nb], vec![0.0; nb], vec![0.0; nb]];
    let mut nodes = [vec![0.0; nb * n], vec![0.0; nb * n], vec![0.0; nb * n]];
    let (tx, ty) = ([30.0, -20.0], [1.0, 25.0]);
    let mut t = [[0.0; 2]; 8];
    let (allocations, ()) = allocations_in(|| {
        sim.set_external_forces(janus::external::ExternalView {
            fx: &ext[0],
            fy: &ext[1],
            torque: &ext[2],
        })
        .unwrap();
        let [fx, fy, torque] = &mut f;
        sim.hydrophobic_forces(fx, fy, torque).unwrap();
        sim.repulsion_forces(fx, fy, torque).unwrap();
        let [vx, vy, omega] = &mut v;
        sim.mobility(fx, fy, torque, vx, vy, omega).unwrap();
        sim.step(0.2).unwrap();
        let [a, bb, cc] = &mut nodes;
        sim.boundary_normal_derivative(a).unwrap();
        sim.screened_laplace_density(a).unwrap();
        sim.stokes_density(bb, cc).unwrap();
        let [u, gx, gy, ux, uy, g0, g1, g2] = &mut t;
        sim.order_parameter_gradient(&tx, &ty, u, gx, gy).unwrap();
        sim.fluid_velocity_gradient(&tx, &ty, ux, uy, [g0, g1, g2, u])
            .unwrap();
        sim.local_order(3).unwrap();
    });
    assert_eq!(allocations, 0, "allocations in the parts and fields");
}

/// The thermal parts (`janus::brownian`: the Lanczos square root through
/// the mobility solve, the random finite difference) allocate nothing with
/// a workspace made beforehand.
#[test]
fn thermal_parts_do_not_allocate() {
    let mut sim = eight(Params::default());
    let mut ws = janus::brownian::workspace::ThermalWorkspace::new(8, 48).unwrap();
    let mut v = [vec![0.0; 8], vec![0.0; 8], vec![0.0; 8]];
    let (allocations, ()) = allocations_in(|| {
        for step in 0..2 {
            let [vx, vy, omega] = &mut v;
            sim.thermal_velocities(4.11, 0.2, (1, step), &mut ws, vx, vy, omega)
                .unwrap();
            sim.thermal_drift(4.11, (1, step), &mut ws, vx, vy, omega)
                .unwrap();
        }
    });
    assert_eq!(allocations, 0, "allocations in the thermal parts");
}

/// Through the tree (`Interactions::Tree`), a step allocates nothing
/// either: the trees, expansions and lists were reserved at creation; nor
/// with the warm start (`Options::warm_start`: its guesses too), on either
/// path.
#[test]
fn tree_and_warm_steps_do_not_allocate() {
    use janus::simulation::interactions::Interactions;
    let c = random_box(60, 32.0, 32.0, 1.25, 0.3, 5).unwrap();
    let b = vec![1.0; 60];
    for (interactions, warm_start) in [
        (Interactions::Tree, false),
        (Interactions::Tree, true),
        (Interactions::Direct, true),
    ] {
        let options = Options {
            interactions,
            warm_start,
            ..Options::default()
        };
        let flow = Flow::Shear { rate: 0.05 };
        let mut sim = Simulation::new(Params::default(), options, flow, c.particles(&b)).unwrap();
        sim.step(0.2).unwrap();
        let (allocations, ()) = allocations_in(|| {
            for _ in 0..2 {
                sim.step(0.2).unwrap();
            }
        });
        assert_eq!(
            allocations, 0,
            "allocations during steps, {interactions:?}, warm start {warm_start}"
        );
    }
}

/// `Simulation::diagnostics` allocates nothing: its result is a value, and
/// the area fraction's convex hull is built in a buffer reserved at
/// creation (it allocated twice a call, the sorted points and the hull).
/// The area fraction is the allocating function's, bit for bit.
#[test]
fn diagnostics_do_not_allocate() {
    let mut sim = eight(Params::default());
    sim.step(0.2).unwrap();
    sim.diagnostics().unwrap();
    let (allocations, d) = allocations_in(|| sim.diagnostics().unwrap());
    assert_eq!(allocations, 0, "allocations in diagnostics");
    let s = sim.state_view();
    let radius = vec![1.25; 8];
    let phi = janus::diagnostics::area::solid_area_fraction(s.x, s.y, &radius).unwrap();
    assert_eq!(d.area_fraction.to_bits(), phi.to_bits());
}
