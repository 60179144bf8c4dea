//! Physical parameters of the HAP mobility problem (paper section III) and
//! their valid ranges. Units: nm, ns, pN; `mu = 1 mPa s = 1 pN ns / nm^2`.
//!
//! | parameter | valid range | what breaks outside |
//! | --- | --- | --- |
//! | `rho / c`, every radius `c` | `[1e-4, 1e6]` | [`SCREENING`] |
//! | `gamma` (pN/nm), `M` (pN) | `(0, 1e6]`, `[0, 1e6]` | [`STRENGTH_MAX`] |
//! | `rho0` (nm) | `[1e-3, 1e3]` | [`REPULSION_DISTANCES`] |
//! | `mu` (pN ns/nm^2) | `[1e-6, 1e6]` | [`VISCOSITIES`] |
//! | `kbt` (pN nm) | `[0, 100]`, 0 = no thermal noise | [`KBT`] |
//! | `contact_gap` (nm) | `[0, 1e3]` | [`CONTACT_GAPS`] |
//! | `b` | `[-1e3, 1e3]` | [`SHIFTS`] |
//! | radii (nm), their ratio | `[1e-3, 1e3]`, largest/smallest `<= 10` | [`crate::numerics::geometry::disks::RADII`], [`RADIUS_RATIO_MAX`] |

use crate::check::{all_within, positive, within};
use crate::physics::brownian::projection::{KBT, KBT_RANGE};
use crate::Error;

/// The valid range of `rho / c` for every radius `c`: `[1e-4, 1e6]`. Below,
/// the backward recurrence of the `I_n` ratios runs about `2 c / rho` steps
/// per disk and stage, so a step's time grows without bound as `rho -> 0`
/// (0.55 s at `rho = 1e-7` nm, minutes below). Above, the hydrophobic forces
/// and energy grow like `rho / c` (tenfold a decade): the solve was tested
/// converged (16 GMRES iterations, `N` = 32 against 64 to 4e-9) up to
/// `rho / c = 1e8`, and the bound keeps two decades of margin.
pub const SCREENING: (f64, f64) = (1e-4, 1e6);
/// [`SCREENING`] in words, for errors.
pub const SCREENING_RANGE: &str = "[1e-4, 1e6]";

/// The largest interfacial tension `gamma` (pN/nm) and repulsion modulus `M`
/// (pN): `1e6`, 1e5 to 1e6 times the paper's. Forces are proportional to
/// them and velocities to forces over `mu`, so with [`VISCOSITIES`] every
/// force and velocity stays far from overflow; an unphysical strength is an
/// error rather than a state that turns infinite in mid-run.
pub const STRENGTH_MAX: f64 = 1e6;
/// `(0, STRENGTH_MAX]` in words, for errors.
pub const STRENGTH_RANGE: &str = "(0, 1e6]";
/// `[0, STRENGTH_MAX]` in words, for errors.
pub const MODULUS_RANGE: &str = "[0, 1e6]";

/// The valid range of the repulsion distance `rho0`, nm: `[1e-3, 1e3]` (the
/// range of the radii): the repulsion force is `M / rho0` times an order-one
/// profile.
pub const REPULSION_DISTANCES: (f64, f64) = (1e-3, 1e3);
/// [`REPULSION_DISTANCES`] in words, for errors.
pub const REPULSION_DISTANCE_RANGE: &str = "[1e-3, 1e3] nm";

/// The valid range of the viscosity `mu`, pN ns/nm^2: `[1e-6, 1e6]` (water
/// is 1). Velocities are proportional to `1/mu`: at `mu = 1e-310` they were
/// infinite; within the range and [`STRENGTH_MAX`] they stay below about
/// `1e15` nm/ns, finite (and a step that would move particles through each
/// other is refused, see [`crate::simulation::step`]).
pub const VISCOSITIES: (f64, f64) = (1e-6, 1e6);
/// [`VISCOSITIES`] in words, for errors.
pub const VISCOSITY_RANGE: &str = "[1e-6, 1e6] pN ns/nm^2";

/// The valid range of a particle's boundary shift `b` (eq. bc-type):
/// `[-1e3, 1e3]`. The amplitude `a = (pi c (2 b^2 + 1))^{-1/2}` is exact
/// there (`b^2` overflows from 1.3e154, where a particle silently turned
/// neutral). At `|b| = 1e3` the director-dependent part of `g` is 1e-3 of the
/// uniform part: the particle is uniformly hydrophobic (or hydrophilic) to
/// within any discretisation error, so larger shifts describe nothing new;
/// the paper uses `b` in `[0, 2]`.
pub const SHIFTS: (f64, f64) = (-1e3, 1e3);
/// [`SHIFTS`] in words, for errors.
pub const SHIFT_RANGE: &str = "[-1e3, 1e3]";

/// The valid range of the thermal step's hard core
/// [`Params::contact_gap`], nm: `[0, 1e3]` (the range of the radii).
pub const CONTACT_GAPS: (f64, f64) = (0.0, 1e3);
/// [`CONTACT_GAPS`] in words, for errors.
pub const CONTACT_GAP_RANGE: &str = "[0, 1e3] nm";

/// The largest ratio of two particles' radii in one simulation: 10. The
/// field of a neighbour of radius `c_j`, translated onto a circle of radius
/// `c_i`, decays like `(c_i / (c_i + c_j))^m` at contact, so the force stage
/// needs about `39 / ln(1 + c_j / c_i)` modes for round-off: 410 at
/// `c_i / c_j = 10`, within its `MAX_FORCE_MODES = 512`. Larger ratios
/// would fail in mid-run, when such a pair comes close.
pub const RADIUS_RATIO_MAX: f64 = 10.0;

/// The paper's parameters. `Default` gives the paper's values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    /// Screening (decay) length `rho` of the water order parameter, nm.
    pub rho: f64,
    /// Interfacial tension `gamma`, pN/nm.
    pub gamma: f64,
    /// Repulsion modulus `M`, pN.
    pub repulsion_modulus: f64,
    /// Repulsion distance `rho0`, nm.
    pub repulsion_distance: f64,
    /// Solvent viscosity `mu`, pN ns / nm^2.
    pub mu: f64,
    /// Thermal energy `kBT`, pN nm, in [`crate::physics::brownian::projection::KBT`]
    /// (`[0, 100]`; room temperature 4.11). `0` (the default) switches thermal
    /// noise off: the step is then the deterministic AB2 step; above `0` it
    /// is the Euler–Maruyama step of [`crate::physics::brownian`] ([`crate::simulation::step`]).
    pub kbt: f64,
    /// The hard core of the thermal step, nm, in [`CONTACT_GAPS`]: with
    /// `kbt > 0`, a step that would bring a pair closer than this gap (or
    /// into overlap) is rejected — the particles stay, time advances — the
    /// Metropolis rule for a hard core ([`crate::simulation::step`]). Rigid
    /// disks whose surfaces do not come closer than `contact_gap`: a
    /// soft repulsion (`M P(s)`, bounded at contact) cannot keep them apart
    /// against the noise, and below the gap the kernel's resolution is not
    /// spent. `0` (the default): only moves that overlap, or come closer
    /// than the drift's clearance (1.6e-3 nm at `c` = 1.25 nm;
    /// [`crate::physics::brownian::drift::rfd_clearance`]), are rejected.
    /// Unused with `kbt = 0`, where a step that overlaps is an error, as it
    /// was.
    pub contact_gap: f64,
}

/// The paper's particle radius `c`, nm.
pub const PAPER_RADIUS: f64 = 1.25;

impl Default for Params {
    fn default() -> Self {
        Params {
            rho: 5.0,
            gamma: 4.1,
            repulsion_modulus: 2.0,
            repulsion_distance: 0.5,
            mu: 1.0,
            kbt: 0.0,
            contact_gap: 0.0,
        }
    }
}

impl Params {
    /// Checks that every parameter is finite, positive (`M >= 0` allowed)
    /// and within its range (module doc; `rho` against the radii in
    /// [`Params::validate_for`]).
    pub fn validate(&self) -> Result<(), Error> {
        positive("rho", self.rho)?;
        positive("gamma", self.gamma)?;
        within("gamma", 0, self.gamma, (0.0, STRENGTH_MAX), STRENGTH_RANGE)?;
        positive("repulsion_distance", self.repulsion_distance)?;
        within(
            "repulsion_distance",
            0,
            self.repulsion_distance,
            REPULSION_DISTANCES,
            REPULSION_DISTANCE_RANGE,
        )?;
        viscosity(self.mu)?;
        within("kbt", 0, self.kbt, KBT, KBT_RANGE)?;
        within(
            "contact_gap",
            0,
            self.contact_gap,
            CONTACT_GAPS,
            CONTACT_GAP_RANGE,
        )?;
        if !self.repulsion_modulus.is_finite() {
            return Err(Error::NonFinite {
                what: "repulsion_modulus",
                index: 0,
            });
        }
        if self.repulsion_modulus < 0.0 {
            return Err(Error::InvalidParameter {
                what: "repulsion_modulus must be >= 0",
            });
        }
        within(
            "repulsion_modulus",
            0,
            self.repulsion_modulus,
            (0.0, STRENGTH_MAX),
            MODULUS_RANGE,
        )
    }

    /// [`Params::validate`], and the parameters against particles with
    /// shifts `b` and radii `radius` (positive, as `Disks::validate` checks):
    /// `rho / c` in [`SCREENING`] for every radius, every `b` in [`SHIFTS`],
    /// the largest radius at most [`RADIUS_RATIO_MAX`] times the smallest.
    pub fn validate_for(&self, b: &[f64], radius: &[f64]) -> Result<(), Error> {
        self.validate()?;
        screening(self.rho, radius)?;
        shifts(b)?;
        let (small, large) = radius
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(s, l), &c| (s.min(c), l.max(c)));
        match large <= RADIUS_RATIO_MAX * small {
            true => Ok(()),
            false => Err(Error::OutOfRange {
                what: "largest radius / smallest radius",
                index: 0,
                value: large / small,
                range: "[1, 10]",
            }),
        }
    }
}

/// `rho` positive and `rho / c` in [`SCREENING`] for every radius `c`
/// (positive): `OutOfRange { what: "rho / radius", index: i, .. }` naming the
/// first particle outside.
pub fn screening(rho: f64, radius: &[f64]) -> Result<(), Error> {
    positive("rho", rho)?;
    radius
        .iter()
        .enumerate()
        .try_for_each(|(i, &c)| within("rho / radius", i, rho / c, SCREENING, SCREENING_RANGE))
}

/// The viscosity `mu` positive and in [`VISCOSITIES`].
pub fn viscosity(mu: f64) -> Result<(), Error> {
    positive("mu", mu)?;
    within("mu", 0, mu, VISCOSITIES, VISCOSITY_RANGE)
}

/// Every shift `b` finite and in [`SHIFTS`].
pub fn shifts(b: &[f64]) -> Result<(), Error> {
    all_within("b", b, SHIFTS, SHIFT_RANGE)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paper_defaults_are_valid() {
        assert!(Params::default().validate().is_ok());
    }

    #[test]
    fn rejects_bad_screening_length() {
        for rho in [0.0, -1.0] {
            let p = Params {
                rho,
                ..Params::default()
            };
            assert_eq!(
                p.validate(),
                Err(Error::NonPositive {
                    what: "rho",
                    index: 0
                })
            );
        }
        let p = Params {
            rho: f64::NAN,
            ..Params::default()
        };
        assert!(matches!(p.validate(), Err(Error::NonFinite { .. })));
    }

    /// Each parameter just inside its range is accepted, just outside it
    /// refused with its name.
    #[test]
    fn ranges_hold_at_their_ends() {
        let p = Params::default();
        let (b, c) = ([1.0, -1e3], [1.25, 0.125]);
        assert_eq!(p.validate_for(&b, &c), Ok(()));
        let out = |q: Params, b: &[f64], c: &[f64]| match q.validate_for(b, c) {
            Err(Error::OutOfRange { what, .. }) => what,
            other => panic!("{other:?}"),
        };
        let rho = |rho| Params { rho, ..p };
        assert_eq!(p.validate_for(&b, &c), Ok(()));
        assert_eq!(rho(1.25e-4).validate_for(&[1.0], &[1.25]), Ok(()));
        assert_eq!(rho(1.25e6).validate_for(&[1.0], &[1.25]), Ok(()));
        assert_eq!(out(rho(1.2e-4), &[1.0], &[1.25]), "rho / radius");
        assert_eq!(out(rho(1e-12), &[1.0], &[1.25]), "rho / radius");
        assert_eq!(out(rho(1.3e6), &[1.0], &[1.25]), "rho / radius");
        assert_eq!(out(p, &[1.0, 1.1e3], &[1.25; 2]), "b");
        assert_eq!(out(p, &[1.0, 1e154], &[1.25; 2]), "b");
        assert_eq!(
            out(p, &[1.0; 2], &[1.25, 0.12]),
            "largest radius / smallest radius"
        );
        assert_eq!(out(Params { mu: 1e-310, ..p }, &b, &c), "mu");
        assert_eq!(out(Params { mu: 2e6, ..p }, &b, &c), "mu");
        assert_eq!(out(Params { gamma: 2e6, ..p }, &b, &c), "gamma");
        let m = Params {
            repulsion_modulus: 2e6,
            ..p
        };
        assert_eq!(out(m, &b, &c), "repulsion_modulus");
        let d = Params {
            repulsion_distance: 1e-4,
            ..p
        };
        assert_eq!(out(d, &b, &c), "repulsion_distance");
        assert!(Params { mu: 1e-6, ..p }.validate().is_ok());
        let gap = |contact_gap| Params { contact_gap, ..p };
        assert_eq!(gap(1e3).validate_for(&b, &c), Ok(()));
        assert_eq!(out(gap(1.1e3), &b, &c), "contact_gap");
        assert_eq!(out(gap(-1e-9), &b, &c), "contact_gap");
        assert!(matches!(
            gap(f64::NAN).validate(),
            Err(Error::NonFinite {
                what: "contact_gap",
                ..
            })
        ));
    }
}
