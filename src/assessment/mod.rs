//! Whole-body vibration assessment in pure Rust:
//! - [`weighting`]: ISO 2631-1:1997 frequency weightings Wk, Wd, Wf, Wc, We, Wj (and Wb of
//!   ISO 2631-4) from the standard's filter parameters, applied in the time domain;
//! - [`metrics`]: weighted r.m.s., running r.m.s. (1 s) and MTVV, VDV, crest factor, the
//!   vector sum (kx = ky = 1.4, kz = 1), EU Directive 2002/44/EC A(8) and VDV against the
//!   action and limit values;
//! - [`iso2631_5`]: ISO 2631-5:2018 compressive dose D_z from the clause-5 lumbar response,
//!   S_d, R and the injury probability P, and the same dose from a model's L5/S1 force;
//! - [`counting`]: the class-boundary crossing count of Pankoke et al. (equation 6) and a
//!   rainflow count (ASTM E1049 four-point method) for fatigue;
//! - [`report`]: all of the above for one seated exposure.

pub mod counting;
pub mod iso2631_5;
pub mod metrics;
pub mod report;
pub mod weighting;

pub use weighting::{weight, Weighting};
