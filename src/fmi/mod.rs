//! FMI 2.0 Co-Simulation C API: the thin adapter at the edge. `unsafe` and `extern "C"`
//! live here alone.
