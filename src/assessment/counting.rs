//! Counting methods for load-time functions (disc forces).

/// Class-boundary crossing count of Pankoke et al. (equation 6): `classes` classes spaced
/// equally between the minimum and maximum of the signal, boundaries b₀ = min … b_classes
/// = max; a crossing of b_j is counted when fⁱ < b_j < fⁱ⁺¹ (rising, strict). Returns the
/// boundaries and the count per boundary (the outer two are never crossed by definition).
pub fn class_boundary_crossings(signal: &[f64], classes: usize) -> (Vec<f64>, Vec<usize>) {
    let lo = signal.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = signal.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let boundaries: Vec<f64> = (0..=classes).map(|j| lo + (hi - lo) * j as f64 / classes as f64).collect();
    let mut counts = vec![0; classes + 1];
    for w in signal.windows(2) {
        for (j, b) in boundaries.iter().enumerate() {
            if w[0] < *b && *b < w[1] {
                counts[j] += 1;
            }
        }
    }
    (boundaries, counts)
}

/// One rainflow cycle: range, mean, and count (1 full cycle or 0.5 a half cycle).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Cycle {
    pub range: f64,
    pub mean: f64,
    pub count: f64,
}

/// Turning points (local extremes) of a signal, first and last sample included.
pub fn turning_points(signal: &[f64]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::new();
    for &x in signal {
        match out.len() {
            0 => out.push(x),
            1 => {
                if x != out[0] {
                    out.push(x)
                }
            }
            n => {
                let (a, b) = (out[n - 2], out[n - 1]);
                if (b - a) * (x - b) > 0.0 {
                    out[n - 1] = x; // still rising or falling
                } else if x != b {
                    out.push(x);
                }
            }
        }
    }
    out
}

/// Rainflow count by the four-point rule of ASTM E1049-85 §5.4.4: full cycles where a
/// range is enclosed by its neighbours; what remains is counted as half cycles.
pub fn rainflow(signal: &[f64]) -> Vec<Cycle> {
    let mut cycles = Vec::new();
    let mut stack: Vec<f64> = Vec::new();
    for x in turning_points(signal) {
        stack.push(x);
        while stack.len() >= 3 {
            let n = stack.len();
            let x_range = (stack[n - 1] - stack[n - 2]).abs();
            let y_range = (stack[n - 2] - stack[n - 3]).abs();
            if x_range < y_range {
                break;
            }
            if n == 3 {
                cycles.push(Cycle { range: y_range, mean: 0.5 * (stack[0] + stack[1]), count: 0.5 });
                stack.remove(0);
            } else {
                cycles.push(Cycle { range: y_range, mean: 0.5 * (stack[n - 2] + stack[n - 3]), count: 1.0 });
                let last = stack[n - 1];
                stack.truncate(n - 3);
                stack.push(last);
            }
        }
    }
    for w in stack.windows(2) {
        cycles.push(Cycle { range: (w[1] - w[0]).abs(), mean: 0.5 * (w[0] + w[1]), count: 0.5 });
    }
    cycles
}
