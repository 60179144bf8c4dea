//! Snapshots like the paper's figures: each disk drawn with its boundary
//! coloured by `g = a (b + cos alpha)` from blue (its minimum, the head) to
//! red (its maximum, the tail); optionally the water order parameter `u`
//! behind them as a false-colour map with its colour bar, streamlines of the
//! fluid velocity, and a scale bar. Drawn with plotters into an RGB picture;
//! text in DejaVu Sans ([`crate::typeface`]).

use janus::Simulation;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::colormap;
use crate::picture::{Picture, View};
use crate::scene::OutputSpec;
use crate::streamlines::{streamlines, VelocityGrid};
use crate::typeface::{self, FAMILY};

/// Pixels per cell of the grid on which `u` is evaluated.
const FIELD_CELL: usize = 4;
/// Cells of the field evaluated between two progress reports.
const FIELD_CHUNK: usize = 4096;
/// Velocity samples across the picture's width for the streamlines.
const VELOCITY_SAMPLES: usize = 48;
/// Margin around the particles of an automatic view, nm.
const MARGIN: f64 = 4.0;
/// Largest side of a snapshot, pixels: `[output] width` is at most this,
/// and the height at most this and 4 `width` (a taller automatic view is cut
/// at the bottom; a taller fixed `[output] view` is refused with the scene).
/// It bounds a picture's time: the field's cost grows with its pixels
/// times the particles (a 4096-wide picture of 60 particles with `field`
/// and `streamlines` took 35 s on one core, a 2048-wide one 5 s).
pub const MAX_SIDE: usize = 4096;

/// The largest height of a picture `width` pixels wide.
pub fn max_height(width: usize) -> usize {
    (4 * width).min(MAX_SIDE)
}

/// The height, pixels, that shows the world rectangle `f` whole in a
/// picture `width` pixels wide (before [`max_height`]).
pub fn full_height(width: usize, f: &[f64; 4]) -> f64 {
    (f[3] - f[2]) * (width as f64 / (f[1] - f[0]))
}

/// The world rectangle `[xmin, xmax, ymin, ymax]` shown: the scene's, or the
/// particles' bounding box with a margin.
pub fn frame(sim: &Simulation, spec: &OutputSpec) -> [f64; 4] {
    if let Some(v) = spec.view {
        return v;
    }
    let d = sim.disks();
    let mut f = [
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    ];
    for i in 0..d.len() {
        let r = d.radius[i] + MARGIN;
        f = [
            f[0].min(d.x[i] - r),
            f[1].max(d.x[i] + r),
            f[2].min(d.y[i] - r),
            f[3].max(d.y[i] + r),
        ];
    }
    f
}

/// The picture of the current state of `sim`, `label` in the top-left corner,
/// and, in pictures at least [`LEGEND_WIDTH`] wide, a scale bar (bottom
/// left) and, with the field, its colour bar (bottom right, [`colour_bar`]).
/// `progress` is told the fraction of the field evaluated so far (the
/// picture's slow part), after every [`FIELD_CHUNK`] cells.
pub fn snapshot(
    sim: &mut Simulation,
    spec: &OutputSpec,
    label: &str,
    progress: &mut dyn FnMut(f64),
) -> Result<Picture, String> {
    typeface::register();
    let f = frame(sim, spec);
    let width = spec.width;
    let scale = width as f64 / (f[1] - f[0]);
    let height = (full_height(width, &f).round() as usize).clamp(16, max_height(width));
    let view = View {
        xmin: f[0],
        ymax: f[3],
        scale,
    };
    let mut picture = Picture::new(width, height, [255, 255, 255]);
    let u_max = match spec.field {
        true => Some(paint_order_parameter(sim, &view, &mut picture, progress)?),
        false => None,
    };
    let lines = match spec.streamlines {
        true => streamlines(&VelocityGrid::sample(
            sim,
            &view,
            width,
            height,
            VELOCITY_SAMPLES,
        )?),
        false => Vec::new(),
    };
    let e = |e: DrawingAreaErrorKind<_>| format!("snapshot: {e}");
    let font = text_size(width);
    {
        let root = BitMapBackend::with_buffer(&mut picture.rgb, (width as u32, height as u32))
            .into_drawing_area();
        let at = |p: [f64; 2]| (p[0].round() as i32, p[1].round() as i32);
        for line in &lines {
            let pixels = line.iter().map(|p| at(view.pixel(p[0], p[1])));
            let path = PathElement::new(pixels.collect::<Vec<_>>(), RGBColor(110, 110, 110));
            root.draw(&path).map_err(e)?;
        }
        draw_particles(sim, &view, &root).map_err(e)?;
        let text = |s: &str, x: i32, y: i32| Text::new(s.to_owned(), (x, y), (FAMILY, font));
        root.draw(&text(label, 6, 6)).map_err(e)?;
        if width >= LEGEND_WIDTH && height >= LEGEND_HEIGHT {
            draw_scale_bar(&root, &view, font).map_err(e)?;
            if let Some(u_max) = u_max {
                draw_colour_bar(&root, u_max, font).map_err(e)?;
            }
        }
        root.present().map_err(e)?;
    }
    Ok(picture)
}

/// Smallest width and height, pixels, of a picture with a scale bar and a
/// colour bar.
pub const LEGEND_WIDTH: usize = 200;
pub const LEGEND_HEIGHT: usize = 120;
/// Colours of the particles' insides, of the legends' boxes.
const INSIDE: RGBColor = RGBColor(235, 235, 235);

/// The text size, pixels, of a picture `width` pixels wide: 15 at the
/// default 640, from 11 to 40.
fn text_size(width: usize) -> f64 {
    (width as f64 / 42.0).clamp(11.0, 40.0)
}

/// The rectangle `[x0, x1) x [y0, y1)` (pixels) of the colour bar of `u` in
/// a `width x height` picture: in the bottom-right corner, a third of the
/// width long; column `x0 + k` shows `u = (2 (k + 1/2) / (x1 - x0) - 1)
/// u_max`, `u_max` the largest `|u|` in the picture.
pub fn colour_bar(width: usize, height: usize) -> [usize; 4] {
    let t = text_size(width) as usize;
    let (len, thick) = (width / 3, t);
    let x1 = width - 2 * t;
    let y1 = height - 2 * t - t / 2;
    [x1 - len, y1 - thick, x1, y1]
}

/// The colour bar of `u` ([`colour_bar`]) on a white box, labelled `-u_max`,
/// `0`, `u_max` below and `u` to its left.
fn draw_colour_bar<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    u_max: f64,
    font: f64,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (w, h) = root.dim_in_pixel();
    let [x0, y0, x1, y1] = colour_bar(w as usize, h as usize).map(|v| v as i32);
    let t = font as i32;
    let frame = [(x0 - 2 * t, y0 - t / 2), (x1 + t, y1 + 2 * t - t / 4)];
    root.draw(&Rectangle::new(frame, WHITE.mix(0.85).filled()))?;
    let len = (x1 - x0) as f64;
    for k in 0..x1 - x0 {
        let u = (2.0 * (k as f64 + 0.5) / len - 1.0) * u_max;
        let [r, g, b] = colormap::order_parameter(u, u_max, FIELD_FADE);
        let column = [(x0 + k, y0), (x0 + k + 1, y1)];
        root.draw(&Rectangle::new(column, RGBColor(r, g, b).filled()))?;
    }
    root.draw(&Rectangle::new([(x0, y0), (x1, y1)], BLACK))?;
    let style = TextStyle::from((FAMILY, font).into_font());
    let below = style.pos(Pos::new(HPos::Center, VPos::Top));
    for (s, x) in [(-u_max, x0), (0.0, (x0 + x1) / 2), (u_max, x1)] {
        root.draw(&Text::new(format!("{s:.2}"), (x, y1 + 3), below.clone()))?;
    }
    let left = style.pos(Pos::new(HPos::Right, VPos::Center));
    root.draw(&Text::new("u", (x0 - t / 2, (y0 + y1) / 2), left))
}

/// A scale bar in the bottom-left corner: a length of 1, 2 or 5 times a
/// power of ten nm, the one closest to a fifth of the picture's width,
/// labelled with it.
fn draw_scale_bar<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    view: &View,
    font: f64,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (w, h) = root.dim_in_pixel();
    let nm = scale_length(0.2 * w as f64 / view.scale);
    let (t, len) = (font as i32, (nm * view.scale).round() as i32);
    let (x0, y1) = (2 * t, h as i32 - 2 * t);
    let frame = [
        (x0 - t / 2, y1 - 2 * t - t / 2),
        (x0 + len + t / 2, y1 + t / 2),
    ];
    root.draw(&Rectangle::new(frame, WHITE.mix(0.85).filled()))?;
    root.draw(&Rectangle::new(
        [(x0, y1 - t / 3), (x0 + len, y1)],
        BLACK.filled(),
    ))?;
    let style =
        TextStyle::from((FAMILY, font).into_font()).pos(Pos::new(HPos::Center, VPos::Bottom));
    root.draw(&Text::new(
        format!("{nm} nm"),
        (x0 + len / 2, y1 - t / 2),
        style,
    ))
}

/// The length of 1, 2 or 5 times a power of ten closest to `target > 0`
/// (by ratio).
pub fn scale_length(target: f64) -> f64 {
    let power = 10f64.powf(target.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .map(|m| m * power)
        .into_iter()
        .min_by(|a, b| (a / target).ln().abs().total_cmp(&(b / target).ln().abs()))
        .unwrap_or(power)
}

/// Segments of the boundary ring of a disk.
const RING_SEGMENTS: usize = 72;

/// The disks, their boundaries coloured by `g`: a ring of [`RING_SEGMENTS`]
/// quadrilaterals, each the colour of `g` at its middle angle.
fn draw_particles<DB: DrawingBackend>(
    sim: &Simulation,
    view: &View,
    root: &DrawingArea<DB, Shift>,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let d = sim.disks();
    for i in 0..d.len() {
        let [cx, cy] = view.pixel(d.x[i], d.y[i]);
        let r = d.radius[i] * view.scale;
        let theta = d.theta[i];
        let at = |rho: f64, a: f64| {
            // screen y grows downwards: counter-clockwise on screen is -y
            (
                (cx + rho * a.cos()).round() as i32,
                (cy - rho * a.sin()).round() as i32,
            )
        };
        root.draw(&Circle::new(
            at(0.0, 0.0),
            r.round() as i32,
            INSIDE.filled(),
        ))?;
        let r_in = (0.72 * r).min(r - 1.5);
        let step = std::f64::consts::TAU / RING_SEGMENTS as f64;
        for k in 0..RING_SEGMENTS {
            let (a0, a1) = (k as f64 * step, (k + 1) as f64 * step);
            // g = a (b + cos alpha) runs from a (b - 1) to a (b + 1) whatever b
            let [red, green, blue] =
                colormap::rainbow(0.5 * (1.0 + (0.5 * (a0 + a1) - theta).cos()));
            let quad = vec![at(r_in, a0), at(r, a0), at(r, a1), at(r_in, a1)];
            root.draw(&Polygon::new(quad, RGBColor(red, green, blue).filled()))?;
        }
    }
    Ok(())
}

/// How far the field's colours are faded towards white, so that particles
/// stand out ([`colormap::order_parameter`]).
pub const FIELD_FADE: f64 = 0.35;

/// `u` on a grid of `FIELD_CELL`-pixel cells whose centres are outside every
/// disk; cells inside stay white. Evaluated [`FIELD_CHUNK`] cells at a time
/// (each value depends on its point only), `progress` told after each.
/// Returns the largest `|u|`, the end of the colour scale.
fn paint_order_parameter(
    sim: &mut Simulation,
    view: &View,
    picture: &mut Picture,
    progress: &mut dyn FnMut(f64),
) -> Result<f64, String> {
    let (nx, ny) = (
        picture.width.div_ceil(FIELD_CELL),
        picture.height.div_ceil(FIELD_CELL),
    );
    let (mut tx, mut ty, mut cells) = (Vec::new(), Vec::new(), Vec::new());
    let d = sim.disks();
    for j in 0..ny {
        for i in 0..nx {
            let (px, py) = (
                i * FIELD_CELL + FIELD_CELL / 2,
                j * FIELD_CELL + FIELD_CELL / 2,
            );
            let [x, y] = view.world(px.min(picture.width - 1), py.min(picture.height - 1));
            let outside = (0..d.len()).all(|k| (x - d.x[k]).hypot(y - d.y[k]) > 1.01 * d.radius[k]);
            if outside {
                tx.push(x);
                ty.push(y);
                cells.push((i, j));
            }
        }
    }
    let mut u = vec![0.0; tx.len()];
    for (k, u) in u.chunks_mut(FIELD_CHUNK).enumerate() {
        let at = k * FIELD_CHUNK..k * FIELD_CHUNK + u.len();
        sim.order_parameter(&tx[at.clone()], &ty[at.clone()], u)
            .map_err(|e| format!("order parameter field: {e}"))?;
        progress(at.end as f64 / tx.len() as f64);
    }
    let scale = u.iter().fold(0.0f64, |m, v| m.max(v.abs())).max(1e-300);
    for (&(i, j), &v) in cells.iter().zip(&u) {
        let c = colormap::order_parameter(v, scale, FIELD_FADE);
        let (x0, y0) = (i * FIELD_CELL, j * FIELD_CELL);
        picture.fill_rect(x0, y0, x0 + FIELD_CELL, y0 + FIELD_CELL, c);
    }
    Ok(scale)
}

#[cfg(test)]
mod tests {
    use super::*;
    use janus::flow::Flow;
    use janus::simulation::{Options, Particles};
    use janus::Params;

    /// An automatic view taller than the bound is cut at the bottom: the
    /// picture is never more than [`MAX_SIDE`] (or 4 `width`) tall.
    #[test]
    fn pictures_are_at_most_the_largest_side() {
        let (x, y, theta, b, radius) = ([0.0, 0.0], [0.0, 500.0], [0.0; 2], [1.0; 2], [1.25; 2]);
        let particles = Particles {
            x: &x,
            y: &y,
            theta: &theta,
            b: &b,
            radius: &radius,
        };
        let mut sim =
            Simulation::new(Params::default(), Options::default(), Flow::None, particles).unwrap();
        let spec = |width| OutputSpec {
            dir: None,
            every: 1,
            snapshots: 0,
            field: false,
            streamlines: false,
            vesicle: false,
            width,
            view: None,
        };
        // the frame is 10.5 x 510.5 nm: 48.6 times as tall as wide
        for (width, height) in [(64, 256), (1024, 4096), (MAX_SIDE, MAX_SIDE)] {
            let canvas = snapshot(&mut sim, &spec(width), "tall", &mut |_| {}).unwrap();
            assert_eq!((canvas.width, canvas.height), (width, height));
        }
        assert_eq!(max_height(640), 2560);
    }
}
