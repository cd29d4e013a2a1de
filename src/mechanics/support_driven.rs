//! The linear response of a [`multibody`](super::multibody) assembly driven through its
//! supports by prescribed accelerations: the state-space builder shared by the lumped models
//! (the vertical chains and segment models of the papers), so that a model definition is its
//! bodies, springs and dampers, and the choice of outputs.
//!
//! Coordinates. With reduced coordinates η (q = Tη + Pu) and support displacements u, the
//! reduced equations are M η̈ + M_u ü + C η̇ + C_u u̇ + K η + K_u u = f. The static equilibrium
//! is η_s = K⁻¹ f, the quasi-static response to a support displacement η = S u with
//! S = −K⁻¹ K_u. The model is written in the dynamic coordinate y = η − η_s − S u, the motion
//! relative to the position the supports impose:
//!   M ÿ + C ẏ + K y = −(M S + M_u) ü,
//! which holds when the driven supports move rigidly together (then K S + K_u = 0 and
//! C S + C_u = 0: a rigid translation strains no spring and no damper). Inputs are absolute
//! support accelerations only, so no double integration of the input enters the response.
//! [`SupportDrivenModel::new`] checks that every input moves the supports rigidly.
//!
//! A model may instead let the floor move relative to the seat
//! ([`SupportMotion::FloorRelativeToSeat`], the feet on a floor that is driven apart from the
//! seat pan): the springs between them are then strained by the relative displacement
//! d = u_floor − u_seat (x, z), which joins the state as [y; ẏ; d; ḋ]; the damping must
//! still act on ẏ only (no damper strained by a support motion).
//!
//! State x = [y; ẏ] (or [y; ẏ; d; ḋ]). Output rows are returned as [`OutputRows`] (per state, per input, static
//! value), to be stacked into the model's [`StateSpace`].

use super::multibody::{Anchor, Assembly, BushingGeometry, ReducedSystem, SUPPORT_COORDINATES};
use super::kinematics::Kinematics;
use super::MechanicsError;
use std::sync::Arc;
use crate::numerics::state_space::{Signal, StateSpace};
use nalgebra::{DMatrix, DVector, Dyn, Vector2, LU};

/// How the supports the inputs drive may move against each other.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SupportMotion {
    /// Every input moves seat and floor rigidly together (checked: no element strained).
    Rigid,
    /// The floor moves relative to the seat: its displacement d = u_floor − u_seat (x, z)
    /// and rate ḋ are four more states after [y; ẏ]; springs may be strained by d, dampers
    /// may not (checked), and a common translation of all supports strains nothing.
    FloorRelativeToSeat,
}

/// Number of relative floor states: d_x, d_z, ḋ_x, ḋ_z.
pub const FLOOR_STATES: usize = 4;

/// The strain (axial, perpendicular, torsional) of one element, in rows per reduced
/// coordinate (3 × n), per unit support displacement with the body quasi-static (3 × 4,
/// zero for a common translation of all supports), and its static value (3 × 1).
#[derive(Debug, Clone)]
pub struct ElementStrain {
    pub per_coordinate: DMatrix<f64>,
    pub per_support: DMatrix<f64>,
    pub static_value: DVector<f64>,
}

/// Absolute accelerations of all full coordinates q [m/s², rad/s²]:
/// q̈ = per_coordinate·y + per_rate·ẏ + per_input·u, i.e. −T M⁻¹ K, −T M⁻¹ C and
/// (P − T M⁻¹ M_u)·input map.
#[derive(Debug, Clone)]
pub struct CoordinateAccelerations {
    pub per_coordinate: DMatrix<f64>,
    pub per_rate: DMatrix<f64>,
    pub per_input: DMatrix<f64>,
}

/// M⁻¹K and M⁻¹C of a support-driven model ([`SupportDrivenModel::mass_normalised`]).
#[derive(Debug, Clone)]
pub struct MassNormalised {
    pub stiffness: DMatrix<f64>,
    pub damping: DMatrix<f64>,
}

/// Rows of outputs y = static + state·x + input·u.
#[derive(Debug, Clone)]
pub struct OutputRows {
    pub state: DMatrix<f64>,
    pub input: DMatrix<f64>,
    pub static_value: DVector<f64>,
}

impl OutputRows {
    fn zeros(rows: usize, states: usize, inputs: usize) -> Self {
        OutputRows { state: DMatrix::zeros(rows, states), input: DMatrix::zeros(rows, inputs), static_value: DVector::zeros(rows) }
    }

    /// One row of these rows (e.g. the vertical component of a force).
    pub fn row(&self, i: usize) -> OutputRows {
        OutputRows {
            state: self.state.rows(i, 1).into_owned(),
            input: self.input.rows(i, 1).into_owned(),
            static_value: DVector::from_element(1, self.static_value[i]),
        }
    }

    /// These rows times a factor (e.g. a sign convention).
    pub fn scaled(mut self, factor: f64) -> OutputRows {
        self.state *= factor;
        self.input *= factor;
        self.static_value *= factor;
        self
    }
}

/// −`source` into `target` from (row, column) `corner`, column by column.
fn copy_negated(target: &mut DMatrix<f64>, corner: (usize, usize), source: &DMatrix<f64>) {
    let rows = target.nrows();
    for (j, column) in source.as_slice().chunks_exact(source.nrows().max(1)).enumerate() {
        let start = (corner.1 + j) * rows + corner.0;
        for (t, &v) in target.as_mut_slice()[start..start + column.len()].iter_mut().zip(column) {
            *t = -v;
        }
    }
}

/// −`m`, in its own storage.
fn negated(mut m: DMatrix<f64>) -> DMatrix<f64> {
    m.neg_mut();
    m
}

/// Three strain rows of one element, a view into the [`Kinematics`].
type StrainRows<'a> = nalgebra::DMatrixView<'a, f64>;

/// A linear, support-driven model of an assembly.
#[derive(Debug, Clone)]
pub struct SupportDrivenModel {
    pub assembly: Assembly,
    pub reduced: ReducedSystem,
    /// Static equilibrium η_s under gravity and the assembly's loads.
    pub eta_static: DVector<f64>,
    /// Quasi-static influence S (reduced × 4 support coordinates).
    pub influence: DMatrix<f64>,
    /// Support accelerations (seat x, seat z, floor x, floor z) per unit input (4 × inputs).
    pub input_map: DMatrix<f64>,
    /// Damping in reduced coordinates: the assembly's dampers plus any added with
    /// [`SupportDrivenModel::add_damping`].
    pub damping: DMatrix<f64>,
    /// Whether the floor moves relative to the seat (four more states).
    pub support_motion: SupportMotion,
    stiffness_lu: LU<f64, Dyn, Dyn>,
}

/// Names and units of the relative floor states d_x, d_z, ḋ_x, ḋ_z.
pub const FLOOR_STATE_SIGNALS: [(&str, &str); FLOOR_STATES] = [("floor_dx", "m"), ("floor_dz", "m"), ("floor_vx", "m/s"), ("floor_vz", "m/s")];
/// What the relative floor states are.
pub const FLOOR_STATE_DESCRIPTION: &str = "floor displacement/velocity relative to the seat";

/// Relative size below which a residual counts as zero.
const RIGIDITY_TOLERANCE: f64 = 1e-9;

impl SupportDrivenModel {
    /// Reduce the assembly, solve its static equilibrium and check that the supports the
    /// inputs drive move rigidly together. `input_map` is 4 × inputs: the support
    /// accelerations (seat x, seat z, floor x, floor z) per unit of each input.
    pub fn new(assembly: Assembly, input_map: DMatrix<f64>) -> Result<Self, MechanicsError> {
        Self::with_support_motion(assembly, input_map, SupportMotion::Rigid)
    }

    /// [`SupportDrivenModel::new`] with the given [`SupportMotion`]; for
    /// [`SupportMotion::FloorRelativeToSeat`] only the dampers must not be strained by the
    /// inputs, and no element by a common translation of the supports.
    pub fn with_support_motion(assembly: Assembly, input_map: DMatrix<f64>, support_motion: SupportMotion) -> Result<Self, MechanicsError> {
        Self::reusing(assembly, input_map, support_motion, None)
    }

    /// [`SupportDrivenModel::with_support_motion`] with the kinematics of an earlier model
    /// where they fit the assembly (a retune of coefficients or loads): the joints are not
    /// eliminated again ([`Assembly::reduce_reusing`]).
    pub fn reusing(assembly: Assembly, input_map: DMatrix<f64>, support_motion: SupportMotion, previous: Option<&Arc<Kinematics>>) -> Result<Self, MechanicsError> {
        if input_map.nrows() != SUPPORT_COORDINATES {
            return Err(MechanicsError::InputMapRows { rows: input_map.nrows() });
        }
        let reduced = assembly.reduce_reusing(previous)?;
        let n = reduced.kinematics.mass.nrows();
        if n == 0 {
            return Err(MechanicsError::NoDegreeOfFreedom);
        }
        let stiffness_lu = reduced.stiffness.clone().lu();
        let eta_static = stiffness_lu
            .solve(&reduced.load)
            .ok_or(MechanicsError::SingularStiffness { free_body: true })?;
        let influence = -stiffness_lu.solve(&reduced.stiffness_support).ok_or(MechanicsError::SingularStiffness { free_body: false })?;

        let model = SupportDrivenModel {
            damping: reduced.damping.clone(),
            assembly,
            reduced,
            eta_static,
            influence,
            input_map,
            support_motion,
            stiffness_lu,
        };
        model.check_support_motion()?;
        Ok(model)
    }

    /// Rigid: every input must translate the supports rigidly, no spring or damper strained
    /// by the quasi-static motion, so C S + C_u = 0 and the damping needs no support
    /// velocity. Floor relative to the seat: the dampers alone must satisfy this, and a common
    /// translation of seat and floor must strain no element (so the strain depends on d only).
    fn check_support_motion(&self) -> Result<(), MechanicsError> {
        let k = &*self.reduced.kinematics;
        let limit = RIGIDITY_TOLERANCE * self.input_map.amax().max(f64::MIN_POSITIVE);
        // Strain per unit support displacement with the body quasi-static: (G T) S + G P̃.
        let spring_motion = &k.spring_rows * &self.influence + &k.spring_support_rows;
        let damper_motion = &k.damper_rows * &self.influence + &k.damper_support_rows;
        let common = DMatrix::from_row_slice(SUPPORT_COORDINATES, 2, &[1.0, 0.0, 0.0, 1.0, 1.0, 0.0, 0.0, 1.0]);
        let springs: Vec<&str> = self.assembly.springs.iter().map(|s| s.geometry.name.as_str()).collect();
        let dampers: Vec<&str> = self.assembly.dampers.iter().map(|d| d.geometry.name.as_str()).collect();
        // All elements' strains in one product per motion (each row as the element's own
        // product gives it), checked in the order of the elements.
        let checked: Vec<(&[&str], DMatrix<f64>)> = match self.support_motion {
            SupportMotion::Rigid => vec![(&springs, &spring_motion * &self.input_map), (&dampers, &damper_motion * &self.input_map)],
            SupportMotion::FloorRelativeToSeat => {
                vec![(&springs, &spring_motion * &common), (&dampers, &damper_motion * &common), (&dampers, &damper_motion * &self.input_map)]
            }
        };
        for (names, strain) in checked {
            for (i, name) in names.iter().enumerate() {
                if strain.rows(3 * i, 3).amax() > limit {
                    return Err(MechanicsError::SupportsMoveRelative { element: name.to_string() });
                }
            }
        }
        Ok(())
    }

    /// [q; u] per reduced coordinate: (T; 0).
    fn basis_augmented(&self) -> DMatrix<f64> {
        let nq = self.reduced.kinematics.full_size;
        let n = self.dof();
        let mut x = DMatrix::zeros(nq + SUPPORT_COORDINATES, n);
        x.view_mut((0, 0), (nq, n)).copy_from(&self.reduced.kinematics.basis);
        x
    }

    /// Number of reduced coordinates (degrees of freedom).
    pub fn dof(&self) -> usize {
        self.reduced.kinematics.mass.nrows()
    }

    pub fn state_count(&self) -> usize {
        2 * self.dof() + self.floor_state_count()
    }

    /// Four relative floor states for [`SupportMotion::FloorRelativeToSeat`], else none.
    pub fn floor_state_count(&self) -> usize {
        match self.support_motion {
            SupportMotion::Rigid => 0,
            SupportMotion::FloorRelativeToSeat => FLOOR_STATES,
        }
    }

    /// M⁻¹ of the reduced mass matrix.
    pub fn mass_inverse(&self) -> &DMatrix<f64> {
        &self.reduced.kinematics.mass_inverse
    }

    /// K⁻¹ `rhs` (e.g. the quasi-static response to a load or a support coupling).
    pub fn solve_stiffness(&self, rhs: &DMatrix<f64>) -> Result<DMatrix<f64>, MechanicsError> {
        self.stiffness_lu.solve(rhs).ok_or(MechanicsError::SingularStiffness { free_body: false })
    }

    pub fn input_count(&self) -> usize {
        self.input_map.ncols()
    }

    /// Add a damping matrix in reduced coordinates (e.g. modal damping), acting on ẏ.
    pub fn add_damping(&mut self, damping: &DMatrix<f64>) -> Result<(), MechanicsError> {
        let n = self.dof();
        if damping.shape() != (n, n) {
            return Err(MechanicsError::DampingShape { rows: damping.nrows(), columns: damping.ncols(), expected: n });
        }
        self.damping += damping;
        Ok(())
    }

    /// Total mass of the bodies [kg].
    pub fn total_mass_kg(&self) -> f64 {
        self.assembly.bodies.iter().map(|b| b.mass_kg).sum()
    }

    /// M⁻¹K and M⁻¹C, which the state matrices and the coordinate accelerations share.
    pub fn mass_normalised(&self) -> MassNormalised {
        MassNormalised { stiffness: self.mass_inverse() * &self.reduced.stiffness, damping: self.mass_inverse() * &self.damping }
    }

    /// ẋ = A x + B u for x = [y; ẏ] (and d̈ = ü_floor − ü_seat for the floor states).
    pub fn state_matrices(&self) -> (DMatrix<f64>, DMatrix<f64>) {
        self.state_matrices_with(&self.mass_normalised())
    }

    /// [`SupportDrivenModel::state_matrices`] from M⁻¹K and M⁻¹C formed already.
    pub fn state_matrices_with(&self, normalised: &MassNormalised) -> (DMatrix<f64>, DMatrix<f64>) {
        let n = self.dof();
        let nu = self.input_count();
        let nx = self.state_count();
        let load = &self.reduced.kinematics.mass * &self.influence + &self.reduced.kinematics.mass_support;
        let minv_l = self.mass_inverse() * load * &self.input_map;
        let mut a = DMatrix::zeros(nx, nx);
        let mut b = DMatrix::zeros(nx, nu);
        for i in 0..n {
            a[(i, n + i)] = 1.0;
        }
        // The lower quarters and B's lower rows negated in place (no negated copies).
        copy_negated(&mut a, (n, 0), &normalised.stiffness);
        copy_negated(&mut a, (n, n), &normalised.damping);
        copy_negated(&mut b, (n, 0), &minv_l);
        if self.floor_state_count() > 0 {
            for i in 0..2 {
                a[(2 * n + i, 2 * n + 2 + i)] = 1.0;
                for col in 0..nu {
                    b[(2 * n + 2 + i, col)] = self.input_map[(2 + i, col)] - self.input_map[(i, col)];
                }
            }
        }
        (a, b)
    }

    /// Absolute accelerations of the full coordinates (see [`CoordinateAccelerations`]).
    pub fn coordinate_accelerations(&self) -> CoordinateAccelerations {
        self.coordinate_accelerations_with(&self.mass_normalised())
    }

    /// [`SupportDrivenModel::coordinate_accelerations`] from M⁻¹K and M⁻¹C formed already.
    pub fn coordinate_accelerations_with(&self, normalised: &MassNormalised) -> CoordinateAccelerations {
        let t = &self.reduced.kinematics.basis;
        CoordinateAccelerations {
            per_coordinate: negated(t * &normalised.stiffness),
            per_rate: negated(t * &normalised.damping),
            // T (M⁻¹ M_u): M⁻¹ M_u has four columns, T M⁻¹ as many as T.
            per_input: (&self.reduced.kinematics.support_map - t * (self.mass_inverse() * &self.reduced.kinematics.mass_support)) * &self.input_map,
        }
    }

    /// The strain of a spring (see [`ElementStrain`]).
    pub fn spring_strain(&self, spring: usize) -> ElementStrain {
        let k = &*self.reduced.kinematics;
        let per_coordinate = k.spring_rows.rows(3 * spring, 3).into_owned();
        let per_support = &per_coordinate * &self.influence + k.spring_support_rows.rows(3 * spring, 3);
        let static_value = &per_coordinate * &self.eta_static;
        ElementStrain { per_coordinate, per_support, static_value }
    }

    /// The generalized force on the reduced coordinates per unit displacement of the given
    /// support coordinates through one spring alone (n × columns): its share
    /// (G T)ᵀ k (G P) of K_u, e.g. to book the damping reaction of a contact with its support.
    pub fn spring_support_coupling(&self, spring: usize, support_columns: &[usize]) -> DMatrix<f64> {
        let s = &self.assembly.springs[spring];
        let g = self.assembly.spring_strain(s).rows;
        let ks = DMatrix::from_diagonal(&DVector::from_vec(vec![s.axial_n_per_m, s.perpendicular_n_per_m, s.torsional_nm_per_rad]));
        let nq = self.reduced.kinematics.full_size;
        let mut support = DMatrix::zeros(nq + SUPPORT_COORDINATES, support_columns.len());
        for (c, &j) in support_columns.iter().enumerate() {
            support.view_mut((0, c), (nq, 1)).copy_from(&self.reduced.kinematics.support_map.columns(j, 1));
            support[(nq + j, c)] = 1.0;
        }
        (&g * self.basis_augmented()).transpose() * &ks * (&g * &support)
    }

    /// A state-space model with the given outputs (rows and their signals, in order).
    pub fn state_space(&self, inputs: Vec<Signal>, outputs: Vec<(Signal, OutputRows)>) -> Result<StateSpace, MechanicsError> {
        let (a, b) = self.state_matrices();
        let (nx, nu) = (a.nrows(), b.ncols());
        if inputs.len() != nu {
            return Err(MechanicsError::Signals(format!("{} input signals for {nu} inputs", inputs.len())));
        }
        let ny: usize = outputs.iter().map(|(_, r)| r.state.nrows()).sum();
        if ny != outputs.len() {
            return Err(MechanicsError::Signals("each output signal needs exactly one row".into()));
        }
        let mut c = DMatrix::zeros(ny, nx);
        let mut d = DMatrix::zeros(ny, nu);
        let mut offset = DVector::zeros(ny);
        let mut signals = Vec::with_capacity(ny);
        for (i, (signal, rows)) in outputs.into_iter().enumerate() {
            c.row_mut(i).copy_from(&rows.state.row(0));
            d.row_mut(i).copy_from(&rows.input.row(0));
            offset[i] = rows.static_value[0];
            signals.push(signal);
        }
        let n = self.dof();
        let states = (0..n)
            .map(|i| Signal::new(format!("y{}", i + 1), "1", "reduced coordinate relative to the supports"))
            .chain((0..n).map(|i| Signal::new(format!("dy{}", i + 1), "1/s", "its rate")))
            .chain(FLOOR_STATE_SIGNALS.iter().take(self.floor_state_count()).map(|(name, unit)| Signal::new(*name, *unit, FLOOR_STATE_DESCRIPTION)))
            .collect();
        let model = StateSpace { a, b, c, d, output_offset: offset, states, inputs, outputs: signals };
        model.validate().map_err(|e| MechanicsError::StateSpace(e.to_string()))?;
        Ok(model)
    }

    /// Forces of a spring (axial, perpendicular, torsional: k × strain, tension positive),
    /// static preload included.
    pub fn spring_force_rows(&self, spring: usize) -> OutputRows {
        let s = &self.assembly.springs[spring];
        let k = &*self.reduced.kinematics;
        let rows = (k.spring_rows.rows(3 * spring, 3), k.spring_support_rows.rows(3 * spring, 3));
        self.bushing_force_rows(rows, [s.axial_n_per_m, s.perpendicular_n_per_m, s.torsional_nm_per_rad], false)
    }

    /// Forces of a damper (axial, perpendicular, torsional: c × strain rate), zero at rest.
    pub fn damper_force_rows(&self, damper: usize) -> OutputRows {
        let d = &self.assembly.dampers[damper];
        let k = &*self.reduced.kinematics;
        let rows = (k.damper_rows.rows(3 * damper, 3), k.damper_support_rows.rows(3 * damper, 3));
        self.bushing_force_rows(rows, [d.axial_n_s_per_m, d.perpendicular_n_s_per_m, d.torsional_nm_s_per_rad], true)
    }

    /// `coefficients[r]` × row r of an element's strain (rows on η and on u, from the
    /// kinematics): on the displacements with the static preload (a spring), or on the rates
    /// (a damper).
    fn bushing_force_rows(&self, (per_y, per_support): (StrainRows<'_>, StrainRows<'_>), coefficients: [f64; 3], on_rates: bool) -> OutputRows {
        let n = self.dof();
        let mut rows = OutputRows::zeros(3, self.state_count(), self.input_count());
        let first = if on_rates { n } else { 0 };
        for r in 0..3 {
            for c in 0..n {
                rows.state[(r, first + c)] = coefficients[r] * per_y[(r, c)];
            }
        }
        if self.floor_state_count() > 0 && !on_rates {
            // the strain of the relative floor displacement d (its rate strains no damper)
            let per_u = &per_y * &self.influence + per_support;
            for r in 0..3 {
                for i in 0..2 {
                    rows.state[(r, 2 * n + i)] = coefficients[r] * per_u[(r, 2 + i)];
                }
            }
        }
        if !on_rates {
            let static_strain = &per_y * &self.eta_static;
            for r in 0..3 {
                rows.static_value[r] = coefficients[r] * static_strain[r];
            }
        }
        rows
    }

    /// Absolute acceleration (x, z) of a point of a body [m/s²] (gravity not included):
    /// q̈ = −T M⁻¹ (K y + C ẏ) + (P − T M⁻¹ M_u) ü.
    pub fn point_acceleration_rows(&self, body: usize, point_m: &Vector2<f64>) -> OutputRows {
        let n = self.dof();
        let nq = self.reduced.kinematics.full_size;
        let g = self.assembly.point_displacement(Anchor::Body(body), point_m).columns(0, nq).into_owned(); // 2 × nq
        let t = &self.reduced.kinematics.basis;
        let per_y = -(&g * t * self.mass_inverse() * &self.reduced.stiffness);
        let per_ydot = -(&g * t * self.mass_inverse() * &self.damping);
        let per_u = &g * (&self.reduced.kinematics.support_map - t * self.mass_inverse() * &self.reduced.kinematics.mass_support) * &self.input_map;
        let mut rows = OutputRows::zeros(2, self.state_count(), self.input_count());
        rows.state.view_mut((0, 0), (2, n)).copy_from(&per_y);
        rows.state.view_mut((0, n), (2, n)).copy_from(&per_ydot);
        rows.input.copy_from(&per_u);
        rows
    }

    /// Dynamic displacement (x, z) of a point of a body relative to the supports [m]: the
    /// motion about the quasi-static position the supports impose (zero at rest).
    pub fn point_relative_displacement_rows(&self, body: usize, point_m: &Vector2<f64>) -> OutputRows {
        let n = self.dof();
        let g = self.assembly.point_displacement(Anchor::Body(body), point_m) * self.basis_augmented(); // 2 × n
        let mut rows = OutputRows::zeros(2, self.state_count(), self.input_count());
        rows.state.view_mut((0, 0), (2, n)).copy_from(&g);
        rows
    }

    /// Force (x, z) exerted on the bodies by a support through the springs and dampers
    /// attached to it, static part (weight carried) included. Rigid joints to the support
    /// carry constraint forces not counted here: model a support contact with springs.
    pub fn support_force_rows(&self, support: Anchor) -> OutputRows {
        let nx = self.state_count();
        let mut total = OutputRows::zeros(2, nx, self.input_count());
        let mut add = |axis: &Vector2<f64>, sign: f64, rows: &OutputRows| {
            // element forces (axial, perpendicular) along n and n⊥ = (−n_z, n_x)
            let perpendicular = Vector2::new(-axis.y, axis.x);
            for (component, direction) in [(0usize, *axis), (1usize, perpendicular)] {
                for xz in 0..2 {
                    let f = sign * direction[xz];
                    for c in 0..nx {
                        total.state[(xz, c)] += f * rows.state[(component, c)];
                    }
                    for c in 0..rows.input.ncols() {
                        total.input[(xz, c)] += f * rows.input[(component, c)];
                    }
                    total.static_value[xz] += f * rows.static_value[component];
                }
            }
        };
        // The strain is that of b relative to a: a tension k·e pulls b back towards a, so
        // the force on b is −k·e along the axis; on a it is +k·e.
        let springs = self.assembly.springs.iter().enumerate().map(|(i, s)| (&s.geometry, self.spring_force_rows(i)));
        let dampers = self.assembly.dampers.iter().enumerate().map(|(i, d)| (&d.geometry, self.damper_force_rows(i)));
        for (&BushingGeometry { a, b, axis, .. }, rows) in springs.chain(dampers) {
            if a == support && b != support {
                add(&axis, -1.0, &rows);
            } else if b == support && a != support {
                add(&axis, 1.0, &rows);
            }
        }
        total
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mechanics::multibody::{Body, Damper, Joint, Spring, GRAVITY_M_PER_S2};

    /// Two point masses in a vertical chain on the floor (sliders keep them vertical):
    /// floor –k1,c1– m1 –k2,c2– m2.
    fn two_mass_chain(k1: f64, c1: f64, k2: f64, c2: f64) -> (Assembly, [usize; 2]) {
        let mut a = Assembly::default();
        let m1 = a.add_body(Body { name: "m1".into(), mass_kg: 40.0, inertia_kg_m2: None, cog_m: Vector2::new(0.0, 0.5) });
        let m2 = a.add_body(Body { name: "m2".into(), mass_kg: 10.0, inertia_kg_m2: None, cog_m: Vector2::new(0.0, 1.0) });
        for (b, h) in [(m1, 0.5), (m2, 1.0)] {
            a.joints.push(Joint {
                name: "slider".into(),
                a: Anchor::Floor,
                b: Anchor::Body(b),
                point_m: Vector2::new(0.0, h),
                locked_directions: vec![Vector2::new(1.0, 0.0)],
                lock_rotation: false,
            });
        }
        let chain = [(("k1", "c1"), Anchor::Floor, 0.0, Anchor::Body(m1), 0.5, k1, c1), (("k2", "c2"), Anchor::Body(m1), 0.5, Anchor::Body(m2), 1.0, k2, c2)];
        for ((spring, damper), a_, pa, b_, pb, k, c) in chain {
            let geometry = BushingGeometry::vertical(spring, a_, Vector2::new(0.0, pa), b_, Vector2::new(0.0, pb));
            a.springs.push(Spring { geometry: geometry.clone(), axial_n_per_m: k, perpendicular_n_per_m: 0.0, torsional_nm_per_rad: 0.0 });
            a.dampers.push(Damper { geometry: BushingGeometry { name: damper.into(), ..geometry }, axial_n_s_per_m: c, perpendicular_n_s_per_m: 0.0, torsional_nm_s_per_rad: 0.0 });
        }
        (a, [m1, m2])
    }

    fn floor_z_input() -> DMatrix<f64> {
        DMatrix::from_column_slice(4, 1, &[0.0, 0.0, 0.0, 1.0])
    }

    /// Static floor force = weight; apparent mass → total mass at low frequency; the FRF of
    /// the two-mass chain equals the closed-form solution of its two equations of motion.
    #[test]
    fn two_mass_chain_matches_its_closed_form_response() {
        let (k1, c1, k2, c2) = (60e3, 900.0, 20e3, 150.0);
        let (assembly, [_, m2]) = two_mass_chain(k1, c1, k2, c2);
        let model = SupportDrivenModel::new(assembly, floor_z_input()).unwrap();
        let floor = model.support_force_rows(Anchor::Floor).row(1);
        let weight = 50.0 * GRAVITY_M_PER_S2;
        assert!((floor.static_value[0] - weight).abs() < 1e-9 * weight, "{}", floor.static_value[0]);
        let head = model.point_acceleration_rows(m2, &Vector2::new(0.0, 1.0)).row(1);
        let ss = model
            .state_space(vec![Signal::new("floor_az", "m/s2", "")], vec![(Signal::new("Fz", "N", ""), floor), (Signal::new("a2", "m/s2", ""), head)])
            .unwrap();
        for f in [0.01, 1.0, 3.0, 7.5, 20.0] {
            let w = 2.0 * std::f64::consts::PI * f;
            let h = ss.frequency_response(f).unwrap();
            // closed form: absolute displacements z1, z2 per unit floor displacement z0 = 1
            let s = nalgebra::Complex::new(0.0, w);
            let (ka, kb) = (k1 + c1 * s, k2 + c2 * s);
            let m = nalgebra::Matrix2::new(40.0 * s * s + ka + kb, -kb, -kb, 10.0 * s * s + kb);
            let rhs = nalgebra::Vector2::new(ka, nalgebra::Complex::new(0.0, 0.0));
            let z = m.lu().solve(&rhs).unwrap();
            // force on the bodies from the floor per unit floor acceleration s² z0
            let expected_force = ka * (nalgebra::Complex::new(1.0, 0.0) - z[0]) / (s * s);
            let expected_a2 = z[1];
            assert!((h[(0, 0)] - expected_force).norm() < 1e-6 * expected_force.norm(), "{f} Hz: {} vs {}", h[(0, 0)], expected_force);
            assert!((h[(1, 0)] - expected_a2).norm() < 1e-6 * expected_a2.norm(), "{f} Hz: {} vs {}", h[(1, 0)], expected_a2);
        }
        let low = ss.frequency_response(0.001).unwrap()[(0, 0)];
        assert!((low.re - 50.0).abs() < 1e-3 && low.im.abs() < 0.1, "apparent mass at 1 mHz {low}");
    }

    /// A vertical spring from the seat (above) to body `m2` at 1 m.
    fn spring_to_seat(m2: usize, axial_n_per_m: f64) -> Spring {
        Spring {
            geometry: BushingGeometry::vertical("to seat", Anchor::Seat, Vector2::new(0.0, 1.5), Anchor::Body(m2), Vector2::new(0.0, 1.0)),
            axial_n_per_m,
            perpendicular_n_per_m: 0.0,
            torsional_nm_per_rad: 0.0,
        }
    }

    /// Seat and floor driven independently strain the elements between them: refused.
    #[test]
    fn independent_supports_are_refused() {
        let (mut assembly, [_, m2]) = two_mass_chain(1e4, 10.0, 1e4, 10.0);
        assembly.springs.push(spring_to_seat(m2, 1e3));
        let err = SupportDrivenModel::new(assembly.clone(), floor_z_input()).unwrap_err();
        assert!(err.to_string().contains("relative to each other"), "{err}");
        // seat and floor moved together: accepted
        SupportDrivenModel::new(assembly, DMatrix::from_column_slice(4, 1, &[0.0, 1.0, 0.0, 1.0])).unwrap();
    }

    /// The floor driven apart from the seat: the relative floor displacement strains the
    /// spring to the seat, and the response to a floor displacement with the seat at rest is
    /// that of the chain floor–m1–m2–seat; a damper strained by the inputs is refused.
    #[test]
    fn floor_relative_to_seat_matches_the_closed_form_of_the_three_spring_chain() {
        let (k1, k2, k3) = (60e3, 20e3, 5e3);
        let (mut assembly, [_, m2]) = two_mass_chain(k1, 0.0, k2, 0.0);
        assembly.springs.push(spring_to_seat(m2, k3));
        let seat_and_floor_z = DMatrix::from_column_slice(4, 2, &[0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
        let err = SupportDrivenModel::with_support_motion(assembly.clone(), seat_and_floor_z.clone(), SupportMotion::FloorRelativeToSeat).unwrap_err();
        assert_eq!(err, MechanicsError::SupportsMoveRelative { element: "c1".into() });
        assembly.dampers.clear();
        let model = SupportDrivenModel::with_support_motion(assembly, seat_and_floor_z, SupportMotion::FloorRelativeToSeat).unwrap();
        assert_eq!(model.state_count(), 2 * model.dof() + FLOOR_STATES);
        let to_seat = model.spring_force_rows(2).row(0);
        let a2 = model.point_acceleration_rows(m2, &Vector2::new(0.0, 1.0)).row(1);
        let inputs = vec![Signal::new("seat_az", "m/s2", ""), Signal::new("floor_az", "m/s2", "")];
        let ss = model.state_space(inputs, vec![(Signal::new("F3", "N", ""), to_seat), (Signal::new("a2", "m/s2", ""), a2)]).unwrap();
        for f in [0.5, 2.0, 9.0] {
            let w = 2.0 * std::f64::consts::PI * f;
            // absolute displacements z1, z2 per unit floor displacement, seat at rest
            let m = nalgebra::Matrix2::new(k1 + k2 - 40.0 * w * w, -k2, -k2, k2 + k3 - 10.0 * w * w);
            let z = m.lu().solve(&nalgebra::Vector2::new(k1, 0.0)).unwrap();
            let h = ss.frequency_response(f).unwrap();
            let expected_force = k3 * z[1] / (-w * w); // per unit floor acceleration
            assert!((h[(0, 1)].re - expected_force).abs() < 1e-6 * expected_force.abs() && h[(0, 1)].im.abs() < 1e-9, "{f} Hz: {}", h[(0, 1)]);
            assert!((h[(1, 1)].re - z[1]).abs() < 1e-6 * z[1].abs(), "{f} Hz: {} vs {}", h[(1, 1)], z[1]);
        }
    }

    /// A body held by nothing has no static equilibrium.
    #[test]
    fn free_body_is_refused() {
        let mut a = Assembly::default();
        a.add_body(Body { name: "free".into(), mass_kg: 1.0, inertia_kg_m2: None, cog_m: Vector2::zeros() });
        let err = SupportDrivenModel::new(a, floor_z_input()).unwrap_err();
        assert!(err.to_string().contains("singular"), "{err}");
    }
}
