//! A kernel error met while setting a scene up (building its particles or
//! its simulation), told as a scene error: `[section] key: message`, the key
//! of the scene the kernel's parameter comes from.

use janus::Error;

use crate::scene::{Initial, Scene};

/// The kernel's parameter names (the start of an error's `what`) and the
/// scene keys they come from.
const KEYS: [(&str, &str); 26] = [
    ("random_box", "[particles] count"),
    ("vesicle", "[particles] count"),
    ("square_lattice", "[particles] spacing"),
    ("width", "[particles] width"),
    ("height", "[particles] height"),
    ("min_gap", "[particles] min_gap"),
    ("gap", "[particles] gap"),
    ("center", "[particles] center"),
    ("spacing", "[particles] spacing"),
    ("theta", "[particles] theta"),
    ("radius", "[particles] radius"),
    ("b", "[particles] b"),
    ("rho", "[physics] rho"),
    ("gamma", "[physics] gamma"),
    ("repulsion_distance", "[physics] rho0"),
    ("repulsion_modulus", "[physics] M"),
    ("mu", "[physics] mu"),
    ("tolerance", "[numerics] tolerance"),
    ("series tolerance", "[numerics] tolerance"),
    ("design gap", "[numerics] design_gap"),
    ("GMRES tol", "[numerics] gmres_tol"),
    ("GMRES restart", "[numerics] restart"),
    ("shear rate", "[flow] rate"),
    ("Taylor-Green", "[flow] amplitude"),
    ("Taylor-Green cell length", "[flow] length"),
    ("rng", "[particles] seed"),
];

/// The scene key the particles come from: `x` of a list, `path` of a
/// checkpoint, `kind` otherwise.
fn particles_key(scene: &Scene) -> &'static str {
    match scene.particles.initial {
        Initial::List { .. } => "[particles] x",
        Initial::Checkpoint { .. } => "[particles] path",
        _ => "[particles] kind",
    }
}

/// The key `e` is about: a parameter by its name (the longest name of
/// [`KEYS`] that starts the error's `what`, as a word), `points` for a point
/// count, and the particles' source for a configuration error (overlap,
/// lengths, coordinates) or any other.
fn key_of(e: &Error, scene: &Scene) -> &'static str {
    let what = match e {
        Error::NonFinite { what, .. }
        | Error::NonPositive { what, .. }
        | Error::InvalidParameter { what } => *what,
        Error::BadPointCount { .. } => return "[numerics] points",
        _ => return particles_key(scene),
    };
    let word = |name: &str| {
        what.strip_prefix(name)
            .is_some_and(|rest| !rest.starts_with(|c: char| c.is_ascii_alphanumeric() || c == '_'))
    };
    KEYS.iter()
        .filter(|(name, _)| word(name))
        .max_by_key(|(name, _)| name.len())
        .map_or_else(|| particles_key(scene), |&(_, key)| key)
}

/// `e`, met in setting `scene` up, as `[section] key: e`.
pub fn scene_error(e: &Error, scene: &Scene) -> String {
    format!("{}: {e}", key_of(e, scene))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parse::parse_scene;

    fn scene(kind: &str) -> Scene {
        let particles = match kind {
            "list" => "kind = \"list\"\nx = [0]\ny = [0]\ntheta = [0]",
            _ => "kind = \"random_box\"\ncount = 2\nwidth = 9\nheight = 9",
        };
        let text = format!(
            "[particles]\n{particles}\nb = 1\n[flow]\nkind = \"taylor_green\"\namplitude = 1\n\
             [run]\nsteps = 1\n"
        );
        parse_scene("s.toml", &text).unwrap()
    }

    #[test]
    fn errors_name_the_scene_key() {
        let (list, the_box) = (scene("list"), scene("random_box"));
        let bad = |what| Error::InvalidParameter { what };
        for (e, s, want) in [
            (Error::Overlap { i: 0, j: 1 }, &list, "[particles] x"),
            (Error::Overlap { i: 0, j: 1 }, &the_box, "[particles] kind"),
            (
                bad("random_box: cannot place"),
                &the_box,
                "[particles] count",
            ),
            (bad("repulsion_modulus must be >= 0"), &list, "[physics] M"),
            (bad("rho / radius must be >= 1e-3"), &list, "[physics] rho"),
            (bad("tolerance unreachable"), &list, "[numerics] tolerance"),
            (bad("Taylor-Green cell length"), &list, "[flow] length"),
            (bad("Taylor-Green parameters"), &the_box, "[flow] amplitude"),
            (
                bad("GMRES tol must be finite"),
                &list,
                "[numerics] gmres_tol",
            ),
            (Error::BadPointCount { n: 7 }, &list, "[numerics] points"),
            (bad("bogus"), &list, "[particles] x"),
        ] {
            assert_eq!(key_of(&e, s), want, "{e}");
        }
        // a name must be a whole word: `gap` is not `gamma`, `b` not `bogus`
        let e = Error::NonPositive {
            what: "gap",
            index: 0,
        };
        assert_eq!(
            scene_error(&e, &list),
            "[particles] gap: gap[0] must be positive"
        );
    }
}
