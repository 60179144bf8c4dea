//! The scene runner of janus: reads a TOML scene, runs it on the kernel, and
//! writes the time series, particle states and trajectory, snapshots, plots and checkpoints
//! of `docs/scenes.md`. `cargo run --release --example scene` calls
//! [`cli::main`]; the tests call [`run::run`] directly.

pub mod atomic;
pub mod checkpoint;
pub mod cli;
pub mod colormap;
pub mod input_file;
pub mod jitter;
pub mod kernel_error;
pub mod output;
pub mod parse;
pub mod picture;
pub mod plot;
pub mod progress;
pub mod run;
pub mod scene;
pub mod series;
pub mod setup;
pub mod snapshot;
pub mod streamlines;
pub mod summary;
pub mod syntax;
pub mod table;
pub mod trajectory;
pub mod typeface;
