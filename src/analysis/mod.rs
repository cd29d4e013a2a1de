//! Analyses on the linear model: frequency response functions (apparent mass, impedance,
//! transmissibility, disc-force transfer).

pub mod frf;
