//! Planar (sagittal) mechanics shared by the models: rigid bodies, linear springs and
//! dampers, rigid joints eliminated as constraints, linearised about the reference
//! configuration ([`multibody`]), and the state space of an assembly driven through its
//! supports ([`support_driven`]).

pub mod kinematics;
pub mod multibody;
pub mod support_driven;

/// Why an assembly cannot be reduced or driven through its supports. The messages say what
/// to change in the assembly or the input map.
#[derive(Debug, Clone, PartialEq)]
pub enum MechanicsError {
    /// The rigid joints' constraint equations are linearly dependent.
    RedundantConstraints { equations: usize, rank: usize },
    /// The constraint matrix has no pseudo-inverse (the linear algebra's message).
    ConstraintPseudoInverse(String),
    /// The input map does not have one row per support coordinate.
    InputMapRows { rows: usize },
    /// Every coordinate is fixed by joints.
    NoDegreeOfFreedom,
    /// The reduced stiffness has no inverse; `free_body` when the static load cannot be
    /// carried (a body held by no spring).
    SingularStiffness { free_body: bool },
    /// The reduced mass matrix has no Cholesky factor.
    MassNotPositiveDefinite,
    /// The inputs strain this element by a quasi-static support motion.
    SupportsMoveRelative { element: String },
    /// A damping matrix of the wrong size was added.
    DampingShape { rows: usize, columns: usize, expected: usize },
    /// The signals given for a state space do not fit its inputs or output rows.
    Signals(String),
    /// The assembled state space is not valid (the numerics' message).
    StateSpace(String),
}

impl std::fmt::Display for MechanicsError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            MechanicsError::RedundantConstraints { equations, rank } => write!(f, "constraints are redundant: {equations} equations, rank {rank}"),
            MechanicsError::ConstraintPseudoInverse(message) => write!(f, "constraint pseudo-inverse failed: {message}"),
            MechanicsError::InputMapRows { rows } => write!(f, "input map has {rows} rows, expected {}", multibody::SUPPORT_COORDINATES),
            MechanicsError::NoDegreeOfFreedom => f.write_str("the assembly has no degree of freedom"),
            MechanicsError::SingularStiffness { free_body: true } => {
                f.write_str("the stiffness matrix is singular: a body is not held by any spring (free rigid-body motion)")
            }
            MechanicsError::SingularStiffness { free_body: false } => f.write_str("the stiffness matrix is singular"),
            MechanicsError::MassNotPositiveDefinite => f.write_str("the mass matrix is not positive definite"),
            MechanicsError::SupportsMoveRelative { element } => write!(
                f,
                "the inputs move the supports relative to each other (element '{element}' is strained by a quasi-static \
                 support motion); a support-driven model needs one rigidly moving support frame"
            ),
            MechanicsError::DampingShape { rows, columns, expected } => {
                write!(f, "damping matrix is ({rows}, {columns}), expected ({expected}, {expected})")
            }
            MechanicsError::Signals(message) | MechanicsError::StateSpace(message) => f.write_str(message),
        }
    }
}

impl std::error::Error for MechanicsError {}
