//! Panic containment: every entry point runs its body through one of these wrappers, so no
//! panic unwinds into C. A failure or panic is recorded as this thread's last error.

use std::any::Any;
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::last_error;
use super::status::evd_status;

/// Why a call failed: the status to return and the message for `evd_last_error`.
#[derive(Debug)]
pub(crate) struct Failure {
    pub status: evd_status,
    pub message: String,
}

impl Failure {
    pub fn new(status: evd_status, message: impl Into<String>) -> Failure {
        Failure {
            status,
            message: message.into(),
        }
    }

    /// A required pointer argument `name` of `function` is NULL.
    pub fn null(function: &str, name: &str) -> Failure {
        Failure::new(
            evd_status::EVD_ERR_NULL_POINTER,
            format!("{function}: {name} is NULL"),
        )
    }
}

impl From<&crate::Error> for Failure {
    fn from(e: &crate::Error) -> Failure {
        Failure::new(evd_status::from(e), e.to_string())
    }
}

/// Runs `body`; returns `EVD_OK`, or the failure's status after recording its message. A panic in
/// `body` gives `EVD_ERR_INTERNAL` with the panic message recorded.
pub(crate) fn guard<F>(body: F) -> evd_status
where
    F: FnOnce() -> Result<(), Failure>,
{
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(Ok(())) => evd_status::EVD_OK,
        Ok(Err(failure)) => {
            last_error::set(&failure.message);
            failure.status
        }
        Err(payload) => {
            last_error::set(&format!("panic: {}", panic_message(&*payload)));
            drop_payload(payload);
            evd_status::EVD_ERR_INTERNAL
        }
    }
}

/// Runs an infallible `body`; on a panic records the message and returns `fallback`.
pub(crate) fn guard_value<T, F>(fallback: T, body: F) -> T
where
    F: FnOnce() -> T,
{
    match catch_unwind(AssertUnwindSafe(body)) {
        Ok(v) => v,
        Err(payload) => {
            last_error::set(&format!("panic: {}", panic_message(&*payload)));
            drop_payload(payload);
            fallback
        }
    }
}

/// The text of a panic payload (`panic!` gives a `&str` or a `String`).
pub(crate) fn panic_message(payload: &(dyn Any + Send)) -> &str {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s
    } else {
        "(panic payload is not a string)"
    }
}

/// Drops a panic payload without letting a panicking destructor unwind into C.
fn drop_payload(payload: Box<dyn Any + Send>) {
    if let Err(again) = catch_unwind(AssertUnwindSafe(move || drop(payload))) {
        std::mem::forget(again);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ffi::last_error::current;

    #[test]
    fn ok_body_gives_ok() {
        assert_eq!(guard(|| Ok(())), evd_status::EVD_OK);
    }

    #[test]
    fn failure_is_returned_and_recorded() {
        let s = guard(|| {
            Err(Failure::new(
                evd_status::EVD_ERR_DEGENERATE,
                "five on a sphere",
            ))
        });
        assert_eq!(s, evd_status::EVD_ERR_DEGENERATE);
        assert_eq!(current(), "five on a sphere");
    }

    #[test]
    fn str_panic_becomes_internal_with_message() {
        let s = guard(|| panic!("static boom"));
        assert_eq!(s, evd_status::EVD_ERR_INTERNAL);
        assert_eq!(current(), "panic: static boom");
    }

    #[test]
    fn string_panic_becomes_internal_with_message() {
        let k = 42;
        let s = guard(|| -> Result<(), Failure> { panic!("formatted boom {k}") });
        assert_eq!(s, evd_status::EVD_ERR_INTERNAL);
        assert_eq!(current(), "panic: formatted boom 42");
    }

    #[test]
    fn index_panic_is_contained() {
        let v: Vec<u32> = Vec::new();
        let s = guard(|| {
            let _ = v[usize::MAX / 2];
            Ok(())
        });
        assert_eq!(s, evd_status::EVD_ERR_INTERNAL);
        assert!(
            current().starts_with("panic: index out of bounds"),
            "{}",
            current()
        );
    }

    #[test]
    fn non_string_payload_is_contained() {
        let s = guard(|| std::panic::panic_any(17_u64));
        assert_eq!(s, evd_status::EVD_ERR_INTERNAL);
        assert_eq!(current(), "panic: (panic payload is not a string)");
    }

    #[test]
    fn payload_with_panicking_drop_is_contained() {
        struct Bomb;
        impl Drop for Bomb {
            fn drop(&mut self) {
                panic!("drop bomb");
            }
        }
        let s = guard(|| std::panic::panic_any(Bomb));
        assert_eq!(s, evd_status::EVD_ERR_INTERNAL);
    }

    #[test]
    fn guard_value_returns_fallback_on_panic() {
        assert_eq!(guard_value(7, || 3), 3);
        assert_eq!(guard_value(7, || -> i32 { panic!("value boom") }), 7);
        assert_eq!(current(), "panic: value boom");
    }
}
