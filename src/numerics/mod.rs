//! Numerics for linear time-invariant models: state-space form, exact discretisation,
//! frequency response, undamped modes and modal damping; a linear model closed by one
//! memoryless nonlinearity (feedback).

pub mod balancing;
pub mod discretisation;
pub mod feedback;
pub mod frequency_sweep;
pub mod modal;
pub mod modal_form;
pub mod modal_stepping;
pub mod second_order_form;
pub mod state_space;
pub mod dormand_prince;
