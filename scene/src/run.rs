//! Running a scene: setting it up without writing anything ([`prepare`]:
//! an error there is the input's), then the time loop ([`run_prepared`]),
//! with a row of diagnostics, the particle states and a checkpoint every
//! `[output] every` steps, snapshots every `[output] snapshots` steps (and
//! at both ends), and the plots at the end. A step that fails (a solve that
//! does not converge, overlapping particles) stops the run after writing
//! what it has, the checkpoint of the last output step included.

use std::path::{Path, PathBuf};
use std::time::Instant;

use janus::step::StepReport;
use janus::{Options, Simulation};

use crate::checkpoint::Checkpoint;
use crate::output::{self, Layout, ParticleTable};
use crate::progress::Progress;
use crate::scene::Scene;
use crate::series::{self, Row};
use crate::setup::{self, Start};
use crate::snapshot::snapshot;
use crate::summary::summary_json;
use crate::trajectory;

/// A run to do.
#[derive(Debug, Clone)]
pub struct Job {
    pub scene: Scene,
    /// The scene file's name and text (kept in the checkpoint).
    pub scene_file: String,
    pub scene_text: String,
    pub out: PathBuf,
    /// Continue from this checkpoint instead of the scene's particles.
    pub resume: Option<Checkpoint>,
    /// No progress lines.
    pub quiet: bool,
}

/// What a finished run leaves.
#[derive(Debug, Clone)]
pub struct Summary {
    pub out: PathBuf,
    pub rows: Vec<Row>,
    pub checkpoint: Checkpoint,
}

struct Runner<'a> {
    job: &'a Job,
    layout: Layout,
    sim: Simulation,
    reference: Start,
    rows: Vec<Row>,
    /// The frames of `trajectory.xyz`, one per row.
    frames: Vec<String>,
    /// The accuracy model's estimate has exceeded the requested tolerance.
    warned: bool,
    progress: Progress,
    /// Steps whose thermal move was rejected since the last row; `None`
    /// when not known (a resume without the earlier series).
    rejected: Option<u64>,
}

impl Runner<'_> {
    /// Records the current state: a row, the particles, a trajectory frame,
    /// the checkpoint (last, so that the files before it reach its step).
    /// `last` is the report of the step that led here and when it started:
    /// the row's step time runs from then to the end of the diagnostics.
    fn record(&mut self, last: Option<(&StepReport, Instant)>) -> Result<(), String> {
        let d = self
            .sim
            .diagnostics()
            .map_err(|e| format!("diagnostics at step {}: {e}", self.sim.steps()))?;
        let shape = match self.job.scene.output.vesicle {
            true => {
                let d = self.sim.disks();
                janus::diagnostics::vesicle::vesicle_shape(d.x, d.y, d.theta).ok()
            }
            false => None,
        };
        let row = Row {
            step: self.sim.steps(),
            t: self.sim.time(),
            f: d.energy.total(),
            f_hydrophobic: d.energy.hydrophobic,
            f_repulsion: d.energy.repulsion,
            s2: d.s2,
            s2_local: d.local_s2,
            strain: d.strain,
            area_fraction: d.area_fraction,
            com: d.center_of_mass,
            vesicle_area: shape.map(|s| s.area),
            vesicle_length: shape.map(|s| s.length),
            closest_gap: Some(d.closest_gap).filter(|g| g.is_finite()),
            predicted_error: d.predicted_error,
            points: self.sim.options().points,
            gmres_hydrophobic: last.and_then(|(r, _)| r.hydrophobic.map(|s| s.iterations)),
            gmres_mobility: last.and_then(|(r, _)| r.mobility.map(|s| s.iterations)),
            step_seconds: last.map(|(_, started)| started.elapsed().as_secs_f64()),
            rejected: self.rejected.filter(|_| self.sim.params().kbt > 0.0),
        };
        self.rejected = Some(0);
        self.warn_if_unresolved(&row);
        self.rows.push(row);
        let particles = ParticleTable::of(&mut self.sim)?;
        output::write(&self.layout.particles(row.step), particles.csv())?;
        self.frames.push(trajectory::frame(&particles));
        output::write_series(&self.layout, &self.job.scene.name, &self.rows)?;
        output::write(&self.layout.trajectory(), self.frames.concat())?;
        self.checkpoint().write(&self.layout.checkpoint())
    }

    /// Says once, on stderr, when pairs come closer than the points chosen
    /// by the accuracy knob resolve at its tolerance; the run goes on.
    fn warn_if_unresolved(&mut self, row: &Row) {
        if self.warned {
            return;
        }
        if let Some(w) = unresolved_warning(&self.job.scene.name, row, self.sim.options()) {
            self.warned = true;
            self.progress.say(&w);
        }
    }

    fn checkpoint(&self) -> Checkpoint {
        setup::checkpoint_of(
            &self.sim,
            &self.reference,
            &self.job.scene_file,
            &self.job.scene_text,
        )
    }

    fn snapshot(&mut self) -> Result<(), String> {
        let label = format!("{}  t = {:.1} ns", self.job.scene.name, self.sim.time());
        let what = format!("snapshot of step {}", self.sim.steps());
        let mut drawing = self.progress.drawing(&what);
        let spec = &self.job.scene.output;
        let picture = snapshot(&mut self.sim, spec, &label, &mut |done| {
            drawing.update(done)
        })?;
        output::write(&self.layout.snapshot(self.sim.steps()), picture.png()?)
    }
}

/// The warning for `row` of a run with `options` when the accuracy model's
/// estimate exceeds the knob's tolerance; `None` otherwise (and always
/// without the knob).
fn unresolved_warning(name: &str, row: &Row, options: &Options) -> Option<String> {
    let a = options.accuracy?;
    (row.predicted_error > a.tolerance).then(|| {
        format!(
            "{name}: warning: at step {} the closest pair is {:.4} nm apart, closer than \
             N = {} resolves at the tolerance {:e} (predicted error {:.1e}); the run goes on \
             less accurately (series.csv: closest_gap, predicted_error)",
            row.step,
            row.closest_gap.unwrap_or(f64::INFINITY),
            options.points,
            a.tolerance,
            row.predicted_error
        )
    })
}

/// A job set up and not begun: its simulation built (or restored from the
/// checkpoint) and, for a resume, the rows of the series and the frames of
/// the trajectory up to the checkpoint.
pub struct Prepared<'a> {
    job: &'a Job,
    sim: Simulation,
    reference: Start,
    rows: Vec<Row>,
    frames: Vec<String>,
}

/// Sets `job` up, writing nothing: the particles, the simulation, and for a
/// resume the series rows and trajectory frames up to the checkpoint. An
/// error here is the scene's (naming its file, section and key), the
/// checkpoint's or the folder's series or trajectory, and nothing has run
/// (`cli::main` exits 2).
pub fn prepare(job: &Job) -> Result<Prepared<'_>, String> {
    let layout = Layout {
        dir: job.out.clone(),
    };
    let (sim, reference, rows, frames) = match &job.resume {
        None => {
            let in_file = |e| format!("{}: {e}", job.scene_file);
            let start = setup::initial_particles(&job.scene).map_err(in_file)?;
            let sim = setup::simulation(&job.scene, &start).map_err(in_file)?;
            (sim, start, Vec::new(), Vec::new())
        }
        Some(c) => {
            let reference = Start::reference_of(c);
            let sim = setup::resumed(&job.scene, c)?;
            // the rows and frames up to the checkpoint, from the earlier
            // run's series and trajectory (none when resuming into another
            // folder)
            let (step, t) = (c.state.steps, c.state.time);
            let rows = up_to_checkpoint(&layout.series_csv(), "series", |text| {
                series::rows_up_to(text, step, t)
            })?;
            let frames = up_to_checkpoint(&layout.trajectory(), "trajectory", |text| {
                trajectory::frames_up_to(text, step, t)
            })?;
            (sim, reference, rows, frames)
        }
    };
    Ok(Prepared {
        job,
        sim,
        reference,
        rows,
        frames,
    })
}

/// What `read` keeps of the earlier run's `what` at `path` (nothing when
/// there is no such file), or an error naming the file and the ways out.
fn up_to_checkpoint<T>(
    path: &Path,
    what: &str,
    read: impl FnOnce(&str) -> Result<Vec<T>, String>,
) -> Result<Vec<T>, String> {
    if std::fs::symlink_metadata(path).is_err() {
        return Ok(Vec::new());
    }
    match crate::input_file::read_text(path, crate::input_file::MAX_OUTPUT_BYTES, what) {
        Err(e) => Err(format!(
            "{e}: remove it (the {what} then starts at the checkpoint) \
             or resume into another folder (--out)"
        )),
        Ok(text) => read(&text).map_err(|e| {
            format!(
                "{}: {e}: remove it (the {what} then starts at the checkpoint) \
                 or resume into another folder (--out)",
                path.display()
            )
        }),
    }
}

/// Runs `job` to the scene's last step: [`prepare`], then [`run_prepared`].
pub fn run(job: &Job) -> Result<Summary, String> {
    run_prepared(prepare(job)?)
}

/// Runs a prepared job to the scene's last step: creates the output folder
/// and steps. An error here is the run's (a failed step, a file that cannot
/// be written); what was written up to it stays (`cli::main` exits 1).
pub fn run_prepared(prepared: Prepared) -> Result<Summary, String> {
    let Prepared {
        job,
        sim,
        reference,
        rows,
        frames,
    } = prepared;
    let spec = &job.scene.output;
    let (steps, total) = (sim.steps(), job.scene.run.steps);
    let layout = Layout {
        dir: job.out.clone(),
    };
    layout.create(job.resume.as_ref().map(|c| c.state.steps))?;
    output::write(&layout.scene(), &job.scene_text)?;
    let mut r = Runner {
        job,
        layout,
        sim,
        reference,
        rows,
        frames,
        warned: false,
        progress: Progress::new(&job.scene.name, steps, total, job.quiet),
        rejected: Some(0),
    };
    if r.rows.last().map(|row| row.step) != Some(r.sim.steps()) {
        // a resume without the earlier series: both start at the checkpoint
        // (where the count of rejected steps is not known)
        r.frames.clear();
        if job.resume.is_some() {
            r.rejected = None;
        }
        r.record(None)?;
    } else if r.frames.is_empty() {
        // a resume with the series but without the trajectory
        r.frames
            .push(trajectory::frame(&ParticleTable::of(&mut r.sim)?));
    }
    if job.resume.is_none() {
        r.snapshot()?;
    }
    if !job.quiet {
        let o = r.sim.options();
        r.progress.say(&format!(
            "{}: N = {} points per particle, GMRES tolerance {:.1e}{}",
            job.scene.name,
            o.points,
            o.gmres.tol,
            match o.accuracy {
                Some(a) => format!(" (chosen for the tolerance {:e})", a.tolerance),
                None => String::new(),
            }
        ));
    }
    // a failed step or refinement: the plots of what there is, and the message
    let stopped = |r: &Runner, what: String| {
        let _ = output::write_plots(&r.layout, &job.scene.name, &r.rows);
        format!(
            "{what}; the output up to step {} is in {}",
            r.rows.last().map_or(0, |row| row.step),
            job.out.display()
        )
    };
    while r.sim.steps() < total {
        let started = Instant::now();
        let report = match r.sim.step(job.scene.run.dt) {
            Ok(report) => report,
            Err(e) => {
                let what = format!(
                    "step {} (t = {} ns) failed: {e}",
                    r.sim.steps() + 1,
                    r.sim.time()
                );
                return Err(stopped(&r, what));
            }
        };
        if let Some(count) = r.rejected.as_mut() {
            *count += report.rejected as u64;
        }
        if job.scene.refine {
            let rebuilt = if job.scene.coarsen {
                r.sim.adapt()
            } else {
                r.sim.refine()
            };
            match rebuilt {
                Ok(None) => {}
                Ok(Some(n)) if !job.quiet => r.progress.say(&format!(
                    "{}: step {}: the closest pair is {:.4} nm apart: N = {n} points per particle",
                    job.scene.name,
                    r.sim.steps(),
                    r.sim.disks().min_gap()
                )),
                Ok(Some(_)) => {}
                Err(e) => {
                    let what = format!("refining the points after step {}: {e}", r.sim.steps());
                    return Err(stopped(&r, what));
                }
            }
        }
        let k = r.sim.steps();
        if k.is_multiple_of(spec.every) || k == total {
            r.record(Some((&report, started)))?;
        }
        if (spec.snapshots > 0 && k.is_multiple_of(spec.snapshots)) || k == total {
            r.snapshot()?;
        }
        r.progress.update(
            k,
            r.sim.time(),
            r.rows.last().filter(|row| row.step == k).map(|row| row.f),
        );
    }
    output::write_series(&r.layout, &job.scene.name, &r.rows)?;
    output::write_plots(&r.layout, &job.scene.name, &r.rows)?;
    let summary = summary_json(&job.scene, r.sim.len(), &r.rows);
    output::write(&r.layout.summary(), &summary)?;
    if !job.quiet {
        eprint!("{summary}");
    }
    Ok(Summary {
        out: job.out.clone(),
        checkpoint: r.checkpoint(),
        rows: r.rows,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use janus::Accuracy;

    #[test]
    fn warns_when_the_error_estimate_exceeds_the_tolerance() {
        let row = |predicted_error| Row {
            closest_gap: Some(0.03),
            predicted_error,
            ..Row::blank(40)
        };
        let knob = Options {
            points: 34,
            accuracy: Some(Accuracy {
                tolerance: 0.1,
                design_gap: Some(0.05),
            }),
            ..Options::default()
        };
        let w = unresolved_warning("s", &row(0.2), &knob).unwrap();
        assert!(w.contains("step 40") && w.contains("0.0300 nm") && w.contains("N = 34"));
        assert!(unresolved_warning("s", &row(0.1), &knob).is_none());
        assert!(unresolved_warning("s", &row(0.2), &Options::default()).is_none());
    }
}
