//! The time series of a run: one [`Row`] per output step, written as CSV
//! (`series.csv`) and JSON (`series.json`, one array per column). Numbers are
//! printed in Rust's shortest round-trip form, so reading the CSV back (as a
//! resumed run does) gives the same values bit for bit. A missing value (the
//! first row has no solve yet; `E` or `S2~` may be undefined) is an empty CSV
//! field and a JSON `null`.

use std::fmt::Write as _;

/// The column names, in order; units in `docs/scenes.md`.
pub const COLUMNS: [&str; 19] = [
    "step",
    "t",
    "F",
    "F_hydrophobic",
    "F_repulsion",
    "S2",
    "S2_local",
    "E",
    "area_fraction",
    "com_x",
    "com_y",
    "vesicle_area",
    "vesicle_length",
    "closest_gap",
    "predicted_error",
    "points",
    "gmres_hydrophobic",
    "gmres_mobility",
    "step_seconds",
];

/// The diagnostics of one output step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Row {
    pub step: u64,
    /// Time, ns.
    pub t: f64,
    /// Free energy, pN (total, hydrophobic, repulsion).
    pub f: f64,
    pub f_hydrophobic: f64,
    pub f_repulsion: f64,
    pub s2: f64,
    pub s2_local: Option<f64>,
    pub strain: Option<f64>,
    pub area_fraction: f64,
    pub com: [f64; 2],
    /// Vesicle area (nm^2) and length (nm), mean of the two leaflets, when
    /// the scene asks for them (`[output] vesicle`).
    pub vesicle_area: Option<f64>,
    pub vesicle_length: Option<f64>,
    /// The smallest surface gap, nm (`None` for one particle), and the
    /// accuracy model's error estimate at it (`janus::accuracy::predicted_error`).
    pub closest_gap: Option<f64>,
    pub predicted_error: f64,
    /// Points per particle `N` (the accuracy knob's refinement may raise it).
    pub points: usize,
    /// GMRES iterations of the two solves of the step that led here.
    pub gmres_hydrophobic: Option<usize>,
    pub gmres_mobility: Option<usize>,
    /// Wall time of that step (with its diagnostics), s.
    pub step_seconds: Option<f64>,
}

impl Row {
    /// The row's values as text, `None` for missing ones.
    fn fields(&self) -> [Option<String>; 19] {
        let num = |v: f64| Some(format!("{v}"));
        let opt = |v: Option<f64>| v.map(|v| format!("{v}"));
        let int = |v: Option<usize>| v.map(|v| v.to_string());
        [
            Some(self.step.to_string()),
            num(self.t),
            num(self.f),
            num(self.f_hydrophobic),
            num(self.f_repulsion),
            num(self.s2),
            opt(self.s2_local),
            opt(self.strain),
            num(self.area_fraction),
            num(self.com[0]),
            num(self.com[1]),
            opt(self.vesicle_area),
            opt(self.vesicle_length),
            opt(self.closest_gap),
            num(self.predicted_error),
            Some(self.points.to_string()),
            int(self.gmres_hydrophobic),
            int(self.gmres_mobility),
            opt(self.step_seconds),
        ]
    }

    /// A CSV line of [`to_csv`].
    fn from_line(line: &str) -> Option<Row> {
        let f: Vec<&str> = line.split(',').collect();
        if f.len() != COLUMNS.len() {
            return None;
        }
        let opt = |s: &str| match s {
            "" => Some(None),
            s => s.parse::<f64>().ok().map(Some),
        };
        let num = |s: &str| s.parse::<f64>().ok();
        let int = |s: &str| match s {
            "" => Some(None),
            s => s.parse::<usize>().ok().map(Some),
        };
        Some(Row {
            step: f[0].parse().ok()?,
            t: num(f[1])?,
            f: num(f[2])?,
            f_hydrophobic: num(f[3])?,
            f_repulsion: num(f[4])?,
            s2: num(f[5])?,
            s2_local: opt(f[6])?,
            strain: opt(f[7])?,
            area_fraction: num(f[8])?,
            com: [num(f[9])?, num(f[10])?],
            vesicle_area: opt(f[11])?,
            vesicle_length: opt(f[12])?,
            closest_gap: opt(f[13])?,
            predicted_error: num(f[14])?,
            points: f[15].parse().ok()?,
            gmres_hydrophobic: int(f[16])?,
            gmres_mobility: int(f[17])?,
            step_seconds: opt(f[18])?,
        })
    }
}

#[cfg(test)]
impl Row {
    /// A row at `step` with zeros and no optional values, for tests to
    /// fill in.
    pub(crate) fn blank(step: u64) -> Row {
        Row {
            step,
            t: 0.0,
            f: 0.0,
            f_hydrophobic: 0.0,
            f_repulsion: 0.0,
            s2: 0.0,
            s2_local: None,
            strain: None,
            area_fraction: 0.0,
            com: [0.0, 0.0],
            vesicle_area: None,
            vesicle_length: None,
            closest_gap: None,
            predicted_error: 0.0,
            points: 16,
            gmres_hydrophobic: None,
            gmres_mobility: None,
            step_seconds: None,
        }
    }
}

/// The series as CSV, with a header line.
pub fn to_csv(rows: &[Row]) -> String {
    let mut out = COLUMNS.join(",");
    out.push('\n');
    for r in rows {
        let f: Vec<String> = r
            .fields()
            .into_iter()
            .map(Option::unwrap_or_default)
            .collect();
        out.push_str(&f.join(","));
        out.push('\n');
    }
    out
}

/// Reads a series written by [`to_csv`]; `None` if it is not one.
pub fn from_csv(text: &str) -> Option<Vec<Row>> {
    let mut lines = text.lines();
    if lines.next()? != COLUMNS.join(",") {
        return None;
    }
    lines.map(Row::from_line).collect()
}

/// The rows of a series written by [`to_csv`] up to the row of `step` at
/// time `t`, for a run resumed from its checkpoint there. What follows that
/// row is not read (the rows of an interrupted run after its checkpoint, a
/// last line cut short). The error says what is wrong: not this format, a
/// line before that row that is not a row, no row at `step` with time `t`
/// (a cut series, or another run's).
pub fn rows_up_to(text: &str, step: u64, t: f64) -> Result<Vec<Row>, String> {
    let mut lines = text.lines();
    if lines.next() != Some(&COLUMNS.join(",")) {
        return Err("not a series of this runner's format (an older version's?)".into());
    }
    let mut rows = Vec::new();
    for (i, line) in lines.enumerate() {
        if rows.last().is_some_and(|r: &Row| r.step == step) {
            break;
        }
        let row = Row::from_line(line)
            .ok_or(format!("line {}: not a row of this runner's series", i + 2))?;
        if row.step > step {
            break;
        }
        rows.push(row);
    }
    match rows.last() {
        Some(r) if r.step == step && r.t.to_bits() == t.to_bits() => Ok(rows),
        Some(r) if r.step == step => Err(format!(
            "its row at step {step} has t = {} ns, the checkpoint t = {t} ns: another run's series",
            r.t
        )),
        last => Err(format!(
            "it ends at step {}, before the checkpoint's step {step}: a cut series, or another run's",
            last.map_or("(none)".to_owned(), |r| r.step.to_string())
        )),
    }
}

/// The series as JSON: `{"scene": name, "columns": {column: [values]}}`.
pub fn to_json(name: &str, rows: &[Row]) -> String {
    let mut out = String::new();
    let _ = write!(
        out,
        "{{\n  \"scene\": {},\n  \"columns\": {{",
        json_string(name)
    );
    let fields: Vec<_> = rows.iter().map(Row::fields).collect();
    for (c, column) in COLUMNS.iter().enumerate() {
        let values: Vec<&str> = fields
            .iter()
            .map(|f| f[c].as_deref().unwrap_or("null"))
            .collect();
        let comma = if c + 1 < COLUMNS.len() { "," } else { "" };
        let _ = write!(out, "\n    \"{column}\": [{}]{comma}", values.join(", "));
    }
    out.push_str("\n  }\n}\n");
    out
}

/// A JSON string literal.
pub(crate) fn json_string(s: &str) -> String {
    let mut out = String::from("\"");
    for ch in s.chars() {
        match ch {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if (c as u32) < 0x20 => {
                let _ = write!(out, "\\u{:04x}", c as u32);
            }
            c => out.push(c),
        }
    }
    out.push('"');
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(step: u64) -> Row {
        Row {
            step,
            t: 0.1 + 0.2,
            f: -12.5,
            f_hydrophobic: -13.0,
            f_repulsion: 0.5,
            s2: 0.25,
            s2_local: None,
            strain: Some(1e-17),
            area_fraction: 0.33,
            com: [1.0 / 3.0, -2.0],
            vesicle_area: Some(150.0),
            vesicle_length: None,
            closest_gap: Some(0.09),
            predicted_error: 2e-3,
            points: 34,
            gmres_hydrophobic: Some(7),
            gmres_mobility: None,
            step_seconds: Some(0.4),
        }
    }

    #[test]
    fn csv_round_trip_is_exact_and_json_has_nulls() {
        let rows = vec![row(0), row(10)];
        let csv = to_csv(&rows);
        assert_eq!(from_csv(&csv).unwrap(), rows);
        assert_eq!(
            csv.lines().nth(1).unwrap().split(',').count(),
            COLUMNS.len()
        );
        let json = to_json("a \"b\"", &rows);
        assert!(json.contains("\"S2_local\": [null, null]"));
        assert!(json.contains("\"scene\": \"a \\\"b\\\"\""));
        assert!(json.contains("\"t\": [0.30000000000000004, 0.30000000000000004]"));
        assert!(from_csv("x,y\n1,2\n").is_none());
    }

    #[test]
    fn a_resume_reads_the_rows_up_to_its_checkpoint() {
        let rows = vec![row(0), row(10), row(20)];
        let csv = to_csv(&rows);
        let t = rows[0].t;
        assert_eq!(rows_up_to(&csv, 20, t).unwrap(), rows);
        // what follows the checkpoint's row is not read: a row cut short
        let cut = &csv[..csv.len() - 9];
        assert_eq!(rows_up_to(cut, 10, t).unwrap(), rows[..2]);
        let e = rows_up_to(cut, 20, t).unwrap_err();
        assert_eq!(e, "line 4: not a row of this runner's series");
        let e = rows_up_to(&to_csv(&rows[..2]), 20, t).unwrap_err();
        assert!(
            e.starts_with("it ends at step 10, before the checkpoint's step 20"),
            "{e}"
        );
        let e = rows_up_to(&to_csv(&[]), 20, t).unwrap_err();
        assert!(e.starts_with("it ends at step (none)"), "{e}");
        let e = rows_up_to(&csv, 20, 1.5).unwrap_err();
        assert!(e.ends_with("another run's series"), "{e}");
        assert!(rows_up_to("x,y\n1,2\n", 0, t).is_err());
    }
}
