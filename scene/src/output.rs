//! The files of an output folder: the time series (CSV, JSON), the particle
//! states, snapshots, plots and the checkpoint. See `docs/scenes.md` for the
//! layout.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use janus::simulation::{Dynamics, State};
use janus::Simulation;

use crate::atomic::{atomic_write, is_temporary};

use crate::plot::line_plot;
use crate::series::{self, Row};

/// `1 kBT/nm` in pN at room temperature (the paper's conversion).
pub const KBT_PER_NM: f64 = 4.114;

/// The paths inside an output folder.
#[derive(Debug, Clone)]
pub struct Layout {
    pub dir: PathBuf,
}

impl Layout {
    pub fn series_csv(&self) -> PathBuf {
        self.dir.join("series.csv")
    }
    pub fn series_json(&self) -> PathBuf {
        self.dir.join("series.json")
    }
    pub fn checkpoint(&self) -> PathBuf {
        self.dir.join("checkpoint.toml")
    }
    pub fn scene(&self) -> PathBuf {
        self.dir.join("scene.toml")
    }
    pub fn particles(&self, step: u64) -> PathBuf {
        self.dir
            .join("particles")
            .join(format!("step_{step:07}.csv"))
    }
    pub fn snapshot(&self, step: u64) -> PathBuf {
        self.dir
            .join("snapshots")
            .join(format!("step_{step:07}.png"))
    }
    pub fn trajectory(&self) -> PathBuf {
        self.dir.join("trajectory.xyz")
    }
    pub fn summary(&self) -> PathBuf {
        self.dir.join("summary.json")
    }
    /// A plot's file, `ext` `"png"` or `"svg"`.
    pub fn plot(&self, name: &str, ext: &str) -> PathBuf {
        self.dir.join(format!("{name}.{ext}"))
    }

    /// Creates the folder and its sub-folders, and removes the particle
    /// states and snapshots an earlier run left there after step `from`
    /// (every one for a fresh run, `from = None`), so that the folder
    /// holds this run's files only, and the temporary files of writes an
    /// interruption cut short ([`crate::atomic`]). Other files are left alone.
    pub fn create(&self, from: Option<u64>) -> Result<(), String> {
        let folders = [
            ("", None),
            ("particles", Some("csv")),
            ("snapshots", Some("png")),
        ];
        for (sub, ext) in folders {
            let d = self.dir.join(sub);
            std::fs::create_dir_all(&d).map_err(|e| format!("{}: {e}", d.display()))?;
            let entries = std::fs::read_dir(&d).map_err(|e| format!("{}: {e}", d.display()))?;
            for entry in entries.flatten() {
                let name = entry.file_name().to_string_lossy().into_owned();
                let stale = ext
                    .and_then(|ext| step_of(&name, ext))
                    .is_some_and(|k| from.is_none_or(|from| k > from));
                if stale || (is_temporary(&name) && entry.path().is_file()) {
                    let path = entry.path();
                    std::fs::remove_file(&path).map_err(|e| format!("{}: {e}", path.display()))?;
                }
            }
        }
        Ok(())
    }
}

/// The step of a per-step file name `step_KKKKKKK.ext` (at least seven
/// digits, as [`Layout`] writes them).
fn step_of(name: &str, ext: &str) -> Option<u64> {
    let digits = name
        .strip_prefix("step_")?
        .strip_suffix(ext)?
        .strip_suffix('.')?;
    match digits.len() >= 7 && digits.bytes().all(|b| b.is_ascii_digit()) {
        true => digits.parse().ok(),
        false => None,
    }
}

/// Writes `bytes` to `path` atomically ([`atomic_write`]), naming the path
/// in the error.
pub fn write(path: &Path, bytes: impl AsRef<[u8]>) -> Result<(), String> {
    atomic_write(path, |w| w.write_all(bytes.as_ref()))
}

/// The per-particle state of a simulation: positions and directors, shifts,
/// radii, and the forces, torques and velocities at that state.
#[derive(Debug, Clone)]
pub struct ParticleTable {
    pub state: State,
    pub b: Vec<f64>,
    pub radius: Vec<f64>,
    pub dynamics: Dynamics,
}

impl ParticleTable {
    /// The table of `sim` at its current state.
    pub fn of(sim: &mut Simulation) -> Result<ParticleTable, String> {
        Ok(ParticleTable {
            state: sim.state(),
            b: sim.shifts().to_vec(),
            radius: sim.radii().to_vec(),
            dynamics: sim.dynamics().map_err(|e| e.to_string())?.clone(),
        })
    }

    /// The table as CSV (`particles/step_NNNNNNN.csv`).
    pub fn csv(&self) -> String {
        let (s, d) = (&self.state, &self.dynamics);
        let mut out = String::from("i,x,y,theta,b,radius,vx,vy,omega,fx,fy,torque\n");
        for i in 0..self.b.len() {
            let _ = writeln!(
                out,
                "{i},{},{},{},{},{},{},{},{},{},{},{}",
                s.x[i],
                s.y[i],
                s.theta[i],
                self.b[i],
                self.radius[i],
                d.vx[i],
                d.vy[i],
                d.omega[i],
                d.fx[i],
                d.fy[i],
                d.torque[i]
            );
        }
        out
    }
}

/// Writes the series as CSV and JSON.
pub fn write_series(layout: &Layout, name: &str, rows: &[Row]) -> Result<(), String> {
    write(&layout.series_csv(), series::to_csv(rows)?)?;
    write(&layout.series_json(), series::to_json(name, rows))
}

/// Writes the plots of F (kBT/nm), S2~ and E against t (ns), and of the
/// vesicle's relative area and length when they were measured, each as PNG
/// and SVG.
pub fn write_plots(layout: &Layout, name: &str, rows: &[Row]) -> Result<(), String> {
    let curve = |f: &dyn Fn(&Row) -> Option<f64>| -> Vec<[f64; 2]> {
        rows.iter().filter_map(|r| f(r).map(|v| [r.t, v])).collect()
    };
    let plots = [
        (
            "free_energy",
            "free energy F",
            "F (kBT/nm)",
            curve(&|r| Some(r.f / KBT_PER_NM)),
        ),
        (
            "local_order",
            "local order S2~",
            "S2~",
            curve(&|r| r.s2_local),
        ),
        ("strain", "strain E", "E", curve(&|r| r.strain)),
    ];
    let relative = |f: &dyn Fn(&Row) -> Option<f64>| -> Vec<[f64; 2]> {
        let first = rows.iter().find_map(f);
        rows.iter()
            .filter_map(|r| Some([r.t, f(r)? / first?]))
            .collect()
    };
    let vesicle = [
        (
            "vesicle_area",
            "vesicle area A/A0",
            "A/A0",
            relative(&|r| r.vesicle_area),
        ),
        (
            "vesicle_length",
            "vesicle length L/L0",
            "L/L0",
            relative(&|r| r.vesicle_length),
        ),
    ];
    let measured = rows.iter().any(|r| r.vesicle_area.is_some());
    let plots = plots
        .into_iter()
        .chain(vesicle.into_iter().filter(|_| measured));
    for (file, title, ylabel, points) in plots {
        let title = format!("{name}: {title}");
        let plot = line_plot(&title, "t (ns)", ylabel, &points)?;
        write(&layout.plot(file, "png"), plot.png)?;
        write(&layout.plot(file, "svg"), plot.svg)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn per_step_file_names() {
        assert_eq!(step_of("step_0000120.csv", "csv"), Some(120));
        assert_eq!(step_of("step_12345678.csv", "csv"), Some(12_345_678));
        assert_eq!(step_of("step_0000120.png", "csv"), None);
        for other in [
            "step_120.csv",
            "step_00001x0.csv",
            "notes.csv",
            "step_0000120.csv~",
        ] {
            assert_eq!(step_of(other, "csv"), None, "{other}");
        }
    }
}
