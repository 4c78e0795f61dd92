//! (in progress) every topology-deciding predicate.
