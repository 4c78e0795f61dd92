//! Invariant checker (in progress).
