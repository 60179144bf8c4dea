//! The trajectory as extended XYZ (`trajectory.xyz`), the format ASE
//! (`ase.io.read(path, index=":")`, tested by `python/tests/test_trajectory.py`)
//! and OVITO read (not tried here): one frame per output step,
//! each two header lines and one line per particle,
//!
//! ```text
//! N
//! Properties=species:S:1:pos:R:3:director:R:3:radius:R:1:b:R:1:force:R:3:velocity:R:3:omega:R:1:torque:R:1 Time=T Step=K pbc="F F F"
//! X x y 0 cos(theta) sin(theta) 0 radius b fx fy 0 vx vy 0 omega torque
//! ```
//!
//! The plane is `z = 0`: positions (nm), the director `(cos theta, sin theta)`,
//! forces (pN) and velocities (nm/ns) get a zero third component; `omega`
//! (rad/ns) and `torque` (pN nm) are the out-of-plane components. The
//! species is `X` (ASE's dummy atom: a Janus particle is no element). There
//! is no `Lattice` (the domain is unbounded), hence `pbc="F F F"`. Numbers
//! are Rust's shortest round-trip form (`{:?}`: `1.0`, `0.1`, `1e-300`), so
//! reading them back gives the runner's `f64` values bit for bit; `Time` is
//! in ns.
//!
//! The file is rewritten whole (atomically, [`crate::output::write`]) at every
//! output step, so an interrupted run leaves whole frames up to its last
//! output step; a resumed run keeps the frames up to its checkpoint
//! ([`frames_up_to`]) and appends its own, which makes the file equal to an
//! uninterrupted run's.

use std::fmt::Write as _;

use crate::output::ParticleTable;

/// The `Properties` of every frame (the columns of a particle line).
pub const PROPERTIES: &str = "species:S:1:pos:R:3:director:R:3:radius:R:1:b:R:1:\
force:R:3:velocity:R:3:omega:R:1:torque:R:1";

/// One frame: the particles of `p` at its state's time and step.
pub fn frame(p: &ParticleTable) -> String {
    let (s, d) = (&p.state, &p.dynamics);
    let mut out = format!(
        "{}\nProperties={PROPERTIES} Time={} Step={} pbc=\"F F F\"\n",
        s.x.len(),
        Num(s.time),
        s.steps
    );
    for i in 0..s.x.len() {
        let (sin, cos) = s.theta[i].sin_cos();
        let [x, y, r, b] = [s.x[i], s.y[i], p.radius[i], p.b[i]].map(Num);
        let [fx, fy, vx, vy] = [d.fx[i], d.fy[i], d.vx[i], d.vy[i]].map(Num);
        let [cos, sin, omega, torque] = [cos, sin, d.omega[i], d.torque[i]].map(Num);
        let _ = writeln!(
            out,
            "X {x} {y} 0 {cos} {sin} 0 {r} {b} {fx} {fy} 0 {vx} {vy} 0 {omega} {torque}"
        );
    }
    out
}

/// A number in Rust's shortest round-trip form with a decimal point or an
/// exponent (`{:?}`: positional for magnitudes in `[1e-4, 1e16)`, e.g. `1.0`,
/// exponential otherwise, e.g. `1e-300`), so that every value reads back as
/// the same `f64`, and as a float, not an integer, in ASE.
struct Num(f64);

impl std::fmt::Display for Num {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "{:?}", self.0)
    }
}

/// The step and time (as written) of the frame whose comment line is `line`.
fn step_and_time(line: &str) -> Option<(u64, &str)> {
    let value = |key: &str| {
        line.split(' ')
            .find_map(|word| word.strip_prefix(key)?.strip_prefix('='))
    };
    Some((value("Step")?.parse().ok()?, value("Time")?))
}

/// The frames of an earlier run's `trajectory.xyz` up to and including the
/// one at `step`, which must be at time `t` (the checkpoint's): the frames a
/// resumed run keeps. An error says what does not fit.
pub fn frames_up_to(text: &str, step: u64, t: f64) -> Result<Vec<String>, String> {
    let mut lines = text.lines().enumerate();
    let mut frames = Vec::new();
    let mut last = None;
    while let Some((i, count)) = lines.next() {
        let bad = || format!("line {}: not a frame of this runner's trajectory", i + 1);
        let n: usize = count.parse().map_err(|_| bad())?;
        let (_, comment) = lines.next().ok_or_else(bad)?;
        let (k, time) = step_and_time(comment)
            .filter(|_| comment.contains(PROPERTIES))
            .ok_or_else(bad)?;
        if k > step {
            break;
        }
        let mut frame = format!("{count}\n{comment}\n");
        for _ in 0..n {
            let (j, particle) = lines.next().ok_or_else(bad)?;
            let fields: Vec<&str> = particle.split(' ').collect();
            let numbers = fields[1..].iter().all(|v| v.parse::<f64>().is_ok());
            if fields.len() != 17 || !numbers {
                return Err(format!(
                    "line {}: not a particle of this runner's trajectory",
                    j + 1
                ));
            }
            frame.push_str(particle);
            frame.push('\n');
        }
        frames.push(frame);
        last = Some((k, time));
        if k == step {
            break;
        }
    }
    match last {
        Some((k, time)) if k == step && time == Num(t).to_string() => Ok(frames),
        Some((k, time)) if k == step => Err(format!(
            "its frame at step {step} has Time={time}, the checkpoint t = {t} ns: another run's"
        )),
        last => Err(format!(
            "it ends at step {}, before the checkpoint's step {step}: a cut trajectory, or another run's",
            last.map_or("(none)".to_owned(), |(k, _)| k.to_string())
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use janus::simulation::{Dynamics, Energy, State};

    fn table(step: u64, time: f64) -> ParticleTable {
        let v = |a: f64, b: f64| vec![a, b];
        ParticleTable {
            state: State {
                time,
                steps: step,
                x: v(0.1, -3.5),
                y: v(1.0 / 3.0, 2.0),
                theta: v(0.0, std::f64::consts::FRAC_PI_2),
                previous: None,
                external: None,
            },
            b: v(1.0, 0.5),
            radius: v(1.25, 1.5),
            dynamics: Dynamics {
                fx: v(1e-300, -2.0),
                fy: v(3.0, 4.0),
                torque: v(5.0, 6.0),
                vx: v(7.0, 8.0),
                vy: v(9.0, 10.0),
                omega: v(11.0, 12.0),
                energy: Energy::default(),
            },
        }
    }

    #[test]
    fn a_frame_holds_every_particle_at_round_trip_precision() {
        for v in [
            0.0,
            -0.0,
            1e-5,
            9.99e-6,
            1e16,
            -1e300,
            f64::MIN_POSITIVE,
            0.1 + 0.2,
        ] {
            let text = Num(v).to_string();
            assert_eq!(
                text.parse::<f64>().unwrap().to_bits(),
                v.to_bits(),
                "{text}"
            );
            assert!(text.len() <= 24, "{text}");
        }
        let f = frame(&table(10, 2.0000000000000004));
        let lines: Vec<&str> = f.lines().collect();
        assert_eq!(lines.len(), 4);
        assert_eq!(lines[0], "2");
        assert!(lines[1].contains(" Time=2.0000000000000004 Step=10 pbc=\"F F F\""));
        assert_eq!(
            lines[2],
            "X 0.1 0.3333333333333333 0 1.0 0.0 0 1.25 1.0 1e-300 3.0 0 7.0 9.0 0 11.0 5.0"
        );
        let second: Vec<f64> = lines[3]
            .split(' ')
            .skip(1)
            .map(|v| v.parse().unwrap())
            .collect();
        assert_eq!(second.len(), 16);
        assert_eq!(
            (second[3], second[4]),
            (std::f64::consts::FRAC_PI_2.cos(), 1.0)
        );
    }

    #[test]
    fn a_resume_keeps_the_frames_up_to_its_checkpoint() {
        let frames: Vec<String> = [(0, 0.0), (5, 1.0), (10, 2.0)]
            .iter()
            .map(|&(k, t)| frame(&table(k, t)))
            .collect();
        let text = frames.concat();
        assert_eq!(frames_up_to(&text, 5, 1.0).unwrap(), frames[..2]);
        assert_eq!(frames_up_to(&text, 10, 2.0).unwrap(), frames);
        let e = frames_up_to(&text, 5, 1.5).unwrap_err();
        assert!(e.contains("Time=1.0, the checkpoint t = 1.5 ns"), "{e}");
        let e = frames_up_to(&frames[0], 5, 1.0).unwrap_err();
        assert!(e.contains("ends at step 0"), "{e}");
        // a frame cut short, a file of another format
        let cut = &text[..text.len() - 10];
        assert!(frames_up_to(cut, 10, 2.0).is_err());
        let e = frames_up_to("i,x,y\n", 0, 0.0).unwrap_err();
        assert!(e.contains("line 1: not a frame"), "{e}");
    }
}
