//! Background flows `u_inf` (paper section V).
//!
//! - linear shear `u_inf = (gdot y, 0)`;
//! - Taylor–Green (eq. tg_flow) `u_inf = V0 (-cos(x/l) sin(y/l), sin(x/l) cos(y/l))`;
//! - a field supplied by the caller ([`VelocityField`]).
//!
//! A flow is sampled only at the collocation nodes of the mobility problem, and
//! only when the scene has one; [`Flow::None`] is never sampled.

use alloc::boxed::Box;

use crate::check::within;
use crate::Error;

/// The largest shear rate `|gdot|` (1/ns) and Taylor–Green amplitude `|V0|`
/// (nm/ns): `1e6`, 1e7 times the paper's. With coordinates within
/// [`crate::numerics::geometry::disks::COORDINATES`] every background velocity stays
/// below `1e12` nm/ns, finite, and a step it would carry too far is refused
/// (see [`crate::simulation::step`]).
pub const FLOW_STRENGTH_MAX: f64 = 1e6;
/// `[-FLOW_STRENGTH_MAX, FLOW_STRENGTH_MAX]` in words, for errors.
pub const FLOW_STRENGTH_RANGE: &str = "[-1e6, 1e6]";
/// The valid range of the Taylor–Green cell length `l`, nm: `[1e-3, 1e6]`.
/// Below, a cell is smaller than the smallest radius and its phase `x / l`
/// at the largest coordinates is rounded by more than 1e-7 rad; above, the
/// flow vanishes to round-off across the coordinate range.
pub const CELL_LENGTHS: (f64, f64) = (1e-3, 1e6);
/// [`CELL_LENGTHS`] in words, for errors.
pub const CELL_LENGTH_RANGE: &str = "[1e-3, 1e6] nm";

/// A caller-supplied background velocity field.
pub trait VelocityField: Send {
    /// The velocity `(u, v)` at `(x, y)`.
    fn velocity(&mut self, x: f64, y: f64) -> [f64; 2];
}

/// The background flow of a scene.
pub enum Flow {
    /// Quiescent solvent.
    None,
    /// `u_inf = (rate * y, 0)`, `rate` = `gdot` in 1/ns.
    Shear { rate: f64 },
    /// `u_inf = V0 (-cos(x/l) sin(y/l), sin(x/l) cos(y/l))`, `amplitude` = `V0`
    /// in nm/ns, `length` = `l` in nm (the paper's default `l = 2`).
    TaylorGreen { amplitude: f64, length: f64 },
    /// A caller's field.
    Custom(Box<dyn VelocityField>),
}

impl core::fmt::Debug for Flow {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match self {
            Flow::None => write!(f, "None"),
            Flow::Shear { rate } => write!(f, "Shear {{ rate: {rate} }}"),
            Flow::TaylorGreen { amplitude, length } => {
                write!(
                    f,
                    "TaylorGreen {{ amplitude: {amplitude}, length: {length} }}"
                )
            }
            Flow::Custom(_) => write!(f, "Custom"),
        }
    }
}

impl Flow {
    /// Checks the flow's parameters: finite, the strengths within
    /// [`FLOW_STRENGTH_MAX`], and the Taylor–Green `length` positive and in
    /// [`CELL_LENGTHS`].
    pub fn validate(&self) -> Result<(), Error> {
        let strength = (-FLOW_STRENGTH_MAX, FLOW_STRENGTH_MAX);
        match *self {
            Flow::Shear { rate } => within("shear rate", 0, rate, strength, FLOW_STRENGTH_RANGE),
            Flow::TaylorGreen { amplitude, length } => {
                if !amplitude.is_finite() || !length.is_finite() {
                    Err(Error::NonFinite {
                        what: "Taylor-Green parameters",
                        index: 0,
                    })
                } else if length <= 0.0 {
                    Err(Error::NonPositive {
                        what: "Taylor-Green cell length",
                        index: 0,
                    })
                } else {
                    within(
                        "Taylor-Green amplitude",
                        0,
                        amplitude,
                        strength,
                        FLOW_STRENGTH_RANGE,
                    )?;
                    within(
                        "Taylor-Green cell length",
                        0,
                        length,
                        CELL_LENGTHS,
                        CELL_LENGTH_RANGE,
                    )
                }
            }
            _ => Ok(()),
        }
    }

    /// True for [`Flow::None`].
    pub fn is_none(&self) -> bool {
        matches!(self, Flow::None)
    }

    /// The velocity at `(x, y)`.
    pub fn velocity(&mut self, x: f64, y: f64) -> [f64; 2] {
        match self {
            Flow::None => [0.0, 0.0],
            Flow::Shear { rate } => [*rate * y, 0.0],
            Flow::TaylorGreen { amplitude, length } => {
                let (sx, cx) = libm::sincos(x / *length);
                let (sy, cy) = libm::sincos(y / *length);
                [-*amplitude * cx * sy, *amplitude * sx * cy]
            }
            Flow::Custom(f) => f.velocity(x, y),
        }
    }

    /// The velocity gradient `[du/dx, du/dy, dv/dx, dv/dy]` (1/ns) at
    /// `(x, y)`: shear `[0, rate, 0, 0]`; Taylor–Green
    /// `(V0/l) [sx sy, -cx cy, cx cy, -sx sy]` (`sx = sin(x/l)`, ...); `None`
    /// for a caller's field, which gives velocities only.
    pub fn gradient(&self, x: f64, y: f64) -> Option<[f64; 4]> {
        match *self {
            Flow::None => Some([0.0; 4]),
            Flow::Shear { rate } => Some([0.0, rate, 0.0, 0.0]),
            Flow::TaylorGreen { amplitude, length } => {
                let (sx, cx) = libm::sincos(x / length);
                let (sy, cy) = libm::sincos(y / length);
                let a = amplitude / length;
                Some([a * sx * sy, -a * cx * cy, a * cx * cy, -a * sx * sy])
            }
            Flow::Custom(_) => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn taylor_green_is_divergence_free_and_matches_formula() {
        let mut f = Flow::TaylorGreen {
            amplitude: 0.1,
            length: 2.0,
        };
        let (x, y, h) = (0.7, -1.3, 1e-5);
        let [u, v] = f.velocity(x, y);
        assert!((u + 0.1 * libm::cos(0.35) * libm::sin(-0.65)).abs() < 1e-16);
        assert!((v - 0.1 * libm::sin(0.35) * libm::cos(-0.65)).abs() < 1e-16);
        let du = (f.velocity(x + h, y)[0] - f.velocity(x - h, y)[0]) / (2.0 * h);
        let dv = (f.velocity(x, y + h)[1] - f.velocity(x, y - h)[1]) / (2.0 * h);
        assert!((du + dv).abs() < 1e-10);
    }

    #[test]
    fn validation() {
        assert!(Flow::Shear { rate: f64::NAN }.validate().is_err());
        assert!(Flow::TaylorGreen {
            amplitude: 0.1,
            length: 0.0
        }
        .validate()
        .is_err());
        assert!(Flow::Shear { rate: 0.05 }.validate().is_ok());
        assert!(Flow::Shear { rate: -1e6 }.validate().is_ok());
        let out = |f: Flow| match f.validate() {
            Err(Error::OutOfRange { what, .. }) => what,
            other => panic!("{other:?}"),
        };
        assert_eq!(out(Flow::Shear { rate: 1e300 }), "shear rate");
        let tg = |amplitude, length| Flow::TaylorGreen { amplitude, length };
        assert_eq!(out(tg(2e6, 2.0)), "Taylor-Green amplitude");
        assert_eq!(out(tg(0.1, 1e-4)), "Taylor-Green cell length");
        assert_eq!(out(tg(0.1, 2e6)), "Taylor-Green cell length");
        assert_eq!(Flow::Shear { rate: 2.0 }.velocity(1.0, 3.0), [6.0, 0.0]);
    }
}
