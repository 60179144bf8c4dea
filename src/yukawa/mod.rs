//! The screened Laplace (Yukawa) problem of the hydrophobic attraction potential.
