//! Progress on stderr. On a terminal, an `indicatif` bar: steps done of the
//! run's, elapsed time and its estimate of the time left, the simulated time
//! and free energy, and while a slow snapshot is drawn how far its field is.
//! Elsewhere (a log file, a pipe: indicatif draws nothing there) a line at
//! most every few seconds (and one at the end) with the same numbers, the
//! time left from the mean wall time of the steps taken so far. Messages of
//! the run go through [`Progress::say`], so that they do not cut the bar.

use std::io::IsTerminal;
use std::time::{Duration, Instant};

use indicatif::{ProgressBar, ProgressStyle};

/// Minimum wall time between two progress lines (and before a picture's
/// first).
const INTERVAL: Duration = Duration::from_secs(5);

/// The bar's layout.
const TEMPLATE: &str = "[{prefix}] {bar:30} step {pos}/{len}  {msg}  elapsed {elapsed}  ETA {eta}";

pub struct Progress {
    name: String,
    /// On a terminal, the bar; `None` writes lines (or nothing when quiet).
    bar: Option<ProgressBar>,
    start: Instant,
    last: Option<Instant>,
    first_step: u64,
    total: u64,
    quiet: bool,
    /// The free energy last reported, as shown.
    energy: String,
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
        let bar = (!quiet && std::io::stderr().is_terminal()).then(|| {
            let style = ProgressStyle::with_template(TEMPLATE)
                .unwrap_or_else(|_| ProgressStyle::default_bar());
            let bar = ProgressBar::new(total).with_style(style);
            bar.set_prefix(name.to_owned());
            bar.set_position(first_step);
            bar.reset_eta();
            bar
        });
        Progress {
            name: name.to_owned(),
            bar,
            start: Instant::now(),
            last: None,
            first_step,
            total,
            quiet,
            energy: String::new(),
        }
    }

    /// Writes `line` on stderr (above the bar on a terminal), quiet or not.
    pub fn say(&self, line: &str) {
        match &self.bar {
            Some(bar) => bar.suspend(|| eprintln!("{line}")),
            None => eprintln!("{line}"),
        }
    }

    /// Reports reaching `step` at time `t`, with the free energy `f` (pN)
    /// when it was evaluated there (the bar keeps showing the last one).
    pub fn update(&mut self, step: u64, t: f64, f: Option<f64>) {
        let energy = f.map_or(String::new(), |f| format!("  F {f:.3} pN"));
        if let Some(bar) = &self.bar {
            if f.is_some() {
                self.energy = energy;
            }
            bar.set_message(format!("t {t:.1} ns{}", self.energy));
            bar.set_position(step);
            if step == self.total {
                bar.finish();
            }
            return;
        }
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
        eprintln!(
            "[{}] step {step}/{}  t {t:.1} ns{energy}  elapsed {}  ETA {eta}",
            self.name,
            self.total,
            clock(elapsed)
        );
    }

    /// The progress of drawing `what` (e.g. `"snapshot of step 10"`).
    pub fn drawing<'a>(&'a self, what: &'a str) -> Drawing<'a> {
        let now = Instant::now();
        Drawing {
            progress: self,
            what,
            start: now,
            last: now,
        }
    }
}

/// Progress of drawing one picture: nothing before [`INTERVAL`] (a quick
/// picture says nothing), then the bar's message or a line at most every
/// [`INTERVAL`].
pub struct Drawing<'a> {
    progress: &'a Progress,
    what: &'a str,
    start: Instant,
    last: Instant,
}

impl Drawing<'_> {
    /// Reports that the fraction `done` of the picture's field is drawn.
    pub fn update(&mut self, done: f64) {
        let now = Instant::now();
        if self.progress.quiet || now - self.last < INTERVAL {
            return;
        }
        let line = drawing_line(self.what, done, (now - self.start).as_secs_f64());
        match &self.progress.bar {
            Some(bar) => bar.set_message(line),
            None => {
                self.last = now;
                eprintln!("[{}] {line}", self.progress.name);
            }
        }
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
            drawing_line("snapshot of step 0", 0.25, 10.0),
            "snapshot of step 0: field 25%  elapsed 0:10  ETA 0:30"
        );
        assert!(drawing_line("x", 0.0, 5.0).ends_with("ETA ?"));
        // the bar's layout is one indicatif accepts
        assert!(ProgressStyle::with_template(TEMPLATE).is_ok());
    }
}
