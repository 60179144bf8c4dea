//! Colour maps of the pictures, after the paper's figures:
//! - [`rainbow`]: blue (0) through cyan, green, yellow to red (1), for the
//!   boundary data `g` from its minimum to its maximum (Movie S1);
//! - [`order_parameter`]: the water order parameter `u`, blue for `u < 0`,
//!   green for `u = 0`, then yellow and red for `u > 0` (Figure relax).

use crate::picture::Rgb;

fn mix(a: Rgb, b: Rgb, s: f64) -> Rgb {
    core::array::from_fn(|k| (a[k] as f64 + s * (b[k] as f64 - a[k] as f64)).round() as u8)
}

/// Piecewise-linear interpolation through equally spaced `stops`, `t` clamped
/// to `[0, 1]`.
fn ramp(stops: &[Rgb], t: f64) -> Rgb {
    let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
    let x = t * (stops.len() - 1) as f64;
    let k = (x.floor() as usize).min(stops.len() - 2);
    mix(stops[k], stops[k + 1], x - k as f64)
}

const BLUE: Rgb = [40, 60, 220];
const CYAN: Rgb = [40, 200, 230];
const GREEN: Rgb = [60, 190, 70];
const YELLOW: Rgb = [245, 220, 40];
const RED: Rgb = [220, 40, 30];

/// Blue to red through cyan, green and yellow, for `t` in `[0, 1]`.
pub fn rainbow(t: f64) -> Rgb {
    ramp(&[BLUE, CYAN, GREEN, YELLOW, RED], t)
}

/// The colour of `u` on a scale where `scale > 0` is the largest `|u|`
/// shown: `-scale` blue, 0 green, `scale / 2` yellow, `scale` red. Faded
/// towards white by `fade` in `[0, 1]` so that particles stand out.
pub fn order_parameter(u: f64, scale: f64, fade: f64) -> Rgb {
    let s = u / scale;
    let c = if s < 0.0 {
        ramp(&[GREEN, BLUE], -s)
    } else {
        ramp(&[GREEN, YELLOW, RED], s)
    };
    mix(c, [255, 255, 255], fade)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn end_points() {
        assert_eq!(rainbow(0.0), BLUE);
        assert_eq!(rainbow(1.0), RED);
        assert_eq!(rainbow(0.5), GREEN);
        assert_eq!(rainbow(7.0), RED);
        assert_eq!(order_parameter(0.0, 2.0, 0.0), GREEN);
        assert_eq!(order_parameter(-2.0, 2.0, 0.0), BLUE);
        assert_eq!(order_parameter(1.0, 2.0, 0.0), YELLOW);
        assert_eq!(order_parameter(5.0, 2.0, 1.0), [255, 255, 255]);
    }
}
