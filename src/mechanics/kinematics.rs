//! What the bodies, the joints and the elements' geometry of an assembly fix, whatever the
//! element coefficients and the loads: the reduction q = T η + P u, the reduced mass and its
//! inverse, and each spring's and damper's strain rows on η and on u.
//!
//! A tunable change of a stiffness, a damping coefficient or a load then costs the weighted
//! sums K = Σ (G T)ᵀ k (G T) over the elements (three rows each) instead of the constraint
//! elimination again ([`super::multibody::Assembly::reduce_reusing`]).

use super::multibody::{constraint_null_space, symmetrize, Assembly, SUPPORT_COORDINATES};
use super::MechanicsError;
use crate::numerics::modal::{inverse_mass_factor, LastModes, ModalError, UndampedModes};
use nalgebra::DMatrix;
use std::sync::OnceLock;

/// Names of the reduced coordinates η and of their rates (see [`Kinematics::coordinate_names`]).
#[derive(Debug, Clone, PartialEq)]
pub struct CoordinateNames {
    /// "eta{k}_{body}_{x|z|pitch}": the body and direction of the full coordinate that
    /// coordinate k (1-based) moves most (its largest entry of T).
    pub coordinates: Vec<String>,
    /// "der(…)" of each coordinate's name.
    pub rates: Vec<String>,
}

/// The reduction of an assembly and the strain rows of its elements on it.
#[derive(Debug, Clone)]
pub struct Kinematics {
    /// The assembly it was made from (its coefficients and loads do not matter).
    source: Assembly,
    /// Offsets of each body's first coordinate in q, and the size of q.
    pub coordinate_offsets: Vec<usize>,
    pub full_size: usize,
    /// Null-space basis T (full × reduced) and particular support map P (full × 4).
    pub basis: DMatrix<f64>,
    pub support_map: DMatrix<f64>,
    /// Full mass matrix (diagonal) of q, the reduced mass M = TᵀM_qT, M_u = TᵀM_qP and M⁻¹.
    pub full_mass: DMatrix<f64>,
    pub mass: DMatrix<f64>,
    pub mass_support: DMatrix<f64>,
    pub mass_inverse: DMatrix<f64>,
    /// L⁻¹ for M = L Lᵀ: the reduction of the modes' eigenproblem
    /// ([`crate::numerics::modal::undamped_modes_with_inverse_factor`]).
    pub inverse_mass_factor: DMatrix<f64>,
    /// Strain rows (axial, perpendicular, torsional) of spring i on η: rows 3i to 3i + 2
    /// (G T), and on the support displacements u (G P + G_u).
    pub spring_rows: DMatrix<f64>,
    pub spring_support_rows: DMatrix<f64>,
    /// The same for the dampers (on the rates η̇ and u̇).
    pub damper_rows: DMatrix<f64>,
    pub damper_support_rows: DMatrix<f64>,
    /// (G T)ᵀ of the springs and of the dampers: the left factors of
    /// [`Kinematics::weighted_product`], transposed once.
    pub spring_columns: DMatrix<f64>,
    pub damper_columns: DMatrix<f64>,
    /// Formatted on first use and kept: every model on these kinematics has the same
    /// coordinates (a retune formats no names).
    names: OnceLock<CoordinateNames>,
    /// The undamped modes of the last stiffness solved on this mass ([`Kinematics::undamped_modes`]).
    last_modes: LastModes,
}

/// Three strain rows per element, on η and on u, for element strains `strains` (3 × (n + 4)).
fn element_rows(strains: impl Iterator<Item = DMatrix<f64>>, count: usize, t_aug: &DMatrix<f64>, p_aug: &DMatrix<f64>) -> (DMatrix<f64>, DMatrix<f64>) {
    let mut on_coordinates = DMatrix::zeros(3 * count, t_aug.ncols());
    let mut on_supports = DMatrix::zeros(3 * count, SUPPORT_COORDINATES);
    for (i, g) in strains.enumerate() {
        on_coordinates.rows_mut(3 * i, 3).copy_from(&(&g * t_aug));
        on_supports.rows_mut(3 * i, 3).copy_from(&(&g * p_aug));
    }
    (on_coordinates, on_supports)
}

impl Kinematics {
    /// Eliminates the joints of `assembly` and forms the element rows.
    pub fn new(assembly: &Assembly) -> Result<Self, MechanicsError> {
        let (offsets, n) = assembly.coordinate_offsets();
        let width = n + SUPPORT_COORDINATES;
        let full_mass = assembly.full_mass(&offsets, n);
        let g = assembly.constraint_matrix(width);
        let nc = g.nrows();
        let g_q = g.columns(0, n).into_owned();
        let g_u = g.columns(n, SUPPORT_COORDINATES).into_owned();
        let (basis, support_map) = constraint_null_space(&g_q, &g_u, n, nc)?;
        let mut t_aug = DMatrix::zeros(width, basis.ncols());
        t_aug.view_mut((0, 0), (n, basis.ncols())).copy_from(&basis);
        let mut p_aug = DMatrix::zeros(width, SUPPORT_COORDINATES);
        p_aug.view_mut((0, 0), (n, SUPPORT_COORDINATES)).copy_from(&support_map);
        for i in 0..SUPPORT_COORDINATES {
            p_aug[(n + i, i)] = 1.0;
        }
        let mass = basis.transpose() * &full_mass * &basis;
        let mass = symmetrize(mass);
        let mass_support = basis.transpose() * &full_mass * &support_map;
        let (mass_inverse, inverse_mass_factor) = if mass.is_empty() {
            (mass.clone(), mass.clone())
        } else {
            let inverse = mass.clone().cholesky().ok_or(MechanicsError::MassNotPositiveDefinite)?.inverse();
            (inverse, inverse_mass_factor(&mass).map_err(|_| MechanicsError::MassNotPositiveDefinite)?)
        };
        let springs = assembly.springs.iter().map(|s| assembly.spring_strain(s).rows);
        let (spring_rows, spring_support_rows) = element_rows(springs, assembly.springs.len(), &t_aug, &p_aug);
        let dampers = assembly.dampers.iter().map(|d| assembly.damper_strain(d).rows);
        let (damper_rows, damper_support_rows) = element_rows(dampers, assembly.dampers.len(), &t_aug, &p_aug);
        let source = Assembly { loads: Vec::new(), ..assembly.clone() };
        Ok(Kinematics {
            source,
            coordinate_offsets: offsets,
            full_size: n,
            basis,
            support_map,
            full_mass,
            mass,
            mass_support,
            mass_inverse,
            inverse_mass_factor,
            spring_columns: spring_rows.transpose(),
            damper_columns: damper_rows.transpose(),
            spring_rows,
            spring_support_rows,
            damper_rows,
            damper_support_rows,
            names: OnceLock::new(),
            last_modes: LastModes::default(),
        })
    }

    /// Whether these kinematics hold for `assembly`: the same bodies, joints and element
    /// geometry, in the same order (coefficients and loads may differ).
    pub fn fits(&self, assembly: &Assembly) -> bool {
        let s = &self.source;
        s.bodies == assembly.bodies
            && s.joints == assembly.joints
            && s.springs.len() == assembly.springs.len()
            && s.dampers.len() == assembly.dampers.len()
            && s.springs.iter().zip(&assembly.springs).all(|(a, b)| a.geometry == b.geometry)
            && s.dampers.iter().zip(&assembly.dampers).all(|(a, b)| a.geometry == b.geometry)
    }

    /// The undamped modes of `stiffness` (reduced) on this reduction's mass: those of the
    /// last stiffness solved if it is this one, bit for bit (a retune that leaves the
    /// stiffness as it was solves no eigenproblem), else solved ([`LastModes`]).
    pub fn undamped_modes(&self, stiffness: &DMatrix<f64>) -> Result<UndampedModes, ModalError> {
        self.last_modes.undamped_modes_with_inverse_factor(&self.inverse_mass_factor, stiffness)
    }

    /// The names of the reduced coordinates and their rates (see [`CoordinateNames`]).
    pub fn coordinate_names(&self) -> &CoordinateNames {
        self.names.get_or_init(|| {
            let offsets = &self.coordinate_offsets;
            let coordinates: Vec<String> = (0..self.basis.ncols())
                .map(|c| {
                    let imax = self.basis.column(c).iamax();
                    let body = offsets.iter().rposition(|&o| o <= imax).unwrap_or(0);
                    let dof = ["x", "z", "pitch"][imax - offsets[body]];
                    format!("eta{}_{}_{}", c + 1, self.source.bodies[body].name, dof)
                })
                .collect();
            let rates = coordinates.iter().map(|name| format!("der({name})")).collect();
            CoordinateNames { coordinates, rates }
        })
    }

    /// Rᵀ diag(w) S for element rows R (3 per element) given as Rᵀ (`columns`), weights w
    /// (three per element) and rows S of the same elements: e.g. K = Σ (G T)ᵀ k (G T).
    pub fn weighted_product(columns: &DMatrix<f64>, weights: &[f64], right: &DMatrix<f64>) -> DMatrix<f64> {
        let mut weighted = right.clone();
        for (r, &w) in weights.iter().enumerate() {
            weighted.row_mut(r).scale_mut(w);
        }
        columns * weighted
    }
}
