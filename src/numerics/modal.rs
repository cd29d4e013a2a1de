//! Undamped modes of M q̈ + K q = 0 and the modal damping matrix.
