//! Checkpoints: the exact state of a run, from which `--resume` continues bit
//! for bit. A TOML file in which every `f64` is stored as the 16 hex digits of
//! its IEEE-754 bits (`"3ff0000000000000"` is 1.0), together with the scene
//! text the run used.

use std::fmt::Write as _;
use std::path::Path;

use janus::simulation::{Previous, State};
use toml::{Table, Value};

/// Format tag of the first line.
const FORMAT: &str = "janus-checkpoint-1";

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
        let _ = writeln!(out, "format = \"{FORMAT}\"");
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
        let _ = writeln!(out, "\n[particles]");
        hex_array(&mut out, "b", &self.b);
        hex_array(&mut out, "radius", &self.radius);
        hex_array(&mut out, "reference_x", &self.reference_x);
        hex_array(&mut out, "reference_y", &self.reference_y);
        if let Some(g) = self.design_gap {
            let _ = writeln!(out, "\n[numerics]\ndesign_gap = {}", hex(g));
        }
        out
    }

    /// Writes the checkpoint to `path` atomically ([`crate::atomic`]: an
    /// interrupted write leaves the previous checkpoint intact).
    pub fn write(&self, path: &Path) -> Result<(), String> {
        crate::output::write(path, self.to_toml())
    }

    /// Reads a checkpoint written by [`Checkpoint::write`].
    pub fn read(path: &Path) -> Result<Checkpoint, String> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
        Checkpoint::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// Parses checkpoint text.
    pub fn parse(text: &str) -> Result<Checkpoint, String> {
        let root: Table = text
            .parse()
            .map_err(|e: toml::de::Error| e.message().to_owned())?;
        if root.get("format").and_then(Value::as_str) != Some(FORMAT) {
            return Err(format!("not a checkpoint (expected format = \"{FORMAT}\")"));
        }
        let string = |key: &str| {
            root.get(key)
                .and_then(Value::as_str)
                .map(str::to_owned)
                .ok_or(format!("{key}: missing string"))
        };
        let table = |t: &Table, key: &str| -> Result<Table, String> {
            t.get(key)
                .and_then(Value::as_table)
                .cloned()
                .ok_or(format!("[{key}]: missing"))
        };
        let state = table(&root, "state")?;
        let particles = table(&root, "particles")?;
        let design_gap = match root.get("numerics") {
            None => None,
            Some(_) => Some(number(&table(&root, "numerics")?, "design_gap")?),
        };
        let previous = match state.get("previous") {
            None => None,
            Some(_) => {
                let p = table(&state, "previous")?;
                Some(Previous {
                    dt: number(&p, "dt")?,
                    vx: numbers(&p, "vx")?,
                    vy: numbers(&p, "vy")?,
                    omega: numbers(&p, "omega")?,
                })
            }
        };
        let steps = state
            .get("steps")
            .and_then(Value::as_integer)
            .filter(|&s| s >= 0)
            .ok_or("[state] steps: missing non-negative integer")? as u64;
        Ok(Checkpoint {
            scene_text: string("scene")?,
            scene_file: string("scene_file")?,
            state: State {
                time: number(&state, "time")?,
                steps,
                x: numbers(&state, "x")?,
                y: numbers(&state, "y")?,
                theta: numbers(&state, "theta")?,
                previous,
            },
            b: numbers(&particles, "b")?,
            radius: numbers(&particles, "radius")?,
            reference_x: numbers(&particles, "reference_x")?,
            reference_y: numbers(&particles, "reference_y")?,
            design_gap,
        })
    }
}

fn from_hex(key: &str, v: &Value) -> Result<f64, String> {
    v.as_str()
        .filter(|s| s.len() == 16)
        .and_then(|s| u64::from_str_radix(s, 16).ok())
        .map(f64::from_bits)
        .ok_or(format!("{key}: expected 16 hex digits, found {v}"))
}

fn number(t: &Table, key: &str) -> Result<f64, String> {
    from_hex(key, t.get(key).ok_or(format!("{key}: missing"))?)
}

fn numbers(t: &Table, key: &str) -> Result<Vec<f64>, String> {
    t.get(key)
        .and_then(Value::as_array)
        .ok_or(format!("{key}: missing array"))?
        .iter()
        .map(|v| from_hex(key, v))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_is_exact() {
        let odd = [0.1 + 0.2, -0.0, f64::MIN_POSITIVE, 1e300, -7.25e-310];
        let c = Checkpoint {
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
            },
            b: vec![1.0; 5],
            radius: vec![1.25; 5],
            reference_x: odd.to_vec(),
            reference_y: odd.to_vec(),
            design_gap: Some(0.1 + 0.2),
        };
        let back = Checkpoint::parse(&c.to_toml()).unwrap();
        assert_eq!(back, c);
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&back.state.x), bits(&c.state.x));
        let fresh = Checkpoint {
            state: State {
                previous: None,
                ..c.state.clone()
            },
            design_gap: None,
            ..c
        };
        assert_eq!(Checkpoint::parse(&fresh.to_toml()).unwrap(), fresh);
        assert!(Checkpoint::parse("format = \"other\"").is_err());
    }
}
