//! Planar multibody assembly, linearised about the reference configuration.
