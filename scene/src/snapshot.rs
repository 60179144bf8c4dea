//! Snapshots like the paper's figures: each disk drawn with its boundary
//! coloured by `g = a (b + cos alpha)` from blue (its minimum, the head) to
//! red (its maximum, the tail); optionally the water order parameter `u`
//! behind them as a false-colour map, and streamlines of the fluid velocity.

use janus::Simulation;

use crate::colormap;
use crate::font::draw_text;
use crate::raster::{Canvas, View, BLACK, WHITE};
use crate::scene::OutputSpec;
use crate::streamlines::{streamlines, VelocityGrid};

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

/// The picture of the current state of `sim`, `label` in the top-left corner.
/// `progress` is told the fraction of the field evaluated so far (the
/// picture's slow part), after every [`FIELD_CHUNK`] cells.
pub fn snapshot(
    sim: &mut Simulation,
    spec: &OutputSpec,
    label: &str,
    progress: &mut dyn FnMut(f64),
) -> Result<Canvas, String> {
    let f = frame(sim, spec);
    let width = spec.width;
    let scale = width as f64 / (f[1] - f[0]);
    let height = (full_height(width, &f).round() as usize).clamp(16, max_height(width));
    let view = View {
        xmin: f[0],
        ymax: f[3],
        scale,
    };
    let mut canvas = Canvas::new(width, height, WHITE);
    if spec.field {
        paint_order_parameter(sim, &view, &mut canvas, progress)?;
    }
    if spec.streamlines {
        let grid = VelocityGrid::sample(sim, &view, width, height, VELOCITY_SAMPLES)?;
        for line in streamlines(&grid) {
            let pixels: Vec<[f64; 2]> = line.iter().map(|p| view.pixel(p[0], p[1])).collect();
            canvas.polyline(&pixels, 1.0, [110, 110, 110]);
        }
    }
    draw_particles(sim, &view, &mut canvas);
    draw_text(&mut canvas, 6, 6, label, 2, BLACK);
    Ok(canvas)
}

/// The disks, their boundaries coloured by `g`.
fn draw_particles(sim: &Simulation, view: &View, canvas: &mut Canvas) {
    let d = sim.disks();
    for i in 0..d.len() {
        let [cx, cy] = view.pixel(d.x[i], d.y[i]);
        let r = d.radius[i] * view.scale;
        let theta = d.theta[i];
        canvas.disk(cx, cy, r, [235, 235, 235]);
        // g = a (b + cos alpha) runs from a (b - 1) to a (b + 1) whatever b
        canvas.annulus(cx, cy, (0.72 * r).min(r - 1.5), r, |angle| {
            colormap::rainbow(0.5 * (1.0 + (angle - theta).cos()))
        });
    }
}

/// `u` on a grid of `FIELD_CELL`-pixel cells whose centres are outside every
/// disk; cells inside stay white. Evaluated [`FIELD_CHUNK`] cells at a time
/// (each value depends on its point only), `progress` told after each.
fn paint_order_parameter(
    sim: &mut Simulation,
    view: &View,
    canvas: &mut Canvas,
    progress: &mut dyn FnMut(f64),
) -> Result<(), String> {
    let (nx, ny) = (
        canvas.width.div_ceil(FIELD_CELL),
        canvas.height.div_ceil(FIELD_CELL),
    );
    let (mut tx, mut ty, mut cells) = (Vec::new(), Vec::new(), Vec::new());
    let d = sim.disks();
    for j in 0..ny {
        for i in 0..nx {
            let (px, py) = (
                i * FIELD_CELL + FIELD_CELL / 2,
                j * FIELD_CELL + FIELD_CELL / 2,
            );
            let [x, y] = view.world(px.min(canvas.width - 1), py.min(canvas.height - 1));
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
        let c = colormap::order_parameter(v, scale, 0.35);
        let (x0, y0) = ((i * FIELD_CELL) as i64, (j * FIELD_CELL) as i64);
        canvas.fill_rect(x0, y0, x0 + FIELD_CELL as i64, y0 + FIELD_CELL as i64, c);
    }
    Ok(())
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
