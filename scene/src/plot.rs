//! Line plots through plotters: axes with ticks and labels, axis titles, a
//! title, one polyline a series (with markers and a legend when the series
//! are named), drawn twice from the same description: into a bitmap (PNG)
//! and as SVG (vector, for papers). Text is DejaVu Sans ([`crate::typeface`]).

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::picture::Picture;
use crate::typeface::{self, FAMILY};

/// Size of a plot, pixels (PNG) or user units (SVG).
pub const WIDTH: u32 = 800;
pub const HEIGHT: u32 = 520;
/// Colours of the series, in order.
const PALETTE: [RGBColor; 6] = [
    RGBColor(30, 70, 180),
    RGBColor(200, 60, 40),
    RGBColor(40, 150, 60),
    RGBColor(150, 60, 170),
    RGBColor(220, 140, 20),
    RGBColor(60, 160, 170),
];

/// A plot as PNG bytes and SVG text.
#[derive(Debug, Clone)]
pub struct Plot {
    pub png: Vec<u8>,
    pub svg: String,
}

/// The range shown for values `v`: their extent and 5 % more each side,
/// widened to `[v - max(|v|, 1) / 2, v + max(|v|, 1) / 2]` when flat and to
/// `[0, 1]` when there is no finite value.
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
pub fn line_plot(
    title: &str,
    xlabel: &str,
    ylabel: &str,
    points: &[[f64; 2]],
) -> Result<Plot, String> {
    plot(title, xlabel, ylabel, &[("", points)])
}

/// A plot of several named series (finite points only), each a polyline,
/// with markers at its points when there are several series (or one point),
/// and a legend of the names that are not empty.
pub fn plot(
    title: &str,
    xlabel: &str,
    ylabel: &str,
    series: &[(&str, &[[f64; 2]])],
) -> Result<Plot, String> {
    typeface::register();
    let finite: Vec<(&str, Vec<(f64, f64)>)> = series
        .iter()
        .map(|(name, points)| {
            let p = points
                .iter()
                .filter(|p| p[0].is_finite() && p[1].is_finite());
            (*name, p.map(|p| (p[0], p[1])).collect())
        })
        .collect();
    let chart = Chart {
        title,
        xlabel,
        ylabel,
        series: &finite,
    };
    let mut bitmap = Picture::new(WIDTH as usize, HEIGHT as usize, [255, 255, 255]);
    {
        let root = BitMapBackend::with_buffer(&mut bitmap.rgb, (WIDTH, HEIGHT));
        chart.draw(root.into_drawing_area())?;
    }
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (WIDTH, HEIGHT));
        chart.draw(root.into_drawing_area())?;
    }
    Ok(Plot {
        png: bitmap.png()?,
        svg,
    })
}

/// What a plot shows, for any plotters backend.
struct Chart<'a> {
    title: &'a str,
    xlabel: &'a str,
    ylabel: &'a str,
    series: &'a [(&'a str, Vec<(f64, f64)>)],
}

impl Chart<'_> {
    fn draw<DB: DrawingBackend>(&self, root: DrawingArea<DB, Shift>) -> Result<(), String> {
        let e = |e: DrawingAreaErrorKind<DB::ErrorType>| format!("plot {}: {e}", self.title);
        root.fill(&WHITE).map_err(e)?;
        let all = || self.series.iter().flat_map(|(_, p)| p.iter());
        let (x0, x1) = range(all().map(|p| p.0));
        let (y0, y1) = range(all().map(|p| p.1));
        let mut chart = ChartBuilder::on(&root)
            .caption(self.title, (FAMILY, 22))
            .margin(16)
            .x_label_area_size(50)
            .y_label_area_size(80)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(e)?;
        chart
            .configure_mesh()
            .x_desc(self.xlabel)
            .y_desc(self.ylabel)
            .label_style((FAMILY, 15))
            .axis_desc_style((FAMILY, 17))
            .light_line_style(RGBColor(240, 240, 240))
            .bold_line_style(RGBColor(215, 215, 215))
            .draw()
            .map_err(e)?;
        let markers = self.series.len() > 1;
        for (k, (name, points)) in self.series.iter().enumerate() {
            let colour = PALETTE[k % PALETTE.len()];
            let curve = chart
                .draw_series(LineSeries::new(
                    points.iter().copied(),
                    colour.stroke_width(2),
                ))
                .map_err(e)?;
            if !name.is_empty() {
                curve.label(*name).legend(move |(x, y)| {
                    PathElement::new([(x, y), (x + 20, y)], colour.stroke_width(2))
                });
            }
            if markers || points.len() == 1 {
                let dots = points.iter().map(|&p| Circle::new(p, 3, colour.filled()));
                chart.draw_series(dots).map_err(e)?;
            }
        }
        if self.series.iter().any(|(name, _)| !name.is_empty()) {
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperRight)
                .label_font((FAMILY, 15))
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .draw()
                .map_err(e)?;
        }
        root.present().map_err(e)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges() {
        assert_eq!(range([0.0, 10.0].into_iter()), (-0.5, 10.5));
        assert_eq!(range([4.0].into_iter()), (2.0, 6.0));
        assert_eq!(range([0.25].into_iter()), (-0.25, 0.75));
        assert_eq!(range(std::iter::empty()), (0.0, 1.0));
    }
}
