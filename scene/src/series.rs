//! The time series of a run: one [`Row`] per output step, written as CSV
//! (`series.csv`, through the `csv` crate) and JSON (`series.json`, one array
//! per column, through `serde_json`). Numbers are
//! printed in Rust's shortest round-trip form, so reading the CSV back (as a
//! resumed run does) gives the same values bit for bit. A missing value (the
//! first row has no solve yet; `E` or `S2~` may be undefined) is an empty CSV
//! field and a JSON `null`.

/// The column names, in order; units in `docs/scenes.md`.
pub const COLUMNS: [&str; 20] = [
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
    "rejected",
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
    /// With the temperature on, the steps since the previous row whose move
    /// the hard core rejected (`janus::Params::contact_gap`); `None` with
    /// it off.
    pub rejected: Option<u64>,
}

/// One value of a row: an integer, a number, or missing.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Value {
    Int(u64),
    Num(f64),
    Missing,
}

impl Value {
    fn num(v: Option<f64>) -> Value {
        v.map_or(Value::Missing, Value::Num)
    }

    fn int(v: Option<usize>) -> Value {
        v.map_or(Value::Missing, |v| Value::Int(v as u64))
    }

    /// The CSV field: Rust's shortest round-trip form, empty when missing.
    fn text(self) -> String {
        match self {
            Value::Int(v) => v.to_string(),
            Value::Num(v) => format!("{v}"),
            Value::Missing => String::new(),
        }
    }

    /// The JSON value: `null` when missing (and for a non-finite number,
    /// which JSON cannot hold).
    fn json(self) -> serde_json::Value {
        match self {
            Value::Int(v) => v.into(),
            Value::Num(v) => v.into(),
            Value::Missing => serde_json::Value::Null,
        }
    }
}

impl Row {
    /// The row's values, in the order of [`COLUMNS`].
    fn fields(&self) -> [Value; 20] {
        let num = |v: f64| Value::Num(v);
        [
            Value::Int(self.step),
            num(self.t),
            num(self.f),
            num(self.f_hydrophobic),
            num(self.f_repulsion),
            num(self.s2),
            Value::num(self.s2_local),
            Value::num(self.strain),
            num(self.area_fraction),
            num(self.com[0]),
            num(self.com[1]),
            Value::num(self.vesicle_area),
            Value::num(self.vesicle_length),
            Value::num(self.closest_gap),
            num(self.predicted_error),
            Value::Int(self.points as u64),
            Value::int(self.gmres_hydrophobic),
            Value::int(self.gmres_mobility),
            Value::num(self.step_seconds),
            self.rejected.map_or(Value::Missing, Value::Int),
        ]
    }

    /// A CSV record of [`to_csv`].
    fn from_record(f: &csv::StringRecord) -> Option<Row> {
        if f.len() != COLUMNS.len() && f.len() != COLUMNS_BEFORE_REJECTED {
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
            t: num(&f[1])?,
            f: num(&f[2])?,
            f_hydrophobic: num(&f[3])?,
            f_repulsion: num(&f[4])?,
            s2: num(&f[5])?,
            s2_local: opt(&f[6])?,
            strain: opt(&f[7])?,
            area_fraction: num(&f[8])?,
            com: [num(&f[9])?, num(&f[10])?],
            vesicle_area: opt(&f[11])?,
            vesicle_length: opt(&f[12])?,
            closest_gap: opt(&f[13])?,
            predicted_error: num(&f[14])?,
            points: f[15].parse().ok()?,
            gmres_hydrophobic: int(&f[16])?,
            gmres_mobility: int(&f[17])?,
            step_seconds: opt(&f[18])?,
            rejected: match f.get(19) {
                Some(v) => int(v)?.map(|v| v as u64),
                None => None,
            },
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
            rejected: None,
        }
    }
}

/// The series as CSV (the `csv` crate's writer), with a header line.
pub fn to_csv(rows: &[Row]) -> Result<String, String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let e = |e: csv::Error| format!("series.csv: {e}");
    w.write_record(COLUMNS).map_err(e)?;
    for r in rows {
        w.write_record(r.fields().map(Value::text)).map_err(e)?;
    }
    let bytes = w.into_inner().map_err(|e| format!("series.csv: {e}"))?;
    String::from_utf8(bytes).map_err(|e| format!("series.csv: {e}"))
}

/// The records of a CSV text, every line one (lengths checked by the
/// caller), with the line each starts on.
fn records(text: &str) -> impl Iterator<Item = (u64, Option<csv::StringRecord>)> + '_ {
    let reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(text.as_bytes());
    reader.into_records().map(|r| match r {
        Ok(r) => (r.position().map_or(0, |p| p.line()), Some(r)),
        Err(e) => (e.position().map_or(0, |p| p.line()), None),
    })
}

/// The columns before `rejected` was added: a series written then is read
/// with `rejected` missing (a run from before the hard core resumes).
const COLUMNS_BEFORE_REJECTED: usize = 19;

/// Whether `record` is the header line of [`to_csv`] (or of the series
/// before the `rejected` column).
fn is_header(record: Option<(u64, Option<csv::StringRecord>)>) -> bool {
    record.and_then(|(_, r)| r).is_some_and(|r| {
        r.iter().eq(COLUMNS)
            || r.iter()
                .eq(COLUMNS[..COLUMNS_BEFORE_REJECTED].iter().copied())
    })
}

/// Reads a series written by [`to_csv`]; `None` if it is not one.
pub fn from_csv(text: &str) -> Option<Vec<Row>> {
    let mut records = records(text);
    if !is_header(records.next()) {
        return None;
    }
    records.map(|(_, r)| Row::from_record(&r?)).collect()
}

/// The rows of a series written by [`to_csv`] up to the row of `step` at
/// time `t`, for a run resumed from its checkpoint there. What follows that
/// row is not read (the rows of an interrupted run after its checkpoint, a
/// last line cut short). The error says what is wrong: not this format, a
/// line before that row that is not a row, no row at `step` with time `t`
/// (a cut series, or another run's).
pub fn rows_up_to(text: &str, step: u64, t: f64) -> Result<Vec<Row>, String> {
    let mut records = records(text);
    if !is_header(records.next()) {
        return Err("not a series of this runner's format (an older version's?)".into());
    }
    let mut rows = Vec::new();
    for (line, record) in records {
        if rows.last().is_some_and(|r: &Row| r.step == step) {
            break;
        }
        let row = record
            .as_ref()
            .and_then(Row::from_record)
            .ok_or(format!("line {line}: not a row of this runner's series"))?;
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

/// The series as JSON (`serde_json`, pretty-printed):
/// `{"scene": name, "columns": {column: [values]}}`, columns in the order of
/// [`COLUMNS`], `null` for missing values.
pub fn to_json(name: &str, rows: &[Row]) -> String {
    let fields: Vec<_> = rows.iter().map(Row::fields).collect();
    let columns: serde_json::Map<String, serde_json::Value> = COLUMNS
        .iter()
        .enumerate()
        .map(|(c, column)| {
            let values = fields.iter().map(|f| f[c].json()).collect();
            (column.to_string(), serde_json::Value::Array(values))
        })
        .collect();
    let doc = serde_json::json!({ "scene": name, "columns": columns });
    format!("{doc:#}\n")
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
            rejected: Some(3),
        }
    }

    #[test]
    fn csv_round_trip_is_exact_and_json_has_nulls() {
        let rows = vec![row(0), row(10)];
        let csv = to_csv(&rows).unwrap();
        assert_eq!(from_csv(&csv).unwrap(), rows);
        assert_eq!(
            csv.lines().nth(1).unwrap().split(',').count(),
            COLUMNS.len()
        );
        let json: serde_json::Value = serde_json::from_str(&to_json("a \"b\"", &rows)).unwrap();
        assert_eq!(json["scene"], "a \"b\"");
        let columns = json["columns"].as_object().unwrap();
        assert!(columns.keys().eq(COLUMNS));
        assert_eq!(columns["S2_local"], serde_json::json!([null, null]));
        assert_eq!(columns["t"][1].as_f64(), Some(0.1 + 0.2));
        assert_eq!(columns["E"][0].as_f64(), Some(1e-17));
        assert_eq!(columns["step"], serde_json::json!([0, 10]));
        assert!(from_csv("x,y\n1,2\n").is_none());
    }

    /// A series written before the `rejected` column (19 columns) is read,
    /// `rejected` missing, so that a run from then resumes.
    #[test]
    fn a_series_without_the_rejected_column_is_read() {
        let rows = vec![row(0), row(10)];
        let csv = to_csv(&rows).unwrap();
        let old: String = csv
            .lines()
            .map(|l| format!("{}\n", &l[..l.rfind(',').unwrap()]))
            .collect();
        assert_eq!(old.lines().nth(1).unwrap().split(',').count(), 19);
        let read = from_csv(&old).unwrap();
        let want: Vec<Row> = rows
            .iter()
            .map(|r| Row {
                rejected: None,
                ..*r
            })
            .collect();
        assert_eq!(read, want);
        assert_eq!(rows_up_to(&old, 10, rows[1].t).unwrap(), want);
    }

    #[test]
    fn a_resume_reads_the_rows_up_to_its_checkpoint() {
        let rows = vec![row(0), row(10), row(20)];
        let csv = to_csv(&rows).unwrap();
        let t = rows[0].t;
        assert_eq!(rows_up_to(&csv, 20, t).unwrap(), rows);
        // what follows the checkpoint's row is not read: a row cut short
        let cut = &csv[..csv.len() - 9];
        assert_eq!(rows_up_to(cut, 10, t).unwrap(), rows[..2]);
        let e = rows_up_to(cut, 20, t).unwrap_err();
        assert_eq!(e, "line 4: not a row of this runner's series");
        let e = rows_up_to(&to_csv(&rows[..2]).unwrap(), 20, t).unwrap_err();
        assert!(
            e.starts_with("it ends at step 10, before the checkpoint's step 20"),
            "{e}"
        );
        let e = rows_up_to(&to_csv(&[]).unwrap(), 20, t).unwrap_err();
        assert!(e.starts_with("it ends at step (none)"), "{e}");
        let e = rows_up_to(&csv, 20, 1.5).unwrap_err();
        assert!(e.ends_with("another run's series"), "{e}");
        assert!(rows_up_to("x,y\n1,2\n", 0, t).is_err());
    }
}
