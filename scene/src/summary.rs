//! The numbers of a finished run that `docs/reproduction.md` compares with
//! the paper: the final free energy per particle (kBT/nm), order, strain and
//! area fraction, and for a shear flow the assembly viscosity
//! `mu_asm = gdot mu / E'` (eq. mu_asm) with `E'` the slope of a least-squares
//! line through `E(t)` over the whole run; the closest gap of the run and
//! the accuracy model's largest error estimate. Written as `summary.json`.

use janus::diagnostics::viscosity::linear_fit;

use crate::output::KBT_PER_NM;
use crate::scene::{FlowSpec, Scene};
use crate::series::{json_string, Row};

/// The run's summary as JSON (`null` where a number is undefined; a strain
/// that does not grow gives `mu_asm = null` with `strain_rate <= 0`, the
/// paper's "effectively infinite" viscosity).
pub fn summary_json(scene: &Scene, particles: usize, rows: &[Row]) -> String {
    let last = rows.last();
    let num = |v: Option<f64>| {
        v.filter(|v| v.is_finite())
            .map_or("null".to_owned(), |v| format!("{v}"))
    };
    let (t, e): (Vec<f64>, Vec<f64>) = rows
        .iter()
        .filter_map(|r| r.strain.map(|e| (r.t, e)))
        .unzip();
    let slope = linear_fit(&t, &e).ok().map(|(_, s)| s);
    let mu_asm = match scene.flow {
        FlowSpec::Shear { rate } => slope
            .filter(|&s| s > 0.0)
            .map(|s| rate.abs() * scene.params.mu / s),
        _ => None,
    };
    let fields = [
        ("steps", last.map(|r| r.step as f64)),
        ("t", last.map(|r| r.t)),
        ("particles", Some(particles as f64)),
        ("F", last.map(|r| r.f)),
        (
            "F_per_particle_kBT_per_nm",
            last.map(|r| r.f / particles as f64 / KBT_PER_NM),
        ),
        ("S2", last.map(|r| r.s2)),
        ("S2_local", last.and_then(|r| r.s2_local)),
        ("E", last.and_then(|r| r.strain)),
        ("area_fraction", last.map(|r| r.area_fraction)),
        ("strain_rate", slope),
        ("mu_asm", mu_asm),
        (
            "closest_gap_min",
            rows.iter().filter_map(|r| r.closest_gap).reduce(f64::min),
        ),
        (
            "predicted_error_max",
            rows.iter().map(|r| r.predicted_error).reduce(f64::max),
        ),
    ];
    let body: Vec<String> = fields
        .iter()
        .map(|(k, v)| format!("  \"{k}\": {}", num(*v)))
        .collect();
    format!(
        "{{\n  \"scene\": {},\n{}\n}}\n",
        json_string(&scene.name),
        body.join(",\n")
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::parse::parse_scene;

    #[test]
    fn viscosity_of_a_linear_strain() {
        let scene = parse_scene(
            "s.toml",
            "[particles]\nkind = \"random_box\"\ncount = 2\nwidth = 9\nheight = 9\nb = 1\n\
             [flow]\nkind = \"shear\"\nrate = 0.1\n[run]\nsteps = 4\n",
        )
        .unwrap();
        let row = |k: u64| Row {
            t: k as f64,
            f: 41.14,
            f_hydrophobic: 41.14,
            s2: 1.0,
            strain: Some(0.002 * k as f64),
            area_fraction: 0.5,
            closest_gap: Some(3.0 - 0.5 * k as f64),
            predicted_error: 1e-3 * k as f64,
            ..Row::blank(k)
        };
        let json = summary_json(&scene, 2, &[row(0), row(1), row(2)]);
        // E' = 0.002 / ns, mu_asm = 0.1 * 1 / 0.002 = 50 mPa s; F = 41.14 pN
        // over 2 particles is 5 kBT/nm
        assert!(json.contains("\"F_per_particle_kBT_per_nm\": 5"), "{json}");
        let mu: f64 = json
            .split("\"mu_asm\": ")
            .nth(1)
            .unwrap()
            .split([',', '\n'])
            .next()
            .unwrap()
            .parse()
            .unwrap();
        assert!((mu - 50.0).abs() < 1e-9, "{mu}");
        assert!(json.contains("\"S2_local\": null"));
        assert!(json.contains("\"closest_gap_min\": 2,"), "{json}");
        assert!(json.contains("\"predicted_error_max\": 0.002\n"), "{json}");
        let quoted = Scene {
            name: "a \"b\"".into(),
            ..scene
        };
        let json = summary_json(&quoted, 2, &[row(0)]);
        assert!(
            json.starts_with("{\n  \"scene\": \"a \\\"b\\\"\",\n"),
            "{json}"
        );
    }
}
