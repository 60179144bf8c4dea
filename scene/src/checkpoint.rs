//! Checkpoints: the exact state of a run, from which `--resume` continues bit
//! for bit. A TOML file in which every `f64` is stored as the 16 hex digits of
//! its IEEE-754 bits (`"3ff0000000000000"` is 1.0), together with the scene
//! text the run used.
//!
//! Its first line names the format, its second holds a checksum:
//! `checksum = "crc32:XXXXXXXX"`, the CRC-32 (IEEE 802.3, `crc32fast`) of
//! every byte after that line. Reading refuses a file whose checksum does not
//! match (any change of one bit after it was written, or a cut), one of the
//! older format without a checksum (the message gives the two lines that
//! accept it as it is), and values no run can have written: non-finite
//! numbers, radii, time step or design gap that are not positive, arrays of
//! different lengths.
//!
//! External forces and torques (`State::external`, set through the kernel's
//! API) are saved in a `[state.external]` table (`fx`, `fy`, `torque`), written
//! only when they are not all zero, so that a run without them writes the
//! same checkpoint as before.
//!
//! With a design gap (`[numerics] design_gap`) the points per particle the
//! run had reached are saved next to it (`[numerics] points`); a checkpoint
//! written before they were saved has none and still reads.
//!
//! A warm-started run (`[numerics] warm_start`) also saves the solutions its
//! next step's solves start from (`[guess]`: `hydrophobic`, `mobility`,
//! each when kept; `janus::Simulation::solver_guess`), so that its resume
//! continues bit for bit; a run without them writes no `[guess]`.

use std::fmt::Write as _;
use std::path::Path;

use janus::external::External;
use janus::geometry::fourier::MAX_POINTS;
use janus::simulation::{Previous, SolverGuess, State};
use toml::{Table, Value};

use crate::input_file::{read_text, MAX_CHECKPOINT_BYTES};

/// Format tag of the first line.
const FORMAT: &str = "janus-checkpoint-2";
/// The older format, without a checksum.
const FORMAT_1: &str = "janus-checkpoint-1";

/// The first two lines of a checkpoint whose remaining text is `body`.
fn header(body: &str) -> String {
    let crc = crc32fast::hash(body.as_bytes());
    format!("format = \"{FORMAT}\"\nchecksum = \"crc32:{crc:08x}\"\n")
}

/// The text after the two header lines, once the checksum matches.
fn verified_body(text: &str) -> Result<&str, String> {
    let (first, rest) = text.split_once('\n').unwrap_or((text, ""));
    if first == format!("format = \"{FORMAT_1}\"") {
        return Err(format!(
            "a checkpoint of an older runner, without a checksum (format = \"{FORMAT_1}\"): \
             rerun the scene that wrote it, or, if you trust the file, replace its first line \
             by these two:\n{}",
            header(rest)
        ));
    }
    if first != format!("format = \"{FORMAT}\"") {
        return Err(format!("not a checkpoint (expected format = \"{FORMAT}\")"));
    }
    let (second, body) = rest.split_once('\n').unwrap_or((rest, ""));
    let stored = second
        .strip_prefix("checksum = \"crc32:")
        .and_then(|s| s.strip_suffix('"'))
        .filter(|s| s.len() == 8)
        .and_then(|s| u32::from_str_radix(s, 16).ok())
        .ok_or("checksum: expected checksum = \"crc32:XXXXXXXX\" on the second line")?;
    let found = crc32fast::hash(body.as_bytes());
    if stored != found {
        return Err(format!(
            "checksum: the content does not match (stored crc32:{stored:08x}, the content \
             gives crc32:{found:08x}): the file was changed or damaged after it was written; \
             resume from an intact copy, or rerun"
        ));
    }
    Ok(body)
}

/// Everything needed to continue a run.
#[derive(Debug, Clone, PartialEq)]
pub struct Checkpoint {
    /// The scene file's text and name.
    pub scene_text: String,
    pub scene_file: String,
    pub state: State,
    pub b: Vec<f64>,
    pub radius: Vec<f64>,
    /// Reference positions of the strain parameter.
    pub reference_x: Vec<f64>,
    pub reference_y: Vec<f64>,
    /// The accuracy knob's design gap in force, when the run has one: a run
    /// whose points were refined (`[numerics] refine`) resumes at them.
    pub design_gap: Option<f64>,
    /// The points per particle the run had reached, saved with the design
    /// gap (`None` without one, and in checkpoints written before they were
    /// saved): a resume picks the configuration its points are resolved
    /// from by them (`setup::resumed`).
    pub points: Option<usize>,
    /// The solutions the next step's solves start from
    /// (`janus::Options::warm_start`; empty without it).
    pub guess: Guess,
}

/// The kept solutions of a warm-started run (`janus::SolverGuess`), owned;
/// `[guess]` in the file, each key present when kept.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Guess {
    pub hydrophobic: Option<Vec<f64>>,
    pub mobility: Option<Vec<f64>>,
}

impl Guess {
    /// A copy of the simulation's.
    pub fn of(g: SolverGuess) -> Guess {
        Guess {
            hydrophobic: g.hydrophobic.map(<[f64]>::to_vec),
            mobility: g.mobility.map(<[f64]>::to_vec),
        }
    }

    /// Borrowed, for `Simulation::set_solver_guess`.
    pub fn view(&self) -> SolverGuess<'_> {
        SolverGuess {
            hydrophobic: self.hydrophobic.as_deref(),
            mobility: self.mobility.as_deref(),
        }
    }
}

fn hex(v: f64) -> String {
    format!("\"{:016x}\"", v.to_bits())
}

fn hex_array(out: &mut String, key: &str, v: &[f64]) {
    let items: Vec<String> = v.iter().map(|&x| hex(x)).collect();
    let _ = writeln!(out, "{key} = [{}]", items.join(", "));
}

impl Checkpoint {
    /// The checkpoint as TOML text.
    pub fn to_toml(&self) -> String {
        let mut out = String::new();
        let s = &self.state;
        let _ = writeln!(out, "# t = {} ns after {} steps", s.time, s.steps);
        let _ = writeln!(
            out,
            "scene_file = {}",
            Value::String(self.scene_file.clone())
        );
        let _ = writeln!(out, "scene = {}", Value::String(self.scene_text.clone()));
        let _ = writeln!(
            out,
            "\n[state]\nsteps = {}\ntime = {}",
            s.steps,
            hex(s.time)
        );
        hex_array(&mut out, "x", &s.x);
        hex_array(&mut out, "y", &s.y);
        hex_array(&mut out, "theta", &s.theta);
        if let Some(p) = &s.previous {
            let _ = writeln!(out, "\n[state.previous]\ndt = {}", hex(p.dt));
            hex_array(&mut out, "vx", &p.vx);
            hex_array(&mut out, "vy", &p.vy);
            hex_array(&mut out, "omega", &p.omega);
        }
        if let Some(e) = &s.external {
            let _ = writeln!(out, "\n[state.external]");
            hex_array(&mut out, "fx", &e.fx);
            hex_array(&mut out, "fy", &e.fy);
            hex_array(&mut out, "torque", &e.torque);
        }
        let _ = writeln!(out, "\n[particles]");
        hex_array(&mut out, "b", &self.b);
        hex_array(&mut out, "radius", &self.radius);
        hex_array(&mut out, "reference_x", &self.reference_x);
        hex_array(&mut out, "reference_y", &self.reference_y);
        if let Some(g) = self.design_gap {
            let _ = writeln!(out, "\n[numerics]\ndesign_gap = {}", hex(g));
            if let Some(n) = self.points {
                let _ = writeln!(out, "points = {n}");
            }
        }
        let kept = [
            ("hydrophobic", &self.guess.hydrophobic),
            ("mobility", &self.guess.mobility),
        ];
        if kept.iter().any(|(_, v)| v.is_some()) {
            let _ = writeln!(out, "\n[guess]");
            for (key, v) in kept {
                if let Some(v) = v {
                    hex_array(&mut out, key, v);
                }
            }
        }
        header(&out) + &out
    }

    /// Writes the checkpoint to `path` atomically ([`crate::atomic`]: an
    /// interrupted write leaves the previous checkpoint intact).
    pub fn write(&self, path: &Path) -> Result<(), String> {
        crate::output::write(path, self.to_toml())
    }

    /// Reads a checkpoint written by [`Checkpoint::write`]: a regular file
    /// of at most [`MAX_CHECKPOINT_BYTES`] ([`crate::input_file`]).
    pub fn read(path: &Path) -> Result<Checkpoint, String> {
        let text = read_text(path, MAX_CHECKPOINT_BYTES, "checkpoint")?;
        Checkpoint::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// Parses checkpoint text: the checksum first, then every value checked
    /// (errors name the section and key, e.g. `[numerics] design_gap: must be
    /// a finite number > 0, found NaN`).
    pub fn parse(text: &str) -> Result<Checkpoint, String> {
        verified_body(text)?;
        let root: Table = text
            .parse()
            .map_err(|e| crate::syntax::located("", text, &e))?;
        let string = |key: &str| {
            root.get(key)
                .and_then(Value::as_str)
                .map(str::to_owned)
                .ok_or(format!("{key}: missing string"))
        };
        let state = Part::of(&root, "state")?;
        let particles = Part::of(&root, "particles")?;
        let x = state.numbers("x", None, Valid::Finite)?;
        let n = Some(x.len());
        let (design_gap, points) = match root.get("numerics") {
            None => (None, None),
            Some(_) => {
                let numerics = Part::of(&root, "numerics")?;
                let gap = numerics.number("design_gap", Valid::Positive)?;
                (Some(gap), numerics.points()?)
            }
        };
        let previous = match state.table.get("previous") {
            None => None,
            Some(_) => {
                let p = Part::of(state.table, "state.previous")?;
                Some(Previous {
                    dt: p.number("dt", Valid::Positive)?,
                    vx: p.numbers("vx", n, Valid::Finite)?,
                    vy: p.numbers("vy", n, Valid::Finite)?,
                    omega: p.numbers("omega", n, Valid::Finite)?,
                })
            }
        };
        let external = match state.table.get("external") {
            None => None,
            Some(_) => {
                let e = Part::of(state.table, "state.external")?;
                Some(External {
                    fx: e.numbers("fx", n, Valid::Finite)?,
                    fy: e.numbers("fy", n, Valid::Finite)?,
                    torque: e.numbers("torque", n, Valid::Finite)?,
                })
            }
        };
        let guess = match root.get("guess") {
            None => Guess::default(),
            Some(_) => {
                let g = Part::of(&root, "guess")?;
                let kept = |key| match g.table.get(key) {
                    None => Ok(None),
                    Some(_) => g.numbers(key, None, Valid::Finite).map(Some),
                };
                Guess {
                    hydrophobic: kept("hydrophobic")?,
                    mobility: kept("mobility")?,
                }
            }
        };
        let steps = state
            .table
            .get("steps")
            .and_then(Value::as_integer)
            .filter(|&s| s >= 0)
            .ok_or("[state] steps: missing non-negative integer")? as u64;
        Ok(Checkpoint {
            scene_text: string("scene")?,
            scene_file: string("scene_file")?,
            state: State {
                time: state.number("time", Valid::NonNegative)?,
                steps,
                y: state.numbers("y", n, Valid::Finite)?,
                theta: state.numbers("theta", n, Valid::Finite)?,
                x,
                previous,
                external,
            },
            b: particles.numbers("b", n, Valid::Finite)?,
            radius: particles.numbers("radius", n, Valid::Positive)?,
            reference_x: particles.numbers("reference_x", n, Valid::Finite)?,
            reference_y: particles.numbers("reference_y", n, Valid::Finite)?,
            design_gap,
            points,
            guess,
        })
    }
}

/// What a stored number must be.
#[derive(Clone, Copy)]
enum Valid {
    Finite,
    NonNegative,
    Positive,
}

impl Valid {
    fn admits(self, v: f64) -> bool {
        v.is_finite()
            && match self {
                Valid::Finite => true,
                Valid::NonNegative => v >= 0.0,
                Valid::Positive => v > 0.0,
            }
    }

    fn what(self) -> &'static str {
        match self {
            Valid::Finite => "a finite number",
            Valid::NonNegative => "a finite number >= 0",
            Valid::Positive => "a finite number > 0",
        }
    }
}

/// A table `[name]` of a checkpoint; errors name it and the key.
struct Part<'a> {
    name: &'static str,
    table: &'a Table,
}

impl<'a> Part<'a> {
    /// The table `[name]` of `parent` (`name`'s last component).
    fn of(parent: &'a Table, name: &'static str) -> Result<Part<'a>, String> {
        let key = name.rsplit('.').next().unwrap_or(name);
        let table = parent
            .get(key)
            .and_then(Value::as_table)
            .ok_or(format!("[{name}]: missing"))?;
        Ok(Part { name, table })
    }

    fn error(&self, key: &str, what: impl std::fmt::Display) -> String {
        format!("[{}] {key}: {what}", self.name)
    }

    fn value(&self, key: &str, v: &Value, valid: Valid) -> Result<f64, String> {
        let x = v
            .as_str()
            .filter(|s| s.len() == 16)
            .and_then(|s| u64::from_str_radix(s, 16).ok())
            .map(f64::from_bits)
            .ok_or_else(|| self.error(key, format!("expected 16 hex digits, found {v}")))?;
        match valid.admits(x) {
            true => Ok(x),
            false => Err(self.error(key, format!("must be {}, found {x}", valid.what()))),
        }
    }

    fn number(&self, key: &str, valid: Valid) -> Result<f64, String> {
        let v = self.table.get(key).ok_or(self.error(key, "missing"))?;
        self.value(key, v, valid)
    }

    /// The optional `points`: an even integer in `[8, MAX_POINTS]`, as the
    /// accuracy knob picks them.
    fn points(&self) -> Result<Option<usize>, String> {
        let Some(v) = self.table.get("points") else {
            return Ok(None);
        };
        v.as_integer()
            .and_then(|n| usize::try_from(n).ok())
            .filter(|n| (8..=MAX_POINTS).contains(n) && n % 2 == 0)
            .map(Some)
            .ok_or_else(|| {
                self.error(
                    "points",
                    format!("must be an even integer in [8, {MAX_POINTS}], found {v}"),
                )
            })
    }

    /// An array of `len` numbers (`None`: at least one).
    fn numbers(&self, key: &str, len: Option<usize>, valid: Valid) -> Result<Vec<f64>, String> {
        let items = self
            .table
            .get(key)
            .and_then(Value::as_array)
            .ok_or(self.error(key, "missing array"))?;
        match len {
            None if items.is_empty() => return Err(self.error(key, "no particles")),
            Some(n) if items.len() != n => {
                return Err(self.error(key, format!("has {} entries, x has {n}", items.len())))
            }
            _ => {}
        }
        items
            .iter()
            .enumerate()
            .map(|(i, v)| self.value(&format!("{key}[{i}]"), v, valid))
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn odd() -> [f64; 5] {
        [0.1 + 0.2, -0.0, f64::MIN_POSITIVE, 1e300, -7.25e-310]
    }

    fn example() -> Checkpoint {
        let odd = odd();
        Checkpoint {
            scene_text: "name = \"a\"\n[run]\nsteps = 3 # \"quoted\"\n".into(),
            scene_file: "scenes/a.toml".into(),
            state: State {
                time: 0.6000000000000001,
                steps: 3,
                x: odd.to_vec(),
                y: odd.iter().map(|v| -v).collect(),
                theta: odd.to_vec(),
                previous: Some(Previous {
                    dt: 0.2,
                    vx: odd.to_vec(),
                    vy: odd.to_vec(),
                    omega: odd.to_vec(),
                }),
                external: Some(External {
                    fx: odd.to_vec(),
                    fy: odd.iter().map(|v| 2.0 * v).collect(),
                    torque: odd.to_vec(),
                }),
            },
            b: vec![1.0; 5],
            radius: vec![1.25; 5],
            reference_x: odd.to_vec(),
            reference_y: odd.to_vec(),
            design_gap: Some(0.1 + 0.2),
            points: Some(96),
            guess: Guess {
                hydrophobic: Some(odd.to_vec()),
                mobility: Some([odd, odd].concat()),
            },
        }
    }

    #[test]
    fn round_trip_is_exact() {
        let c = example();
        let back = Checkpoint::parse(&c.to_toml()).unwrap();
        assert_eq!(back, c);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&back.state.x), bits(&c.state.x));
        let fresh = Checkpoint {
            state: State {
                previous: None,
                external: None,
                ..c.state.clone()
            },
            design_gap: None,
            points: None,
            guess: Guess::default(),
            ..c.clone()
        };
        assert!(!fresh.to_toml().contains("[guess]"));
        assert_eq!(Checkpoint::parse(&fresh.to_toml()).unwrap(), fresh);
        // one guess kept, the other not
        let half = Checkpoint {
            guess: Guess {
                mobility: None,
                ..c.guess.clone()
            },
            ..c.clone()
        };
        assert_eq!(Checkpoint::parse(&half.to_toml()).unwrap(), half);
        // one written before the points were saved still reads
        let older = Checkpoint { points: None, ..c };
        assert!(!older.to_toml().contains("points"));
        assert_eq!(Checkpoint::parse(&older.to_toml()).unwrap(), older);
        assert!(Checkpoint::parse("format = \"other\"").is_err());
    }

    /// A guess with a value no run writes (NaN) is refused, naming it.
    #[test]
    fn a_non_finite_guess_is_refused() {
        let mut c = example();
        c.guess.mobility.as_mut().unwrap()[2] = f64::NAN;
        let e = Checkpoint::parse(&c.to_toml()).unwrap_err();
        assert!(
            e.contains("[guess] mobility[2]") && e.contains("finite"),
            "{e}"
        );
    }

    /// The case: one bit of `x[0]` changed after writing.
    #[test]
    fn a_flipped_bit_is_refused() {
        let text = example().to_toml();
        let at = text.find("x = [\"").unwrap() + "x = [\"".len() + 15;
        let mut bytes = text.clone().into_bytes();
        bytes[at] ^= 1; // the last hex digit of x[0]: '4' <-> '5'
        let flipped = String::from_utf8(bytes).unwrap();
        assert_ne!(flipped, text);
        let e = Checkpoint::parse(&flipped).unwrap_err();
        assert!(
            e.starts_with("checksum: the content does not match")
                && e.contains("changed or damaged"),
            "{e}"
        );
        // a cut file, and a changed checksum line, likewise
        let cut = &text[..text.len() - 10];
        assert!(Checkpoint::parse(cut).unwrap_err().starts_with("checksum:"));
        let line = text.lines().nth(1).unwrap();
        let other = text.replace(line, "checksum = \"crc32:00000000\"");
        assert!(Checkpoint::parse(&other)
            .unwrap_err()
            .starts_with("checksum:"));
        let none = text.replace(&format!("{line}\n"), "");
        assert!(Checkpoint::parse(&none)
            .unwrap_err()
            .contains("second line"));
    }

    /// The checksum covers everything that is read back, the stored scene
    /// text included (issue 11: the fuzz's author saw a change of only the
    /// scene text flagged): every one-bit change of every byte (of the seven
    /// that keep the text ASCII) is refused, or reads back the same data
    /// (a hex digit of the checksum changing case).
    #[test]
    fn every_one_bit_change_is_refused_or_reads_the_same() {
        let c = example();
        let text = c.to_toml();
        assert!(text.is_ascii());
        let scene_at = text.find("scene = ").unwrap();
        let mut refused = 0;
        for at in 0..text.len() {
            for bit in 0..7 {
                let mut bytes = text.clone().into_bytes();
                bytes[at] ^= 1 << bit;
                let changed = String::from_utf8(bytes).unwrap();
                match Checkpoint::parse(&changed) {
                    Err(_) => refused += 1,
                    Ok(back) => assert!(
                        format!("{back:?}") == format!("{c:?}") && at < scene_at,
                        "byte {at}, bit {bit}: {changed}"
                    ),
                }
            }
        }
        // only the checksum's eight hex digits may change case
        assert!(
            refused >= 7 * text.len() - 8,
            "{refused} of {}",
            7 * text.len()
        );
    }

    #[test]
    fn an_older_checkpoint_says_how_to_accept_it() {
        let text = example().to_toml();
        let body = text.splitn(3, '\n').nth(2).unwrap();
        let old = format!("format = \"janus-checkpoint-1\"\n{body}");
        let e = Checkpoint::parse(&old).unwrap_err();
        assert!(e.contains("without a checksum"), "{e}");
        // the two lines the message gives make it the checkpoint written now
        let lines = e.split_once('\n').unwrap().1;
        assert_eq!(
            old.replacen("format = \"janus-checkpoint-1\"\n", lines, 1),
            text
        );
    }

    #[test]
    fn values_no_run_writes_are_refused() {
        type Spoil = fn(&mut Checkpoint);
        let cases: [(&str, Spoil); 12] = [
            (
                "[numerics] design_gap: must be a finite number > 0, found NaN",
                |c| c.design_gap = Some(f64::NAN),
            ),
            (
                "[numerics] design_gap: must be a finite number > 0, found 0",
                |c| c.design_gap = Some(0.0),
            ),
            (
                "[numerics] points: must be an even integer in [8, 1024], found 9",
                |c| c.points = Some(9),
            ),
            (
                "[numerics] points: must be an even integer in [8, 1024], found 1026",
                |c| c.points = Some(1026),
            ),
            ("[state] x[1]: must be a finite number, found inf", |c| {
                c.state.x[1] = f64::INFINITY
            }),
            (
                "[state] time: must be a finite number >= 0, found -1",
                |c| c.state.time = -1.0,
            ),
            (
                "[particles] radius[4]: must be a finite number > 0, found -1.25",
                |c| c.radius[4] = -1.25,
            ),
            (
                "[state.previous] dt: must be a finite number > 0, found NaN",
                |c| c.state.previous.as_mut().unwrap().dt = f64::NAN,
            ),
            ("[particles] b: has 4 entries, x has 5", |c| {
                c.b.pop();
            }),
            ("[state.previous] omega: has 6 entries, x has 5", |c| {
                c.state.previous.as_mut().unwrap().omega.push(0.0)
            }),
            (
                "[state.external] fy[2]: must be a finite number, found NaN",
                |c| c.state.external.as_mut().unwrap().fy[2] = f64::NAN,
            ),
            ("[state.external] torque: has 4 entries, x has 5", |c| {
                c.state.external.as_mut().unwrap().torque.pop();
            }),
        ];
        for (want, spoil) in cases {
            let mut c = example();
            spoil(&mut c);
            assert_eq!(Checkpoint::parse(&c.to_toml()).unwrap_err(), want);
        }
        let mut empty = example();
        empty.state.x.clear();
        let e = Checkpoint::parse(&empty.to_toml()).unwrap_err();
        assert_eq!(e, "[state] x: no particles");
    }

    /// The checkpoints stored in the repository (`benches/data/`) read.
    #[test]
    fn the_stored_checkpoints_read() {
        let data = Path::new(env!("CARGO_MANIFEST_DIR")).join("../benches/data");
        for name in ["relaxed_60.toml", "striated_60.toml"] {
            let c = Checkpoint::read(&data.join(name)).unwrap();
            assert_eq!((c.state.x.len(), c.state.steps), (60, 2000), "{name}");
        }
    }
}
