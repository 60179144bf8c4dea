//! The command line: `scene [SCENE.toml] [--out DIR] [--resume CHECKPOINT]
//! [--quiet]`. Without a scene file it runs the embedded default scene
//! (`scenes/default.toml`); with `--resume` and no scene file, the scene
//! stored in the checkpoint.

use std::path::PathBuf;

use crate::checkpoint::Checkpoint;
use crate::input_file::{read_text, MAX_SCENE_BYTES};
use crate::parse::parse_scene;
use crate::run::{prepare, run_prepared, Job};

/// The default scene, embedded so that the runner works from any folder.
pub const DEFAULT_SCENE: &str = include_str!("../../scenes/default.toml");

const USAGE: &str =
    "usage: scene [SCENE.toml] [--out DIR] [--resume CHECKPOINT] [--steps N] [--quiet]
  SCENE.toml  scene file (default: the embedded 60-particle relaxation, scenes/default.toml)
  --out DIR   output folder (default: [output] dir, else out/<scene name>)
  --resume F  continue the run stored in checkpoint F to the scene's last step
  --steps N   stop at step N instead of the scene's [run] steps (a shortened run)
  --quiet     no progress lines on stderr";

/// Parsed arguments.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Args {
    pub scene: Option<PathBuf>,
    pub out: Option<PathBuf>,
    pub resume: Option<PathBuf>,
    pub steps: Option<u64>,
    pub quiet: bool,
}

/// Parses the arguments after the program name.
pub fn parse_args(args: &[String]) -> Result<Args, String> {
    let mut a = Args::default();
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        let mut value = |flag: &str| {
            it.next()
                .map(PathBuf::from)
                .ok_or(format!("{flag} needs a value\n{USAGE}"))
        };
        match arg.as_str() {
            "--out" => a.out = Some(value("--out")?),
            "--resume" => a.resume = Some(value("--resume")?),
            "--steps" => {
                let v = value("--steps")?;
                let n = v
                    .to_str()
                    .and_then(|s| s.parse::<u64>().ok())
                    .filter(|&n| n > 0);
                a.steps = Some(n.ok_or(format!(
                    "--steps needs a positive integer, found {}",
                    v.display()
                ))?);
            }
            "--quiet" => a.quiet = true,
            "-h" | "--help" => return Err(USAGE.to_owned()),
            flag if flag.starts_with('-') => return Err(format!("unknown option {flag}\n{USAGE}")),
            file if a.scene.is_none() => a.scene = Some(PathBuf::from(file)),
            extra => return Err(format!("unexpected argument {extra}\n{USAGE}")),
        }
    }
    Ok(a)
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
            read_text(path, MAX_SCENE_BYTES, "scene")?,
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

/// The runner's `main`: returns the process exit code: 0 done, 1 the run
/// failed (after it began: a step, a file), 2 nothing ran (bad arguments,
/// scene, checkpoint, or a scene the kernel cannot set up).
pub fn main(args: &[String]) -> i32 {
    let job = match parse_args(args).and_then(|a| job(&a)) {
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
