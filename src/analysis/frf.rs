//! Frequency response functions of a state-space model.
