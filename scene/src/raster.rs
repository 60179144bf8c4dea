//! A small RGB canvas and the shapes the pictures need: filled rectangles,
//! disks and annuli (coloured by angle), and lines of a given width. Shapes
//! are sampled at pixel centres, with no anti-aliasing; lines are drawn as
//! chains of disks.

/// An RGB colour.
pub type Rgb = [u8; 3];

pub const WHITE: Rgb = [255, 255, 255];
pub const BLACK: Rgb = [0, 0, 0];

/// A `width x height` RGB image, row 0 at the top.
#[derive(Debug, Clone)]
pub struct Canvas {
    pub width: usize,
    pub height: usize,
    pub rgb: Vec<u8>,
}

impl Canvas {
    /// A canvas filled with `background`.
    pub fn new(width: usize, height: usize, background: Rgb) -> Canvas {
        Canvas {
            width,
            height,
            rgb: background.repeat(width * height),
        }
    }

    /// Sets pixel `(px, py)` if it is on the canvas.
    pub fn set(&mut self, px: i64, py: i64, c: Rgb) {
        if px >= 0 && py >= 0 && (px as usize) < self.width && (py as usize) < self.height {
            let k = 3 * (py as usize * self.width + px as usize);
            self.rgb[k..k + 3].copy_from_slice(&c);
        }
    }

    /// The pixel `(px, py)`.
    pub fn get(&self, px: usize, py: usize) -> Rgb {
        let k = 3 * (py * self.width + px);
        [self.rgb[k], self.rgb[k + 1], self.rgb[k + 2]]
    }

    /// Fills the rectangle `[x0, x1) x [y0, y1)` (pixels).
    pub fn fill_rect(&mut self, x0: i64, y0: i64, x1: i64, y1: i64, c: Rgb) {
        for py in y0..y1 {
            for px in x0..x1 {
                self.set(px, py, c);
            }
        }
    }

    /// Colours the pixels whose centres lie at distance in `[r_in, r_out]`
    /// from `(cx, cy)` (pixel units) with `colour(angle)`, the angle of the
    /// pixel seen from the centre, counter-clockwise on screen from +x.
    pub fn annulus(
        &mut self,
        cx: f64,
        cy: f64,
        r_in: f64,
        r_out: f64,
        colour: impl Fn(f64) -> Rgb,
    ) {
        let (x0, x1) = ((cx - r_out).floor() as i64, (cx + r_out).ceil() as i64);
        let (y0, y1) = ((cy - r_out).floor() as i64, (cy + r_out).ceil() as i64);
        for py in y0..=y1 {
            for px in x0..=x1 {
                let (dx, dy) = (px as f64 + 0.5 - cx, py as f64 + 0.5 - cy);
                let r = dx.hypot(dy);
                if r >= r_in && r <= r_out {
                    // screen y grows downwards
                    self.set(px, py, colour((-dy).atan2(dx)));
                }
            }
        }
    }

    /// A filled disk of radius `r` (pixels).
    pub fn disk(&mut self, cx: f64, cy: f64, r: f64, c: Rgb) {
        self.annulus(cx, cy, 0.0, r, |_| c);
    }

    /// A segment of width `width` pixels.
    pub fn line(&mut self, a: [f64; 2], b: [f64; 2], width: f64, c: Rgb) {
        let len = (b[0] - a[0]).hypot(b[1] - a[1]);
        let n = (2.0 * len).ceil().max(1.0) as usize;
        for k in 0..=n {
            let s = k as f64 / n as f64;
            let (x, y) = (a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]));
            if width <= 1.0 {
                self.set(x.floor() as i64, y.floor() as i64, c);
            } else {
                self.disk(x, y, 0.5 * width, c);
            }
        }
    }

    /// A polyline through `points` (pixels).
    pub fn polyline(&mut self, points: &[[f64; 2]], width: f64, c: Rgb) {
        for pair in points.windows(2) {
            self.line(pair[0], pair[1], width, c);
        }
    }

    /// The canvas as a PNG file.
    pub fn png(&self) -> Vec<u8> {
        crate::png::encode_rgb(self.width, self.height, &self.rgb)
    }
}

/// A world rectangle mapped onto a canvas with equal scales on both axes,
/// `y` up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    pub xmin: f64,
    pub ymax: f64,
    /// Pixels per world unit.
    pub scale: f64,
}

impl View {
    /// Pixel coordinates of the world point `(x, y)`.
    pub fn pixel(&self, x: f64, y: f64) -> [f64; 2] {
        [(x - self.xmin) * self.scale, (self.ymax - y) * self.scale]
    }

    /// World coordinates of the centre of pixel `(px, py)`.
    pub fn world(&self, px: usize, py: usize) -> [f64; 2] {
        [
            self.xmin + (px as f64 + 0.5) / self.scale,
            self.ymax - (py as f64 + 0.5) / self.scale,
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn annulus_colours_by_screen_angle_and_view_round_trips() {
        let mut c = Canvas::new(21, 21, WHITE);
        c.annulus(10.5, 10.5, 6.0, 9.0, |a| {
            if a.abs() < 0.5 {
                BLACK
            } else {
                [9, 9, 9]
            }
        });
        assert_eq!(c.get(18, 10), BLACK); // +x
        assert_eq!(c.get(10, 2), [9, 9, 9]); // up
        assert_eq!(c.get(10, 10), WHITE); // inside r_in
        let v = View {
            xmin: -2.0,
            ymax: 3.0,
            scale: 10.0,
        };
        let [x, y] = v.world(5, 7);
        let [px, py] = v.pixel(x, y);
        assert_eq!([px, py], [5.5, 7.5]);
        assert!((x + 1.45).abs() < 1e-12 && (y - 2.25).abs() < 1e-12);
    }
}
