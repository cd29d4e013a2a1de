//! Planar (sagittal) multibody assembly, linearised about the reference configuration.
//!
//! Conventions: x forward, z up, y to the left; a body's rotation θ is its pitch about +y,
//! positive when it tips forward (flexion). A point at r from the centre of gravity moves
//! by θ·(r_z, −r_x) under a small rotation θ.
//!
//! Coordinates: rigid bodies have (x, z, θ) of their centre of gravity, point masses (x, z).
//! Supports (seat pan, floor) translate with prescribed motion u = (seat x, seat z, floor x,
//! floor z). Rigid joints are exact linear constraints G·[q; u] = 0, eliminated by a null-space
//! basis (reduced coordinates), never by penalty springs.

use super::kinematics::Kinematics;
use super::MechanicsError;
use std::sync::Arc;
use nalgebra::{DMatrix, DVector, Vector2};

/// Standard gravity [m/s²].
pub const GRAVITY_M_PER_S2: f64 = 9.806_65;

/// Where a spring or joint is attached.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Anchor {
    Body(usize),
    Seat,
    Floor,
}

/// Number of support coordinates: seat x, seat z, floor x, floor z.
pub const SUPPORT_COORDINATES: usize = 4;

/// A rigid body or point mass, at its reference position.
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    pub name: String,
    pub mass_kg: f64,
    /// Pitch moment of inertia about the centre of gravity [kg·m²]; `None` for a point mass.
    pub inertia_kg_m2: Option<f64>,
    /// Centre of gravity [m].
    pub cog_m: Vector2<f64>,
}

/// Where a spring or damper sits: its two anchors, the attachment point on each [m] (they may
/// differ: an element of finite length) and the axis its coefficients act along, fixed in the
/// reference configuration.
#[derive(Debug, Clone, PartialEq)]
pub struct BushingGeometry {
    pub name: String,
    pub a: Anchor,
    pub point_a_m: Vector2<f64>,
    pub b: Anchor,
    pub point_b_m: Vector2<f64>,
    /// Unit vector of the axial direction; the perpendicular is the axis turned by +90° in
    /// the (x, z) plane: (−n_z, n_x).
    pub axis: Vector2<f64>,
}

impl BushingGeometry {
    /// Attached at `point_a_m` on `a` and `point_b_m` on `b` [m], acting along z.
    pub fn vertical(name: impl Into<String>, a: Anchor, point_a_m: Vector2<f64>, b: Anchor, point_b_m: Vector2<f64>) -> Self {
        BushingGeometry { name: name.into(), a, point_a_m, b, point_b_m, axis: Vector2::new(0.0, 1.0) }
    }
}

/// A linear bushing between two anchors: translational stiffness along an axis and across
/// it, and a torsional stiffness on the relative rotation.
#[derive(Debug, Clone)]
pub struct Spring {
    pub geometry: BushingGeometry,
    pub axial_n_per_m: f64,
    pub perpendicular_n_per_m: f64,
    pub torsional_nm_per_rad: f64,
}

/// A linear viscous bushing between two anchors: damping coefficients on the relative
/// velocities instead of stiffnesses (the discrete dampers of lumped models such as those of
/// Gągorowski, Govindan et al. and Barbu, as opposed to the modal damping of Pankoke et al.).
#[derive(Debug, Clone)]
pub struct Damper {
    pub geometry: BushingGeometry,
    pub axial_n_s_per_m: f64,
    pub perpendicular_n_s_per_m: f64,
    pub torsional_nm_s_per_rad: f64,
}

/// A rigid joint: relative displacement of a common point along given directions is zero,
/// and optionally the relative rotation.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    pub name: String,
    pub a: Anchor,
    pub b: Anchor,
    pub point_m: Vector2<f64>,
    /// Directions (unit vectors) in which the point may not move relative between a and b.
    pub locked_directions: Vec<Vector2<f64>>,
    pub lock_rotation: bool,
}

impl Joint {
    /// A pin joint (hinge about y): both translations locked, rotation free.
    pub fn pin(name: &str, a: Anchor, b: Anchor, point_m: Vector2<f64>) -> Joint {
        Joint {
            name: name.to_string(),
            a,
            b,
            point_m,
            locked_directions: vec![Vector2::new(1.0, 0.0), Vector2::new(0.0, 1.0)],
            lock_rotation: false,
        }
    }
}

/// A constant load in the reference configuration: a force at a point and a pitch moment.
#[derive(Debug, Clone)]
pub struct Load {
    pub body: usize,
    pub point_m: Vector2<f64>,
    pub force_n: Vector2<f64>,
    pub moment_nm: f64,
}

/// The system before elimination of the constraints.
#[derive(Debug, Clone, Default)]
pub struct Assembly {
    pub bodies: Vec<Body>,
    pub springs: Vec<Spring>,
    pub dampers: Vec<Damper>,
    pub joints: Vec<Joint>,
    pub loads: Vec<Load>,
}

/// The linearised system in reduced coordinates η (q = T η + P u):
/// M η̈ + C η̇ + C_u u̇ + K η + K_u u = f  (f: constant loads incl. gravity; C, C_u from the
/// discrete [`Damper`]s, zero when there are none).
#[derive(Debug, Clone)]
pub struct ReducedSystem {
    /// What the bodies, joints and element geometry fix: the coordinates' offsets, the
    /// basis T and support map P (q = T η + P u), the masses M, M_u and the full mass.
    pub kinematics: Arc<Kinematics>,
    pub stiffness: DMatrix<f64>,
    pub stiffness_support: DMatrix<f64>,
    pub damping: DMatrix<f64>,
    pub damping_support: DMatrix<f64>,
    pub load: DVector<f64>,
}

/// Strain of a spring: rows (axial, perpendicular, torsional) acting on [q; u].
pub struct SpringStrain {
    pub rows: DMatrix<f64>,
}

impl Assembly {
    pub fn add_body(&mut self, body: Body) -> usize {
        self.bodies.push(body);
        self.bodies.len() - 1
    }

    /// The geometry of every spring, then of every damper, to move their attachment points.
    pub fn bushings_mut(&mut self) -> impl Iterator<Item = &mut BushingGeometry> {
        let springs = self.springs.iter_mut().map(|s| &mut s.geometry);
        springs.chain(self.dampers.iter_mut().map(|d| &mut d.geometry))
    }

    pub(super) fn coordinate_offsets(&self) -> (Vec<usize>, usize) {
        let mut offsets = Vec::with_capacity(self.bodies.len());
        let mut n = 0;
        for b in &self.bodies {
            offsets.push(n);
            n += if b.inertia_kg_m2.is_some() { 3 } else { 2 };
        }
        (offsets, n)
    }

    /// Row block (2 × (n + 4)) giving the displacement of a point attached to an anchor.
    pub fn point_displacement(&self, anchor: Anchor, point_m: &Vector2<f64>) -> DMatrix<f64> {
        let (offsets, n) = self.coordinate_offsets();
        let mut rows = DMatrix::zeros(2, n + SUPPORT_COORDINATES);
        match anchor {
            Anchor::Body(i) => {
                let o = offsets[i];
                rows[(0, o)] = 1.0;
                rows[(1, o + 1)] = 1.0;
                if self.bodies[i].inertia_kg_m2.is_some() {
                    let r = point_m - self.bodies[i].cog_m;
                    rows[(0, o + 2)] = r.y;
                    rows[(1, o + 2)] = -r.x;
                }
            }
            Anchor::Seat => {
                rows[(0, n)] = 1.0;
                rows[(1, n + 1)] = 1.0;
            }
            Anchor::Floor => {
                rows[(0, n + 2)] = 1.0;
                rows[(1, n + 3)] = 1.0;
            }
        }
        rows
    }

    /// Row (1 × (n + 4)) giving the rotation of an anchor (supports do not rotate).
    fn rotation(&self, anchor: Anchor) -> DMatrix<f64> {
        let (offsets, n) = self.coordinate_offsets();
        let mut row = DMatrix::zeros(1, n + SUPPORT_COORDINATES);
        if let Anchor::Body(i) = anchor {
            if self.bodies[i].inertia_kg_m2.is_some() {
                row[(0, offsets[i] + 2)] = 1.0;
            }
        }
        row
    }

    /// Strain rows of a spring: (axial elongation, perpendicular displacement of b relative
    /// to a, relative rotation θ_b − θ_a), linear in [q; u].
    pub fn spring_strain(&self, spring: &Spring) -> SpringStrain {
        self.bushing_strain(&spring.geometry)
    }

    /// Strain rows of a damper, as [`Assembly::spring_strain`]; applied to [q̇; u̇] they give
    /// the relative velocities the damping coefficients act on.
    pub fn damper_strain(&self, damper: &Damper) -> SpringStrain {
        self.bushing_strain(&damper.geometry)
    }

    fn bushing_strain(&self, geometry: &BushingGeometry) -> SpringStrain {
        let &BushingGeometry { a, point_a_m, b, point_b_m, axis: n, .. } = geometry;
        let relative = self.point_displacement(b, &point_b_m) - self.point_displacement(a, &point_a_m);
        let perpendicular = Vector2::new(-n.y, n.x);
        let width = relative.ncols();
        let mut rows = DMatrix::zeros(3, width);
        for c in 0..width {
            rows[(0, c)] = n.x * relative[(0, c)] + n.y * relative[(1, c)];
            rows[(1, c)] = perpendicular.x * relative[(0, c)] + perpendicular.y * relative[(1, c)];
        }
        let rotation = self.rotation(b) - self.rotation(a);
        rows.row_mut(2).copy_from(&rotation.row(0));
        SpringStrain { rows }
    }

    /// Eliminate the rigid joints and linearise: reduced mass, stiffness, load.
    pub fn reduce(&self) -> Result<ReducedSystem, MechanicsError> {
        self.reduce_reusing(None)
    }

    /// [`Assembly::reduce`] with the kinematics of an earlier reduction when they fit this
    /// assembly (same bodies, joints and element geometry): then only the coefficients'
    /// sums K = Σ (G T)ᵀ k (G T) (and C, K_u, C_u) and the load are formed anew.
    pub fn reduce_reusing(&self, previous: Option<&Arc<Kinematics>>) -> Result<ReducedSystem, MechanicsError> {
        let kinematics = match previous {
            Some(k) if k.fits(self) => Arc::clone(k),
            _ => Arc::new(Kinematics::new(self)?),
        };
        let k = &*kinematics;
        let spring_weights: Vec<f64> = self.springs.iter().flat_map(|s| [s.axial_n_per_m, s.perpendicular_n_per_m, s.torsional_nm_per_rad]).collect();
        let stiffness = Kinematics::weighted_product(&k.spring_columns, &spring_weights, &k.spring_rows);
        let stiffness_support = Kinematics::weighted_product(&k.spring_columns, &spring_weights, &k.spring_support_rows);
        let reduced = k.basis.ncols();
        // Without dampers the sums are zero: skipped (a model damped modally has none).
        let (damping, damping_support) = if self.dampers.is_empty() {
            (DMatrix::zeros(reduced, reduced), DMatrix::zeros(reduced, SUPPORT_COORDINATES))
        } else {
            let weights: Vec<f64> = self.dampers.iter().flat_map(|d| [d.axial_n_s_per_m, d.perpendicular_n_s_per_m, d.torsional_nm_s_per_rad]).collect();
            (Kinematics::weighted_product(&k.damper_columns, &weights, &k.damper_rows), Kinematics::weighted_product(&k.damper_columns, &weights, &k.damper_support_rows))
        };
        let load = k.basis.transpose() * self.full_load(&k.coordinate_offsets, k.full_size);
        Ok(ReducedSystem { kinematics, stiffness: symmetrize(stiffness), stiffness_support, damping: symmetrize(damping), damping_support, load })
    }

    /// The unreduced (diagonal) mass matrix of the bodies' coordinates.
    pub(super) fn full_mass(&self, offsets: &[usize], n: usize) -> DMatrix<f64> {
        let mut full_mass = DMatrix::zeros(n, n);
        for (i, b) in self.bodies.iter().enumerate() {
            let o = offsets[i];
            full_mass[(o, o)] = b.mass_kg;
            full_mass[(o + 1, o + 1)] = b.mass_kg;
            if let Some(j) = b.inertia_kg_m2 {
                full_mass[(o + 2, o + 2)] = j;
            }
        }
        full_mass
    }

    /// The unreduced load vector (gravity, applied loads) of the bodies' coordinates.
    fn full_load(&self, offsets: &[usize], n: usize) -> DVector<f64> {
        let mut load = DVector::zeros(n);
        for (i, b) in self.bodies.iter().enumerate() {
            load[offsets[i] + 1] -= b.mass_kg * GRAVITY_M_PER_S2;
        }
        for l in &self.loads {
            let d = self.point_displacement(Anchor::Body(l.body), &l.point_m);
            let generalized = d.columns(0, n).transpose() * l.force_n;
            load += generalized;
            let r = self.rotation(Anchor::Body(l.body));
            load += r.columns(0, n).transpose() * DVector::from_element(1, l.moment_nm);
        }
        load
    }

    /// The joints' constraint rows G over the bodies' and supports' coordinates.
    pub(super) fn constraint_matrix(&self, width: usize) -> DMatrix<f64> {
        // Constraint rows G [q; u] = 0.
        let mut constraint_rows: Vec<DMatrix<f64>> = Vec::new();
        for j in &self.joints {
            let relative = self.point_displacement(j.b, &j.point_m) - self.point_displacement(j.a, &j.point_m);
            for d in &j.locked_directions {
                let row = relative.row(0) * d.x + relative.row(1) * d.y;
                constraint_rows.push(DMatrix::from_row_slice(1, width, row.as_slice()));
            }
            if j.lock_rotation {
                constraint_rows.push(self.rotation(j.b) - self.rotation(j.a));
            }
        }
        let nc = constraint_rows.len();
        let mut g = DMatrix::zeros(nc, width);
        for (i, r) in constraint_rows.iter().enumerate() {
            g.row_mut(i).copy_from(&r.row(0));
        }
        g
    }
}

/// The null space T of G_q (coordinates that keep the joints closed) and the least-norm
/// particular solution P of G_q q = −G_u u (how the supports move the bodies).
pub(super) fn constraint_null_space(g_q: &DMatrix<f64>, g_u: &DMatrix<f64>, n: usize, nc: usize) -> Result<(DMatrix<f64>, DMatrix<f64>), MechanicsError> {
    // Null space of G_q by SVD (full V from the eigen-decomposition of G_qᵀG_q).
    if nc == 0 {
        Ok((DMatrix::identity(n, n), DMatrix::zeros(n, SUPPORT_COORDINATES)))
    } else {
        let gram = g_q.transpose() * g_q;
        let eig = nalgebra::SymmetricEigen::new(gram);
        let max_ev = eig.eigenvalues.iter().cloned().fold(0.0, f64::max);
        let tol = max_ev * 1e-12;
        let null: Vec<usize> = (0..n).filter(|&i| eig.eigenvalues[i] <= tol).collect();
        let rank = n - null.len();
        if rank != nc {
            return Err(MechanicsError::RedundantConstraints { equations: nc, rank });
        }
        let mut t = DMatrix::zeros(n, null.len());
        for (c, &i) in null.iter().enumerate() {
            t.column_mut(c).copy_from(&eig.eigenvectors.column(i));
        }
        // Particular solution of G_q q = −G_u u with the least norm.
        let pinv = g_q
            .clone()
            .pseudo_inverse(1e-12)
            .map_err(|e| MechanicsError::ConstraintPseudoInverse(e.to_string()))?;
        let p = -(pinv * g_u);
        Ok((t, p))
    }
}

/// (M + Mᵀ)/2 in M's own storage.
pub(super) fn symmetrize(mut m: DMatrix<f64>) -> DMatrix<f64> {
    crate::numerics::modal::symmetrise_in_place(&mut m);
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A pendulum pinned to the seat: one DOF, ω² = m g l / J_pivot is not present (no gravity
    /// stiffness); with a torsional spring k at the pin, ω² = k / (J + m l²).
    #[test]
    fn pinned_body_with_torsion_spring_has_the_pivot_inertia() {
        let mut a = Assembly::default();
        let l = 0.5;
        let b = a.add_body(Body {
            name: "rod".into(),
            mass_kg: 2.0,
            inertia_kg_m2: Some(0.1),
            cog_m: Vector2::new(0.0, l),
        });
        a.joints.push(Joint::pin("pivot", Anchor::Seat, Anchor::Body(b), Vector2::zeros()));
        a.springs.push(Spring {
            geometry: BushingGeometry::vertical("torsion", Anchor::Seat, Vector2::zeros(), Anchor::Body(b), Vector2::zeros()),
            axial_n_per_m: 0.0,
            perpendicular_n_per_m: 0.0,
            torsional_nm_per_rad: 30.0,
        });
        let r = a.reduce().unwrap();
        assert_eq!(r.kinematics.mass.nrows(), 1);
        let omega2 = r.stiffness[(0, 0)] / r.kinematics.mass[(0, 0)];
        let expected = 30.0 / (0.1 + 2.0 * l * l);
        assert!((omega2 - expected).abs() < 1e-9 * expected, "{omega2} vs {expected}");
    }

    /// Rigid translation of all supports stretches no spring.
    #[test]
    fn rigid_translation_of_the_supports_is_free_of_strain() {
        let mut a = Assembly::default();
        let b = a.add_body(Body { name: "m".into(), mass_kg: 1.0, inertia_kg_m2: Some(0.01), cog_m: Vector2::new(0.1, 0.2) });
        a.springs.push(Spring {
            geometry: BushingGeometry {
                name: "s".into(),
                a: Anchor::Seat,
                point_a_m: Vector2::new(0.0, 0.0),
                b: Anchor::Body(b),
                point_b_m: Vector2::new(0.05, 0.1),
                axis: Vector2::new(0.6, 0.8),
            },
            axial_n_per_m: 1000.0,
            perpendicular_n_per_m: 500.0,
            torsional_nm_per_rad: 10.0,
        });
        a.joints.push(Joint::pin("p", Anchor::Floor, Anchor::Body(b), Vector2::new(0.2, 0.2)));
        let r = a.reduce().unwrap();
        // Quasi-static response to a common translation (1, 2) of seat and floor.
        let u = DVector::from_vec(vec![1.0, 2.0, 1.0, 2.0]);
        let eta = -r.stiffness.clone().lu().solve(&(&r.stiffness_support * &u)).unwrap();
        let q = &r.kinematics.basis * eta + &r.kinematics.support_map * &u;
        assert!((q[0] - 1.0).abs() < 1e-9 && (q[1] - 2.0).abs() < 1e-9 && q[2].abs() < 1e-9, "{q}");
    }

    /// A point mass kept vertical by a slider on the floor, on a spring and a damper to the
    /// seat: the reduced system is the textbook oscillator m z̈ + c (ż − u̇) + k (z − u) = −m g.
    #[test]
    fn damper_gives_the_single_oscillator_damping_and_its_support_reaction() {
        let mut a = Assembly::default();
        let b = a.add_body(Body { name: "m".into(), mass_kg: 3.0, inertia_kg_m2: None, cog_m: Vector2::new(0.0, 0.4) });
        a.joints.push(Joint {
            name: "slider".into(),
            a: Anchor::Floor,
            b: Anchor::Body(b),
            point_m: Vector2::new(0.0, 0.4),
            locked_directions: vec![Vector2::new(1.0, 0.0)],
            lock_rotation: false,
        });
        let geometry = |name: &str| BushingGeometry::vertical(name, Anchor::Seat, Vector2::zeros(), Anchor::Body(b), Vector2::new(0.0, 0.4));
        a.springs.push(Spring {
            geometry: geometry("k"),
            axial_n_per_m: 1200.0,
            perpendicular_n_per_m: 0.0,
            torsional_nm_per_rad: 0.0,
        });
        a.dampers.push(Damper {
            geometry: geometry("c"),
            axial_n_s_per_m: 45.0,
            perpendicular_n_s_per_m: 0.0,
            torsional_nm_s_per_rad: 0.0,
        });
        let r = a.reduce().unwrap();
        assert_eq!(r.kinematics.mass.nrows(), 1);
        // the reduced coordinate is ±z: sign-free checks
        assert!((r.damping[(0, 0)] / r.kinematics.mass[(0, 0)] - 45.0 / 3.0).abs() < 1e-12);
        assert!((r.stiffness[(0, 0)] / r.kinematics.mass[(0, 0)] - 1200.0 / 3.0).abs() < 1e-9);
        // support velocity: only seat z feeds the damper, with the opposite sign of η̇
        assert!((r.damping_support[(0, 1)] + r.damping[(0, 0)]).abs() < 1e-12);
        for col in [0, 2, 3] {
            assert!(r.damping_support[(0, col)].abs() < 1e-12);
        }
        // no damper: zero damping
        a.dampers.clear();
        assert!(a.reduce().unwrap().damping.iter().all(|v| *v == 0.0));
    }
}
