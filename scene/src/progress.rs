//! Progress on stderr: the step, simulated time, free energy and an estimate
//! of the time left from the mean wall time of the steps taken so far, at
//! most one line every few seconds (and one at the end); and, for a picture
//! that takes longer than that, how far its drawing is ([`Drawing`]).

use std::time::{Duration, Instant};

/// Minimum wall time between two progress lines.
const INTERVAL: Duration = Duration::from_secs(5);

pub struct Progress {
    name: String,
    start: Instant,
    last: Option<Instant>,
    first_step: u64,
    total: u64,
    quiet: bool,
}

/// `h:mm:ss` or `m:ss`.
pub fn clock(seconds: f64) -> String {
    let s = seconds.max(0.0).round() as u64;
    match s / 3600 {
        0 => format!("{}:{:02}", s / 60, s % 60),
        h => format!("{h}:{:02}:{:02}", s / 60 % 60, s % 60),
    }
}

impl Progress {
    /// Progress of steps `first_step..total`.
    pub fn new(name: &str, first_step: u64, total: u64, quiet: bool) -> Progress {
        Progress {
            name: name.to_owned(),
            start: Instant::now(),
            last: None,
            first_step,
            total,
            quiet,
        }
    }

    /// Reports reaching `step` at time `t` with free energy `f` (pN).
    pub fn update(&mut self, step: u64, t: f64, f: Option<f64>) {
        let now = Instant::now();
        let due = self.last.is_none_or(|l| now - l >= INTERVAL) || step == self.total;
        if self.quiet || !due {
            return;
        }
        self.last = Some(now);
        let elapsed = (now - self.start).as_secs_f64();
        let done = step - self.first_step;
        let eta = match done {
            0 => "?".to_owned(),
            _ => clock(elapsed / done as f64 * (self.total - step) as f64),
        };
        let energy = f.map_or(String::new(), |f| format!("  F {f:.3} pN"));
        eprintln!(
            "[{}] step {step}/{}  t {t:.1} ns{energy}  elapsed {}  ETA {eta}",
            self.name,
            self.total,
            clock(elapsed)
        );
    }
}

/// Progress of drawing one picture: a line at most every [`INTERVAL`], the
/// first after one interval (a quick picture says nothing).
pub struct Drawing<'a> {
    what: &'a str,
    start: Instant,
    last: Instant,
    quiet: bool,
}

impl<'a> Drawing<'a> {
    /// Progress of drawing `what` (e.g. `"[name] snapshot of step 10"`).
    pub fn new(what: &'a str, quiet: bool) -> Drawing<'a> {
        let now = Instant::now();
        Drawing {
            what,
            start: now,
            last: now,
            quiet,
        }
    }

    /// Reports that the fraction `done` of the picture's field is drawn.
    pub fn update(&mut self, done: f64) {
        let now = Instant::now();
        if self.quiet || now - self.last < INTERVAL {
            return;
        }
        self.last = now;
        let elapsed = (now - self.start).as_secs_f64();
        eprintln!("{}", drawing_line(self.what, done, elapsed));
    }
}

/// The line of [`Drawing::update`].
fn drawing_line(what: &str, done: f64, elapsed: f64) -> String {
    let eta = match done > 0.0 {
        true => clock(elapsed * (1.0 - done) / done),
        false => "?".to_owned(),
    };
    format!(
        "{what}: field {:.0}%  elapsed {}  ETA {eta}",
        100.0 * done,
        clock(elapsed)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clock_format() {
        assert_eq!(clock(59.4), "0:59");
        assert_eq!(clock(61.0), "1:01");
        assert_eq!(clock(3725.0), "1:02:05");
    }

    #[test]
    fn drawing_line_format() {
        assert_eq!(
            drawing_line("[a] snapshot of step 0", 0.25, 10.0),
            "[a] snapshot of step 0: field 25%  elapsed 0:10  ETA 0:30"
        );
        assert!(drawing_line("x", 0.0, 5.0).ends_with("ETA ?"));
    }
}
