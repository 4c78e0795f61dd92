//! Why a build can fail.

use std::fmt;

/// The ways [`crate::Diagram::build`] can fail. Each maps to one C status code.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// A coordinate or radius is NaN, infinite, or larger in magnitude than
    /// [`crate::MAX_MAGNITUDE`] (1e50), where the predicates would overflow.
    NonFinite { index: usize },
    /// A radius is negative.
    NegativeRadius { index: usize },
    /// More balls than the 32-bit indices of the output model can address, or than memory allows.
    TooLarge { n: usize },
    /// The input is degenerate in a way the floating-point predicates cannot decide consistently
    /// (for example five balls tangent to one empty sphere); the diagram would be corrupt.
    Degenerate {
        detail: String,
        /// The input indices of the balls where the build met it, ascending (empty when it is
        /// not tied to particular balls).
        balls: Vec<u32>,
    },
    /// A bug: an internal invariant failed. The message says which.
    Internal { detail: String },
    /// The progress observer of [`crate::Diagram::build_with_progress`] asked to stop.
    Cancelled,
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NonFinite { index } => write!(f, "ball {index}: coordinate or radius is not finite (or beyond ±1e50)"),
            Error::NegativeRadius { index } => write!(f, "ball {index}: radius is negative"),
            Error::TooLarge { n } => write!(f, "{n} balls are more than evd can index"),
            Error::Degenerate { detail, balls } if balls.is_empty() => write!(f, "degenerate input: {detail}"),
            Error::Degenerate { detail, balls } => write!(f, "degenerate input: {detail} (balls {balls:?})"),
            Error::Internal { detail } => write!(f, "internal error: {detail}"),
            Error::Cancelled => write!(f, "build cancelled by its progress observer"),
        }
    }
}

impl std::error::Error for Error {}
