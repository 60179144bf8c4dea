//! The command line, parsed by clap: `scene [SCENE.toml] [--out DIR]
//! [--resume CHECKPOINT] [--steps N] [--quiet]`. Without a scene file it runs the embedded default scene
//! (`scenes/default.toml`); with `--resume` and no scene file, the scene
//! stored in the checkpoint.

use std::path::PathBuf;

use clap::Parser;

use crate::checkpoint::Checkpoint;
use crate::parse::parse_scene;
use crate::run::{prepare, run_prepared, Job};

/// The default scene, embedded so that the runner works from any folder.
pub const DEFAULT_SCENE: &str = include_str!("../../scenes/default.toml");

/// The arguments after the program name.
#[derive(Debug, Clone, Default, PartialEq, Parser)]
#[command(
    name = "scene",
    about = "Runs a janus scene: time series, trajectory, snapshots, plots and checkpoints (docs/scenes.md)",
    disable_version_flag = true
)]
pub struct Args {
    /// Scene file (default: the embedded 60-particle relaxation, scenes/default.toml)
    #[arg(value_name = "SCENE.toml")]
    pub scene: Option<PathBuf>,
    /// Output folder (default: [output] dir, else out/<scene name>)
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,
    /// Continue the run stored in this checkpoint to the scene's last step
    #[arg(long, value_name = "CHECKPOINT")]
    pub resume: Option<PathBuf>,
    /// Stop at step N instead of the scene's [run] steps (a shortened run)
    #[arg(long, value_name = "N", value_parser = positive)]
    pub steps: Option<u64>,
    /// No progress on stderr
    #[arg(long)]
    pub quiet: bool,
}

/// A step count: a positive integer.
fn positive(v: &str) -> Result<u64, String> {
    v.parse::<u64>()
        .ok()
        .filter(|&n| n > 0)
        .ok_or(format!("needs a positive integer, found {v}"))
}

/// Parses the arguments after the program name; `Err` holds clap's
/// message with the usage (for `--help`, the help text).
pub fn parse_args(args: &[String]) -> Result<Args, clap::Error> {
    Args::try_parse_from(std::iter::once("scene").chain(args.iter().map(String::as_str)))
}

/// The job the arguments describe: scene read and checked, checkpoint read.
pub fn job(args: &Args) -> Result<Job, String> {
    let resume = match &args.resume {
        Some(path) => Some(Checkpoint::read(path)?),
        None => None,
    };
    let (file, text) = match (&args.scene, &resume) {
        (Some(path), _) => (
            path.display().to_string(),
            std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?,
        ),
        (None, Some(c)) => (c.scene_file.clone(), c.scene_text.clone()),
        (None, None) => ("scenes/default.toml".to_owned(), DEFAULT_SCENE.to_owned()),
    };
    let mut scene = parse_scene(&file, &text).map_err(|e| e.to_string())?;
    if let Some(steps) = args.steps {
        scene.run.steps = steps;
    }
    if let Some(c) = &resume {
        if c.state.steps > scene.run.steps {
            return Err(format!(
                "the checkpoint is at step {}, past the scene's last step {}",
                c.state.steps, scene.run.steps
            ));
        }
    }
    let out = args.out.clone().unwrap_or_else(|| scene.out_dir());
    Ok(Job {
        scene,
        scene_file: file,
        scene_text: text,
        out,
        resume,
        quiet: args.quiet,
    })
}

/// The runner's `main`: returns the process exit code: 0 done (or `--help`),
/// 1 the run failed (after it began: a step, a file), 2 nothing ran (bad
/// arguments, scene, checkpoint, or a scene the kernel cannot set up).
pub fn main(args: &[String]) -> i32 {
    let args = match parse_args(args) {
        Ok(args) => args,
        // --help: the help on stdout, exit 0; a bad argument: the message
        // and the usage on stderr, exit 2
        Err(e) => {
            let _ = e.print();
            return e.exit_code();
        }
    };
    let job = match job(&args) {
        Ok(job) => job,
        Err(e) => {
            eprintln!("{e}");
            return 2;
        }
    };
    let prepared = match prepare(&job) {
        Ok(prepared) => prepared,
        Err(e) => {
            eprintln!("{e}");
            return 2;
        }
    };
    match run_prepared(prepared) {
        Ok(summary) => {
            eprintln!("[{}] done: {}", job.scene.name, summary.out.display());
            0
        }
        Err(e) => {
            eprintln!("[{}] {e}", job.scene.name);
            1
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(v: &[&str]) -> Result<Args, clap::Error> {
        parse_args(&v.iter().map(|s| s.to_string()).collect::<Vec<_>>())
    }

    #[test]
    fn every_documented_option_and_the_exit_codes_of_bad_ones() {
        let a = parse(&[
            "s.toml", "--out", "o", "--resume", "c.toml", "--steps", "7", "--quiet",
        ]);
        assert_eq!(
            a.unwrap(),
            Args {
                scene: Some("s.toml".into()),
                out: Some("o".into()),
                resume: Some("c.toml".into()),
                steps: Some(7),
                quiet: true,
            }
        );
        assert_eq!(parse(&[]).unwrap(), Args::default());
        for (bad, says) in [
            (&["--bogus"][..], "--bogus"),
            (&["--steps", "0"], "needs a positive integer, found 0"),
            (&["--steps", "x"], "needs a positive integer, found x"),
            (&["--out"], "--out"),
            (&["a.toml", "b.toml"], "b.toml"),
        ] {
            let e = parse(bad).unwrap_err();
            assert_eq!(e.exit_code(), 2, "{bad:?}");
            let text = e.render().to_string();
            assert!(text.contains(says) && text.contains("--help"), "{text}");
        }
        let help = parse(&["--help"]).unwrap_err();
        assert_eq!(help.exit_code(), 0);
        assert!(help.render().to_string().contains("--resume <CHECKPOINT>"));
    }
}
