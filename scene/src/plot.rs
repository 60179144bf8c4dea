//! Line plots: a frame, "nice" ticks (1, 2 or 5 times a power of ten)
//! labelled on both axes, axis titles, and one polyline a series (with a
//! legend when the series are named).

use crate::font::{draw_text, draw_text_up, text_width};
use crate::raster::{Canvas, Rgb, BLACK, WHITE};

const WIDTH: usize = 640;
const HEIGHT_PX: usize = 420;
const LEFT: usize = 90;
const RIGHT: usize = 20;
const TOP: usize = 36;
const BOTTOM: usize = 56;
const CURVE: Rgb = [30, 70, 180];
/// Colours of further series, after [`CURVE`].
const PALETTE: [Rgb; 6] = [
    CURVE,
    [200, 60, 40],
    [40, 150, 60],
    [150, 60, 170],
    [220, 140, 20],
    [60, 160, 170],
];
const GRID: Rgb = [225, 225, 225];

/// Tick positions covering `[lo, hi]` with about `target` intervals, and the
/// decimals their labels need.
pub fn ticks(lo: f64, hi: f64, target: usize) -> (Vec<f64>, usize) {
    let raw = (hi - lo) / target as f64;
    let power = 10f64.powf(raw.log10().floor());
    // the 1-2-5 step whose interval count is closest to the target
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * power)
        .min_by(|a, b| {
            let miss = |s: f64| ((hi - lo) / s - target as f64).abs();
            miss(*a).total_cmp(&miss(*b))
        })
        .unwrap_or(power);
    let first = (lo / step).ceil() as i64;
    let last = (hi / step).floor() as i64;
    let decimals = (-step.log10().floor()).max(0.0) as usize;
    ((first..=last).map(|k| k as f64 * step).collect(), decimals)
}

/// The range shown for values `v`: their extent, widened when flat.
fn range(v: impl Iterator<Item = f64> + Clone) -> (f64, f64) {
    let lo = v.clone().fold(f64::INFINITY, f64::min);
    let hi = v.fold(f64::NEG_INFINITY, f64::max);
    if !lo.is_finite() || !hi.is_finite() {
        return (0.0, 1.0);
    }
    let pad = if hi > lo {
        0.05 * (hi - lo)
    } else {
        0.5 * lo.abs().max(1.0)
    };
    (lo - pad, hi + pad)
}

/// A plot of `points` (finite ones only) with title and axis labels.
pub fn line_plot(title: &str, xlabel: &str, ylabel: &str, points: &[[f64; 2]]) -> Canvas {
    plot(title, xlabel, ylabel, &[("", points)])
}

/// A plot of several named series (finite points only), each a polyline with
/// markers at its points, with a legend of the names that are not empty.
pub fn plot(title: &str, xlabel: &str, ylabel: &str, series: &[(&str, &[[f64; 2]])]) -> Canvas {
    let finite: Vec<Vec<[f64; 2]>> = series
        .iter()
        .map(|(_, points)| {
            points
                .iter()
                .copied()
                .filter(|p| p[0].is_finite() && p[1].is_finite())
                .collect()
        })
        .collect();
    let all = || finite.iter().flatten();
    let (x0, x1) = range(all().map(|p| p[0]));
    let (y0, y1) = range(all().map(|p| p[1]));
    let mut c = Canvas::new(WIDTH, HEIGHT_PX, WHITE);
    let (pw, ph) = (
        (WIDTH - LEFT - RIGHT) as f64,
        (HEIGHT_PX - TOP - BOTTOM) as f64,
    );
    let px = |x: f64| LEFT as f64 + (x - x0) / (x1 - x0) * pw;
    let py = |y: f64| TOP as f64 + (y1 - y) / (y1 - y0) * ph;
    let (xt, xd) = ticks(x0, x1, 6);
    let (yt, yd) = ticks(y0, y1, 5);
    for &t in &xt {
        let x = px(t);
        c.line([x, TOP as f64], [x, (TOP as f64) + ph], 1.0, GRID);
        c.line([x, TOP as f64 + ph], [x, TOP as f64 + ph + 5.0], 1.0, BLACK);
        let label = format!("{t:.xd$}");
        let w = text_width(&label, 1) as f64;
        draw_text(
            &mut c,
            (x - 0.5 * w) as i64,
            (TOP as f64 + ph + 9.0) as i64,
            &label,
            1,
            BLACK,
        );
    }
    for &t in &yt {
        let y = py(t);
        c.line([LEFT as f64, y], [LEFT as f64 + pw, y], 1.0, GRID);
        c.line([LEFT as f64 - 5.0, y], [LEFT as f64, y], 1.0, BLACK);
        let label = format!("{t:.yd$}");
        let w = text_width(&label, 1) as i64;
        draw_text(
            &mut c,
            LEFT as i64 - 9 - w,
            (y - 3.5) as i64,
            &label,
            1,
            BLACK,
        );
    }
    let (l, r, t, b) = (LEFT as f64, LEFT as f64 + pw, TOP as f64, TOP as f64 + ph);
    c.polyline(&[[l, t], [r, t], [r, b], [l, b], [l, t]], 1.0, BLACK);
    for (k, pts) in finite.iter().enumerate() {
        let colour = PALETTE[k % PALETTE.len()];
        let curve: Vec<[f64; 2]> = pts.iter().map(|p| [px(p[0]), py(p[1])]).collect();
        c.polyline(&curve, 2.0, colour);
        if curve.len() == 1 || series.len() > 1 {
            for p in &curve {
                c.disk(p[0], p[1], 3.0, colour);
            }
        }
        let name = series[k].0;
        if !name.is_empty() {
            let y = t + 14.0 + 14.0 * k as f64;
            c.line([r - 150.0, y], [r - 130.0, y], 2.0, colour);
            draw_text(&mut c, (r - 124.0) as i64, (y - 3.5) as i64, name, 1, BLACK);
        }
    }
    let tw = text_width(title, 2) as i64;
    draw_text(&mut c, (WIDTH as i64 - tw) / 2, 10, title, 2, BLACK);
    let xw = text_width(xlabel, 1) as f64;
    draw_text(
        &mut c,
        (l + 0.5 * pw - 0.5 * xw) as i64,
        (HEIGHT_PX - 20) as i64,
        xlabel,
        1,
        BLACK,
    );
    let yw = text_width(ylabel, 1) as f64;
    draw_text_up(
        &mut c,
        12,
        (t + 0.5 * ph - 0.5 * yw) as i64,
        ylabel,
        1,
        BLACK,
    );
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nice_ticks() {
        let (t, d) = ticks(0.0, 60.0, 6);
        assert_eq!(t, vec![0.0, 10.0, 20.0, 30.0, 40.0, 50.0, 60.0]);
        assert_eq!(d, 0);
        // range 0.74 over 5 intervals: step 0.1 gives 7.4, 0.2 gives 3.7
        let (t, d) = ticks(0.23, 0.97, 5);
        assert_eq!(d, 1);
        assert_eq!(t.len(), 3);
        assert!((t[0] - 0.4).abs() < 1e-15 && (t[2] - 0.8).abs() < 1e-15);
        // range 103: step 20 (5.2 intervals), not 50 (2.1)
        let (t, _) = ticks(35.0, 138.0, 5);
        assert_eq!(t, vec![40.0, 60.0, 80.0, 100.0, 120.0]);
    }
}
