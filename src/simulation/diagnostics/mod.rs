//! Diagnostics of a configuration (paper section "Measuring deformation" and
//! the Discussion): orientational order `S2` and local order `S2~`
//! ([`order`]), the strain parameter `E` ([`strain`]), the assembly viscosity
//! `mu_asm` ([`viscosity`]), the solid area fraction `phi` ([`area`]) and the
//! area and length of a vesicle ([`vesicle`]). All are pure functions of the
//! particles' centres and director angles.

pub mod area;
pub mod hull;
pub mod order;
pub mod polygon;
pub mod strain;
pub mod vesicle;
pub mod viscosity;
