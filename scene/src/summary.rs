//! The numbers of a finished run that `docs/reproduction.md` compares with
//! the paper: the final free energy per particle (kBT/nm), order, strain and
//! area fraction, and for a shear flow the assembly viscosity
//! `mu_asm = gdot mu / E'` (eq. mu_asm) with `E'` the slope of a least-squares
//! line through `E(t)` over the whole run; the closest gap of the run and
//! the accuracy model's largest error estimate; with the temperature on,
//! the steps whose move the hard core rejected (`null` without it, or when
//! a row's count is not known: a resume without the earlier series).
//! Written as `summary.json`.

use janus::diagnostics::viscosity::linear_fit;

use crate::output::KBT_PER_NM;
use crate::scene::{FlowSpec, Scene};
use crate::series::Row;

/// The run's summary as JSON (`serde_json`, pretty-printed, keys in the
/// order below; `null` where a number is undefined; a strain
/// that does not grow gives `mu_asm = null` with `strain_rate <= 0`, the
/// paper's "effectively infinite" viscosity).
pub fn summary_json(scene: &Scene, particles: usize, rows: &[Row]) -> String {
    let last = rows.last();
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
    let count = |v: Option<u64>| serde_json::Value::from(v);
    let num = |v: Option<f64>| serde_json::Value::from(v.filter(|v| v.is_finite()));
    let doc = serde_json::json!({
        "scene": scene.name,
        "steps": count(last.map(|r| r.step)),
        "t": num(last.map(|r| r.t)),
        "particles": particles,
        "F": num(last.map(|r| r.f)),
        "F_per_particle_kBT_per_nm": num(last.map(|r| r.f / particles as f64 / KBT_PER_NM)),
        "S2": num(last.map(|r| r.s2)),
        "S2_local": num(last.and_then(|r| r.s2_local)),
        "E": num(last.and_then(|r| r.strain)),
        "area_fraction": num(last.map(|r| r.area_fraction)),
        "strain_rate": num(slope),
        "mu_asm": num(mu_asm),
        "closest_gap_min": num(rows.iter().filter_map(|r| r.closest_gap).reduce(f64::min)),
        "predicted_error_max": num(rows.iter().map(|r| r.predicted_error).reduce(f64::max)),
        "rejected_steps": count(rows.iter().map(|r| r.rejected).sum::<Option<u64>>()),
    });
    format!("{doc:#}\n")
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
        let doc: serde_json::Value = serde_json::from_str(&json).unwrap();
        let keys = [
            "scene",
            "steps",
            "t",
            "particles",
            "F",
            "F_per_particle_kBT_per_nm",
            "S2",
            "S2_local",
            "E",
            "area_fraction",
            "strain_rate",
            "mu_asm",
            "closest_gap_min",
            "predicted_error_max",
            "rejected_steps",
        ];
        assert!(doc.as_object().unwrap().keys().eq(keys), "{json}");
        // no temperature: no count; with it, the rows' counts summed
        assert_eq!(doc["rejected_steps"], serde_json::Value::Null);
        let thermal = |k: u64| Row {
            rejected: Some(k + 1),
            ..row(k)
        };
        let json = summary_json(&scene, 2, &[thermal(0), thermal(1), thermal(2)]);
        let counted: serde_json::Value = serde_json::from_str(&json).unwrap();
        assert_eq!(counted["rejected_steps"], 6);
        let unknown = Row {
            rejected: None,
            ..thermal(0)
        };
        let json = summary_json(&scene, 2, &[unknown, thermal(1), thermal(2)]);
        let resumed: serde_json::Value = serde_json::from_str(&json).unwrap();
        assert_eq!(resumed["rejected_steps"], serde_json::Value::Null);
        // E' = 0.002 / ns, mu_asm = 0.1 * 1 / 0.002 = 50 mPa s; F = 41.14 pN
        // over 2 particles is 5 kBT/nm
        let f = doc["F_per_particle_kBT_per_nm"].as_f64().unwrap();
        assert!((f - 5.0).abs() < 1e-15, "{json}");
        let mu = doc["mu_asm"].as_f64().unwrap();
        assert!((mu - 50.0).abs() < 1e-9, "{mu}");
        assert!(doc["S2_local"].is_null());
        assert_eq!(doc["steps"], 2);
        assert_eq!(doc["closest_gap_min"].as_f64(), Some(2.0));
        assert_eq!(doc["predicted_error_max"].as_f64(), Some(0.002));
        let quoted = Scene {
            name: "a \"b\"".into(),
            ..scene
        };
        let json = summary_json(&quoted, 2, &[row(0)]);
        let doc: serde_json::Value = serde_json::from_str(&json).unwrap();
        assert_eq!(doc["scene"], "a \"b\"");
    }
}
