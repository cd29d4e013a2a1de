//! The parameter sensitivity analysis of section 4 (equations 24–29): finite-difference
//! individual, total and interaction effects of ±δ perturbations of the parameters χ of
//! equation (28) on the peak modulus of the vertical apparent mass (R1) and its frequency
//! (R2), with residual interactions up to second order — the data of the generalised tornado
//! diagrams of Fig. 6.

use super::parameters::{sensitivity_parameters, ParameterId, ParameterKind, SemiSupineParameters};
use crate::analysis::frf;
use crate::models::PhysicsError;
use crate::mechanics::multibody::ReducedSystem;
use nalgebra::{Complex, DMatrix, DVector};

/// Perturbation factor δ of section 4 (±10 %).
pub const PAPER_PERTURBATION: f64 = 0.1;

/// The two responses of section 4.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Responses {
    /// R1: peak modulus of the vertical apparent mass [kg].
    pub peak_apparent_mass_kg: f64,
    /// R2: frequency of that peak [Hz].
    pub peak_frequency_hz: f64,
}

impl Responses {
    fn relative_to(&self, nominal: &Responses) -> [f64; 2] {
        [
            (self.peak_apparent_mass_kg - nominal.peak_apparent_mass_kg) / nominal.peak_apparent_mass_kg,
            (self.peak_frequency_hz - nominal.peak_frequency_hz) / nominal.peak_frequency_hz,
        ]
    }
}

/// Parameter group of the tornado diagrams (Fig. 6: mass, stiffness, damping).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Group {
    Mass,
    Stiffness,
    Damping,
}

impl Group {
    pub fn of(kind: ParameterKind) -> Group {
        match kind {
            ParameterKind::Mass | ParameterKind::Inertia => Group::Mass,
            ParameterKind::ContactHorizontalStiffness
            | ParameterKind::ContactVerticalStiffness
            | ParameterKind::JointStiffness
            | ParameterKind::JointRotationalStiffness => Group::Stiffness,
            _ => Group::Damping,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Group::Mass => "mass",
            Group::Stiffness => "stiffness",
            Group::Damping => "damping",
        }
    }
}

/// Relative effects ∅ of one parameter for one perturbation sign, per response [R1, R2].
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Effects {
    /// Equation (25): individual effect.
    pub individual: [f64; 2],
    /// Equation (27) truncated after the second-order residuals: total effect.
    pub total: [f64; 2],
    /// Equation (29): interaction effect = total − individual.
    pub interaction: [f64; 2],
}

/// The effects of one parameter.
#[derive(Debug, Clone, serde::Serialize)]
pub struct ParameterEffects {
    /// The paper's symbol (`kv2`).
    pub symbol: String,
    /// FMU parameter name (`contact_vertical_stiffness_torso`).
    pub name: String,
    pub group: Group,
    pub nominal_value: f64,
    /// For χ⁺ = (1 + δ) χ⁰ and χ⁻ = (1 − δ) χ⁰.
    pub increase: Effects,
    pub decrease: Effects,
}

impl ParameterEffects {
    /// Size of the effect on response `r` (0: R1, 1: R2) for ranking: the larger |total|
    /// of the two perturbation signs.
    pub fn total_magnitude(&self, r: usize) -> f64 {
        self.increase.total[r].abs().max(self.decrease.total[r].abs())
    }
}

/// The whole analysis.
#[derive(Debug, Clone, serde::Serialize)]
pub struct Tornado {
    pub perturbation: f64,
    pub nominal: Responses,
    pub parameters: Vec<ParameterEffects>,
}

impl Tornado {
    /// Parameters of a group ranked by their total effect on response `r`, largest first.
    pub fn ranked(&self, group: Group, r: usize) -> Vec<&ParameterEffects> {
        let mut list: Vec<&ParameterEffects> = self.parameters.iter().filter(|p| p.group == group).collect();
        list.sort_by(|a, b| b.total_magnitude(r).total_cmp(&a.total_magnitude(r)));
        list
    }

    pub fn parameter(&self, symbol: &str) -> Option<&ParameterEffects> {
        self.parameters.iter().find(|p| p.symbol == symbol)
    }
}

/// Vertical apparent mass [kg] at `frequency_hz` straight from the reduced matrices: with the
/// support the only external force, F_V = Σ m_i z̈_i, so M_V = F_V / a₀ = Σ m_i z_i / z₀
/// (equation 16 by Newton's second law; z_i absolute centre-of-gravity displacements of
/// M q̈ + C q̇ + K q = f_k z₀ + f_c ż₀, equation 15). One 15 × 15 complex solve.
pub fn vertical_apparent_mass(reduced: &ReducedSystem, segment_mass_kg: &[f64], frequency_hz: f64) -> Option<Complex<f64>> {
    let w = 2.0 * std::f64::consts::PI * frequency_hz;
    let n = reduced.kinematics.mass.nrows();
    let dynamic = DMatrix::from_fn(n, n, |i, j| {
        Complex::new(reduced.stiffness[(i, j)] - w * w * reduced.kinematics.mass[(i, j)], w * reduced.damping[(i, j)])
    });
    // support z is support coordinate 1; forcing −(K_u + jω C_u − ω² M_u) per unit z₀
    let forcing = DVector::from_fn(n, |i, _| {
        -Complex::new(reduced.stiffness_support[(i, 1)] - w * w * reduced.kinematics.mass_support[(i, 1)], w * reduced.damping_support[(i, 1)])
    });
    let q = dynamic.lu().solve(&forcing)?;
    // coordinates per segment are (x, z, θ); no joints, so q is the reduced vector itself
    Some(segment_mass_kg.iter().enumerate().map(|(s, m)| q[3 * s + 1] * *m).sum())
}

/// R1 and R2 of a parameter set: the maximum of |M_V| within 2–20 Hz, bracketed on a log grid
/// of 48 points and refined by golden-section search to 10⁻⁶ Hz.
pub fn responses(parameters: &SemiSupineParameters) -> Result<Responses, PhysicsError> {
    parameters.validate()?;
    let (assembly, _) = super::assembly::build(parameters);
    let reduced = assembly.reduce()?;
    let modulus = |f: f64| {
        vertical_apparent_mass(&reduced, &parameters.segment_mass_kg, f)
            .map(|h| h.norm())
            .ok_or_else(|| PhysicsError::Failed(format!("dynamic stiffness singular at {f} Hz")))
    };
    let grid = frf::log_grid(2.0, 20.0, 48).map_err(|e| PhysicsError::Failed(e.to_string()))?;
    let values = grid.iter().map(|&f| modulus(f)).collect::<Result<Vec<_>, _>>()?;
    let i = (0..grid.len()).max_by(|&a, &b| values[a].total_cmp(&values[b])).unwrap_or(0);
    let (mut a, mut b) = (grid[i.saturating_sub(1)], grid[(i + 1).min(grid.len() - 1)]);
    let ratio = (5f64.sqrt() - 1.0) / 2.0;
    let (mut c, mut d) = (b - ratio * (b - a), a + ratio * (b - a));
    let (mut fc, mut fd) = (modulus(c)?, modulus(d)?);
    while b - a > 1e-6 {
        if fc > fd {
            b = d;
            d = c;
            fd = fc;
            c = b - ratio * (b - a);
            fc = modulus(c)?;
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + ratio * (b - a);
            fd = modulus(d)?;
        }
    }
    let f = 0.5 * (a + b);
    Ok(Responses { peak_apparent_mass_kg: modulus(f)?, peak_frequency_hz: f })
}

fn perturbed(base: &SemiSupineParameters, ids: &[ParameterId], factor: f64) -> SemiSupineParameters {
    let mut p = base.clone();
    for &id in ids {
        p.set(id, base.get(id) * factor);
    }
    p
}

/// Run the analysis for perturbation δ over the parameters χ of equation (28).
/// `progress` is called after each model evaluation with (done, total).
pub fn analyse(base: &SemiSupineParameters, delta: f64, mut progress: impl FnMut(usize, usize)) -> Result<Tornado, PhysicsError> {
    if !(delta.is_finite() && delta > 0.0 && delta < 1.0) {
        return Err(PhysicsError::InvalidValue { variable: "perturbation".into(), message: format!("{delta} must lie in (0, 1)") });
    }
    let ids = sensitivity_parameters();
    let n = ids.len();
    let nominal = responses(base)?;
    let total_runs = 2 * (n + n * (n - 1) / 2);
    let mut done = 0;
    let mut per_sign = Vec::with_capacity(2);
    for factor in [1.0 + delta, 1.0 - delta] {
        let mut single = Vec::with_capacity(n);
        for &id in &ids {
            single.push(responses(&perturbed(base, &[id], factor))?.relative_to(&nominal));
            done += 1;
            progress(done, total_runs);
        }
        // Σ_j ∅_ij per parameter i (equation 26), second-order residuals only.
        let mut interaction = vec![[0.0; 2]; n];
        for i in 0..n {
            for j in i + 1..n {
                let both = responses(&perturbed(base, &[ids[i], ids[j]], factor))?.relative_to(&nominal);
                for r in 0..2 {
                    let residual = both[r] - single[i][r] - single[j][r];
                    interaction[i][r] += residual;
                    interaction[j][r] += residual;
                }
                done += 1;
                progress(done, total_runs);
            }
        }
        let effects: Vec<Effects> = (0..n)
            .map(|i| Effects {
                individual: single[i],
                total: [single[i][0] + interaction[i][0], single[i][1] + interaction[i][1]],
                interaction: interaction[i],
            })
            .collect();
        per_sign.push(effects);
    }
    let parameters = ids
        .iter()
        .enumerate()
        .map(|(i, &id)| ParameterEffects {
            symbol: id.symbol(),
            name: id.variable_name(),
            group: Group::of(id.kind),
            nominal_value: base.get(id),
            increase: per_sign[0][i],
            decrease: per_sign[1][i],
        })
        .collect();
    Ok(Tornado { perturbation: delta, nominal, parameters })
}
