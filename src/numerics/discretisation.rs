//! Exact discretisation of a linear model over one communication step.
