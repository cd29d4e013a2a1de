//! Planar (sagittal) mechanics shared by the models: rigid bodies, linear springs and
//! dampers, rigid joints eliminated as constraints, linearised about the reference
//! configuration ([`multibody`]), and the state space of an assembly driven through its
//! supports ([`support_driven`]).

pub mod multibody;
pub mod support_driven;
