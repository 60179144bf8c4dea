//! Streamlines of the fluid velocity: the velocity sampled on a regular grid
//! over the picture, interpolated bilinearly, and traced forwards and
//! backwards from evenly spaced seeds with the midpoint rule (RK2).

use janus::Simulation;

use crate::picture::View;

/// Seeds per row of the grid of seeds.
const SEEDS_ACROSS: usize = 10;
/// Steps traced each way from a seed, each half a grid cell long.
const STEPS: usize = 120;

/// The velocity on an `nx x ny` grid over the world rectangle of a picture.
pub struct VelocityGrid {
    pub x0: f64,
    pub y0: f64,
    pub h: f64,
    pub nx: usize,
    pub ny: usize,
    pub u: Vec<f64>,
    pub v: Vec<f64>,
}

impl VelocityGrid {
    /// The fluid velocity of `sim` at `samples` points across a
    /// `width x height` picture seen through `view` (and as many rows as fit).
    pub fn sample(
        sim: &mut Simulation,
        view: &View,
        width: usize,
        height: usize,
        samples: usize,
    ) -> Result<VelocityGrid, String> {
        let w = width as f64 / view.scale;
        let h = w / (samples - 1) as f64;
        let nx = samples;
        let ny = ((height as f64 / view.scale) / h).ceil() as usize + 1;
        let (x0, y0) = (view.xmin, view.ymax - (ny - 1) as f64 * h);
        let (mut tx, mut ty) = (Vec::new(), Vec::new());
        for j in 0..ny {
            for i in 0..nx {
                tx.push(x0 + i as f64 * h);
                ty.push(y0 + j as f64 * h);
            }
        }
        let (mut u, mut v) = (vec![0.0; tx.len()], vec![0.0; tx.len()]);
        sim.fluid_velocity(&tx, &ty, &mut u, &mut v)
            .map_err(|e| format!("fluid velocity: {e}"))?;
        Ok(VelocityGrid {
            x0,
            y0,
            h,
            nx,
            ny,
            u,
            v,
        })
    }

    /// The bilinear interpolant at `(x, y)`; `None` outside the grid.
    pub fn at(&self, x: f64, y: f64) -> Option<[f64; 2]> {
        let (s, t) = ((x - self.x0) / self.h, (y - self.y0) / self.h);
        if !(s >= 0.0 && t >= 0.0 && s <= (self.nx - 1) as f64 && t <= (self.ny - 1) as f64) {
            return None;
        }
        let (i, j) = ((s as usize).min(self.nx - 2), (t as usize).min(self.ny - 2));
        let (a, b) = (s - i as f64, t - j as f64);
        let k = j * self.nx + i;
        let lerp = |f: &[f64]| {
            (1.0 - b) * ((1.0 - a) * f[k] + a * f[k + 1])
                + b * ((1.0 - a) * f[k + self.nx] + a * f[k + self.nx + 1])
        };
        Some([lerp(&self.u), lerp(&self.v)])
    }
}

/// One streamline through `seed`, `sign` = 1 forwards, -1 backwards, with
/// unit-speed steps of half a cell (the direction field of the velocity).
fn trace(grid: &VelocityGrid, seed: [f64; 2], sign: f64) -> Vec<[f64; 2]> {
    let ds = 0.5 * grid.h;
    let direction = |p: [f64; 2]| {
        let [u, v] = grid.at(p[0], p[1])?;
        let s = u.hypot(v);
        (s > 1e-12).then(|| [sign * u / s, sign * v / s])
    };
    let mut line = vec![seed];
    let mut p = seed;
    for _ in 0..STEPS {
        let Some(d1) = direction(p) else { break };
        let mid = [p[0] + 0.5 * ds * d1[0], p[1] + 0.5 * ds * d1[1]];
        let Some(d2) = direction(mid) else { break };
        p = [p[0] + ds * d2[0], p[1] + ds * d2[1]];
        line.push(p);
    }
    line
}

/// Streamlines from a grid of seeds over the sampled rectangle.
pub fn streamlines(grid: &VelocityGrid) -> Vec<Vec<[f64; 2]>> {
    let w = (grid.nx - 1) as f64 * grid.h;
    let hgt = (grid.ny - 1) as f64 * grid.h;
    let spacing = w / SEEDS_ACROSS as f64;
    let rows = (hgt / spacing).ceil() as usize;
    let mut lines = Vec::new();
    for j in 0..rows {
        for i in 0..SEEDS_ACROSS {
            let seed = [
                grid.x0 + (i as f64 + 0.5) * spacing,
                grid.y0 + (j as f64 + 0.5) * spacing,
            ];
            for sign in [1.0, -1.0] {
                let line = trace(grid, seed, sign);
                if line.len() > 1 {
                    lines.push(line);
                }
            }
        }
    }
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Solid rotation u = (-y, x): bilinear interpolation is exact, and a
    /// streamline stays on its circle to the midpoint rule's accuracy.
    #[test]
    fn rotation_streamlines_are_circles() {
        let (nx, ny, h) = (41, 41, 0.1);
        let (x0, y0) = (-2.0, -2.0);
        let mut g = VelocityGrid {
            x0,
            y0,
            h,
            nx,
            ny,
            u: vec![],
            v: vec![],
        };
        for j in 0..ny {
            for i in 0..nx {
                let (x, y) = (x0 + i as f64 * h, y0 + j as f64 * h);
                g.u.push(-y);
                g.v.push(x);
            }
        }
        let [u, v] = g.at(0.33, -0.71).unwrap();
        assert!((u - 0.71).abs() < 1e-12 && (v - 0.33).abs() < 1e-12);
        assert!(g.at(2.5, 0.0).is_none());
        let line = trace(&g, [1.0, 0.0], 1.0);
        assert_eq!(line.len(), STEPS + 1);
        // the midpoint rule multiplies the radius by |1 - ds^2/2 + i ds| =
        // 1 + ds^4/8 + ...: 120 steps of ds = 0.05 drift by about 1e-4
        for p in &line {
            assert!((p[0].hypot(p[1]) - 1.0).abs() < 1e-3);
        }
        assert!(line[10][1] > 0.0, "counter-clockwise");
    }
}
