//! The scene runner: `cargo run --release --example scene -- [SCENE.toml]
//! [--out DIR] [--resume CHECKPOINT] [--quiet]`. The runner itself is the
//! `janus-scene` crate (`scene/`); see `docs/scenes.md`.

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    std::process::exit(janus_scene::cli::main(&args));
}
