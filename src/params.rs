//! Physical parameters of the HAP mobility problem (paper section III).
//! Units: nm, ns, pN; `mu = 1 mPa s = 1 pN ns / nm^2`.

use crate::check::positive;
use crate::Error;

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
        }
    }
}

impl Params {
    /// Checks that every parameter is finite and positive (`M >= 0` allowed).
    pub fn validate(&self) -> Result<(), Error> {
        positive("rho", self.rho)?;
        positive("gamma", self.gamma)?;
        positive("repulsion_distance", self.repulsion_distance)?;
        positive("mu", self.mu)?;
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
        Ok(())
    }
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
}
