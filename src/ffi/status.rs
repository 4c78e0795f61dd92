//! Status codes returned by every fallible entry point, and their static messages.

use std::os::raw::{c_char, c_uint};

use crate::Error;

/// The result of an evd call. `EVD_OK` (0) is success; every other value is a failure, and then
/// `evd_last_error()` on the same thread describes it.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum evd_status {
    /// Success.
    EVD_OK = 0,
    /// A required pointer argument is NULL.
    EVD_ERR_NULL_POINTER = 1,
    /// A coordinate or radius is NaN, infinite, or larger in magnitude than 1e50.
    EVD_ERR_NON_FINITE = 2,
    /// A radius is negative.
    EVD_ERR_NEGATIVE_RADIUS = 3,
    /// n is too large to index with 32-bit indices or to allocate.
    EVD_ERR_TOO_LARGE = 4,
    /// The input is degenerate beyond what the floating-point predicates can decide.
    EVD_ERR_DEGENERATE = 5,
    /// A bug in evd, or a caught panic; `evd_last_error()` says what.
    EVD_ERR_INTERNAL = 6,
    /// An option is invalid (for example `grid_cell` negative, NaN or infinite).
    EVD_ERR_INVALID_OPTIONS = 7,
    /// An argument is out of range or does not fit the call (an index past the end, an edge of
    /// the wrong kind, a negative or non-finite bound).
    EVD_ERR_INVALID_ARGUMENT = 8,
    /// The progress callback of `evd_options` returned nonzero; no diagram was made.
    EVD_ERR_CANCELLED = 9,
}

use evd_status::*;

/// The integer that carries an `evd_status` into Rust. In the header it is spelled `evd_status`
/// (cbindgen renames it): a C enum is passed as an `unsigned int`-sized integer, and taking the
/// integer rather than the Rust enum keeps an out-of-range value from C defined behaviour.
pub type evd_status_code = c_uint;

/// All statuses, in code order (not exported: an associated const would leak into the header).
const ALL: [evd_status; 10] = [
    EVD_OK,
    EVD_ERR_NULL_POINTER,
    EVD_ERR_NON_FINITE,
    EVD_ERR_NEGATIVE_RADIUS,
    EVD_ERR_TOO_LARGE,
    EVD_ERR_DEGENERATE,
    EVD_ERR_INTERNAL,
    EVD_ERR_INVALID_OPTIONS,
    EVD_ERR_INVALID_ARGUMENT,
    EVD_ERR_CANCELLED,
];

impl evd_status {
    /// All statuses, in code order.
    pub fn all() -> [evd_status; 10] {
        ALL
    }

    /// The status with this code, if there is one.
    pub fn from_code(code: evd_status_code) -> Option<evd_status> {
        ALL.iter().copied().find(|s| *s as evd_status_code == code)
    }

    /// The static, NUL-terminated message of this status.
    fn message_bytes(self) -> &'static [u8] {
        match self {
            EVD_OK => b"ok\0",
            EVD_ERR_NULL_POINTER => b"a required pointer argument is NULL\0",
            EVD_ERR_NON_FINITE => b"a coordinate or radius is NaN, infinite or beyond 1e50\0",
            EVD_ERR_NEGATIVE_RADIUS => b"a radius is negative\0",
            EVD_ERR_TOO_LARGE => b"too many balls to index or allocate\0",
            EVD_ERR_DEGENERATE => b"input degenerate beyond what the predicates decide\0",
            EVD_ERR_INTERNAL => b"internal error (a bug in evd, or a caught panic)\0",
            EVD_ERR_INVALID_OPTIONS => b"invalid options\0",
            EVD_ERR_INVALID_ARGUMENT => b"an argument is out of range or does not fit the call\0",
            EVD_ERR_CANCELLED => b"the build was cancelled by its progress callback\0",
        }
    }
}

impl From<&Error> for evd_status {
    fn from(e: &Error) -> evd_status {
        match e {
            Error::NonFinite { .. } => EVD_ERR_NON_FINITE,
            Error::NegativeRadius { .. } => EVD_ERR_NEGATIVE_RADIUS,
            Error::TooLarge { .. } => EVD_ERR_TOO_LARGE,
            Error::Degenerate { .. } => EVD_ERR_DEGENERATE,
            Error::Internal { .. } => EVD_ERR_INTERNAL,
            Error::Cancelled => EVD_ERR_CANCELLED,
        }
    }
}

const UNKNOWN_STATUS: &[u8] = b"unknown evd_status\0";

/// A short English description of `s`.
///
/// Ownership: the string is static, owned by evd, never NULL; do not free it. A value that is
/// not one of the `EVD_*` status codes gives "unknown evd_status". Never fails.
#[no_mangle]
pub extern "C" fn evd_status_message(s: evd_status_code) -> *const c_char {
    let bytes = crate::ffi::guard::guard_value(UNKNOWN_STATUS, || {
        evd_status::from_code(s).map_or(UNKNOWN_STATUS, evd_status::message_bytes)
    });
    bytes.as_ptr().cast()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ffi::CStr;

    #[test]
    fn codes_are_the_spec_values() {
        for (i, s) in evd_status::all().iter().enumerate() {
            assert_eq!(*s as u32, i as u32);
            assert_eq!(evd_status::from_code(i as u32), Some(*s));
        }
        assert_eq!(evd_status::from_code(10), None);
        assert_eq!(evd_status::from_code(u32::MAX), None);
    }

    #[test]
    fn every_error_maps_to_its_status() {
        let cases = [
            (Error::NonFinite { index: 3 }, EVD_ERR_NON_FINITE),
            (Error::NegativeRadius { index: 0 }, EVD_ERR_NEGATIVE_RADIUS),
            (Error::TooLarge { n: 1 << 40 }, EVD_ERR_TOO_LARGE),
            (
                Error::Degenerate {
                    detail: "five cospherical".into(),
                    balls: vec![0, 1, 2, 3, 4],
                },
                EVD_ERR_DEGENERATE,
            ),
            (
                Error::Internal {
                    detail: "oops".into(),
                },
                EVD_ERR_INTERNAL,
            ),
            (Error::Cancelled, EVD_ERR_CANCELLED),
        ];
        for (e, s) in cases {
            assert_eq!(evd_status::from(&e), s, "{e}");
        }
    }

    #[test]
    fn messages_are_static_nonempty_and_distinct() {
        let mut seen = std::collections::HashSet::new();
        for s in evd_status::all() {
            let m = unsafe { CStr::from_ptr(evd_status_message(s as u32)) };
            let m = m.to_str().unwrap();
            assert!(!m.is_empty());
            assert!(seen.insert(m.to_owned()), "duplicate message {m}");
        }
        for code in [10, 1000, u32::MAX] {
            let m = unsafe { CStr::from_ptr(evd_status_message(code)) };
            assert_eq!(m.to_str().unwrap(), "unknown evd_status");
        }
    }
}
