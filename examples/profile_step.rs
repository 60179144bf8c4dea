use janus::config::random_box::random_box;
use janus::flow::Flow;
use janus::simulation::{Options, Particles, Simulation};
use janus::Params;

fn main() {
    let nb: usize = std::env::args().nth(1).map_or(20, |s| s.parse().unwrap());
    let side = (nb as f64 * 16.0).sqrt();
    let c = random_box(nb, side, side, 1.25, 0.5, 7).unwrap();
    let (b, r) = (vec![1.0; nb], vec![1.25; nb]);
    let p = Particles {
        x: &c.x,
        y: &c.y,
        theta: &c.theta,
        b: &b,
        radius: &r,
    };
    let mut sim = Simulation::new(Params::default(), Options::default(), Flow::None, p).unwrap();
    for _ in 0..5 {
        let r = sim.step(0.2).unwrap();
        println!(
            "{:?} {:?} {:?}",
            r.seconds.unwrap(),
            r.hydrophobic,
            r.mobility
        );
    }
}
