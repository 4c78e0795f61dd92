//! Building and freeing a diagram: `evd_options_default`, `evd_build`, `evd_diagram_free`.

use std::mem::size_of;
use std::os::raw::{c_int, c_void};

use super::guard::{guard, guard_value, Failure};
use super::layout::core_balls;
use super::status::evd_status;
use super::types::{evd_ball, evd_counts, evd_options, evd_progress};
use crate::{Ball, Diagram, Flow, Options, Progress};

/// A built diagram, opaque to C. Created by `evd_build`, owned by the caller from then on, and
/// released with `evd_diagram_free` (exactly once). The arrays handed out by the
/// `evd_diagram_*` accessors live inside it and are valid until it is freed. It is never
/// modified after `evd_build`, so several threads may read one diagram at the same time.
pub struct evd_diagram {
    pub(crate) counts: evd_counts,
    /// The core diagram: its arrays are lent to C as they are (`layout.rs`), and the geometry
    /// is computed from it on demand (`evd_diagram_edge_*`).
    pub(crate) core: Diagram,
}

/// Copies `src` into a new vector through `f`, failing with `EVD_ERR_TOO_LARGE` (instead of
/// aborting) when the memory cannot be reserved.
pub(crate) fn try_map<T, U>(src: &[T], what: &str, f: impl Fn(&T) -> U) -> Result<Vec<U>, Failure> {
    let mut out = Vec::new();
    out.try_reserve_exact(src.len()).map_err(|e| {
        Failure::new(
            evd_status::EVD_ERR_TOO_LARGE,
            format!("cannot allocate {} {what}: {e}", src.len()),
        )
    })?;
    out.extend(src.iter().map(f));
    Ok(out)
}

impl evd_diagram {
    /// Keeps the core diagram, with its per-ball records in C form.
    pub(crate) fn from_core(d: Diagram) -> Result<evd_diagram, Failure> {
        let counts = evd_counts {
            balls: d.balls().len(),
            hidden: d.hidden_count(),
            vertices: d.vertices().len(),
            edges: d.edges().len(),
            faces: d.faces().len(),
            components: d.components() as usize,
        };
        Ok(evd_diagram {
            counts,
            core: d,
        })
    }
}

/// Writes the default options into `*out` (today: `grid_cell = 0`, automatic; `progress` and
/// `user_data` NULL; `merge_within = 0`, nothing merged).
///
/// Ownership: `out` points to caller-owned memory; evd writes it only on success and keeps no
/// pointer. Returns `EVD_ERR_NULL_POINTER` if `out` is NULL.
///
/// # Safety
/// `out` must be NULL or valid for writing one `evd_options`.
#[no_mangle]
pub unsafe extern "C" fn evd_options_default(out: *mut evd_options) -> evd_status {
    guard(|| {
        if out.is_null() {
            return Err(Failure::null("evd_options_default", "out"));
        }
        // SAFETY: non-NULL and, by the contract, valid for writes.
        unsafe { out.write(evd_options::defaults()) };
        Ok(())
    })
}

/// The largest `n` that `evd_build` accepts before reading any ball: indices are `uint32_t` and
/// `EVD_NONE` is reserved, and the input array must fit in the address space.
fn check_n(n: usize) -> Result<(), Failure> {
    let too_large = |why: &str| {
        Failure::new(
            evd_status::EVD_ERR_TOO_LARGE,
            format!("evd_build: n = {n} {why}"),
        )
    };
    if n >= crate::NONE as usize {
        return Err(too_large("exceeds the 32-bit index space"));
    }
    match n.checked_mul(size_of::<evd_ball>()) {
        Some(bytes) if bytes <= isize::MAX as usize => Ok(()),
        _ => Err(too_large("balls do not fit in memory")),
    }
}

/// Builds the Euclidean Voronoi diagram of the `n` balls at `balls`.
///
/// Ownership: `balls` (n elements) and `opts` are borrowed for the duration of the call only;
/// evd copies them and keeps no pointer. On success `*out` receives a new diagram that the
/// caller owns and must release with `evd_diagram_free`. On failure `*out` is set to NULL
/// (whenever `out` itself is not NULL) and `evd_last_error()` describes the failure.
///
/// Arguments: `balls` may be NULL only when `n == 0` (an empty diagram); `opts` NULL means the
/// defaults. Failures: `EVD_ERR_NULL_POINTER` (`out` NULL, or `balls` NULL with `n > 0`),
/// `EVD_ERR_INVALID_OPTIONS`, `EVD_ERR_TOO_LARGE` (checked before `balls` is read),
/// `EVD_ERR_NON_FINITE`, `EVD_ERR_NEGATIVE_RADIUS`, `EVD_ERR_DEGENERATE`, `EVD_ERR_INTERNAL`,
/// `EVD_ERR_CANCELLED` (the progress callback returned nonzero).
/// Thread-safe: independent calls may run on several threads at once.
///
/// Progress: if `opts->progress` is not NULL, it is called on the calling thread, before
/// `evd_build` returns and never after, with `opts->user_data` (see `evd_progress_fn`). Invalid
/// arguments and balls fail before the first call.
///
/// # Safety
/// `balls` must be NULL or point to `n` readable, properly aligned `evd_ball`s; `opts` must be
/// NULL or point to a readable `evd_options`, whose `progress`, if not NULL, is a function of
/// that signature that may be called with its `user_data`; `out` must be NULL or valid for
/// writing a pointer.
#[no_mangle]
pub unsafe extern "C" fn evd_build(
    balls: *const evd_ball,
    n: usize,
    opts: *const evd_options,
    out: *mut *mut evd_diagram,
) -> evd_status {
    guard(|| {
        if out.is_null() {
            return Err(Failure::null("evd_build", "out"));
        }
        // SAFETY: non-NULL and, by the contract, valid for writes.
        unsafe { out.write(std::ptr::null_mut()) };
        if balls.is_null() && n > 0 {
            return Err(Failure::null("evd_build", &format!("balls (with n = {n})")));
        }
        check_n(n)?;
        let options = if opts.is_null() {
            evd_options::defaults()
        } else {
            // SAFETY: non-NULL and, by the contract, readable.
            unsafe { opts.read() }
        };
        let callback = (options.progress, options.user_data);
        let options = options.to_core().map_err(|m| {
            Failure::new(
                evd_status::EVD_ERR_INVALID_OPTIONS,
                format!("evd_build: {m}"),
            )
        })?;
        let input: &[evd_ball] = if n == 0 {
            &[]
        } else {
            // SAFETY: non-NULL, n * size_of::<evd_ball>() <= isize::MAX (check_n), and by the
            // contract `balls` points to n readable, aligned balls.
            unsafe { std::slice::from_raw_parts(balls, n) }
        };
        // SAFETY: `callback` is the caller's, who vouches for it by the contract above.
        let diagram = unsafe { build_reporting(core_balls(input), &options, callback) }
            .map_err(|e| build_failure(&e))?;
        let boxed = Box::new(evd_diagram::from_core(diagram)?);
        // SAFETY: as above.
        unsafe { out.write(Box::into_raw(boxed)) };
        Ok(())
    })
}

/// The failure of a core build; a cancellation is told in the terms of the C API.
fn build_failure(e: &crate::Error) -> Failure {
    match e {
        crate::Error::Cancelled => Failure::new(
            evd_status::EVD_ERR_CANCELLED,
            "evd_build: cancelled (the progress callback returned nonzero)",
        ),
        e => Failure::from(e),
    }
}

/// The C progress callback of `evd_options`, with its user data.
type Callback = (super::types::evd_progress_fn, *mut c_void);

/// Builds the core diagram, reporting to the C callback if there is one.
///
/// # Safety
/// The callback, if not NULL, must be safe to call with a valid `evd_progress` and `user_data`.
unsafe fn build_reporting(
    balls: &[Ball],
    options: &Options,
    (callback, user_data): Callback,
) -> Result<Diagram, crate::Error> {
    let Some(f) = callback else {
        return Diagram::build(balls, options);
    };
    let mut observer = |p: Progress| {
        let report = evd_progress::from(&p);
        // SAFETY: by this function's contract; `report` outlives the call.
        let answer: c_int = unsafe { f(&report, user_data) };
        if answer == 0 {
            Flow::Continue
        } else {
            Flow::Cancel
        }
    };
    Diagram::build_with_progress(balls, options, &mut observer)
}

/// Releases a diagram made by `evd_build`, with every array borrowed from it.
///
/// Ownership: takes back ownership of `d`; afterwards `d` and all arrays read from it are
/// dangling. `d == NULL` is a no-op. Freeing the same diagram twice is undefined behaviour.
///
/// # Safety
/// `d` must be NULL or a pointer returned by `evd_build` that has not been freed yet, and no
/// other thread may be using it.
#[no_mangle]
pub unsafe extern "C" fn evd_diagram_free(d: *mut evd_diagram) {
    guard_value((), || {
        if !d.is_null() {
            // SAFETY: by the contract, `d` came from Box::into_raw in evd_build and is freed once.
            drop(unsafe { Box::from_raw(d) });
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn n_limits() {
        assert!(check_n(0).is_ok());
        assert!(check_n(1000).is_ok());
        for n in [
            crate::NONE as usize,
            usize::MAX,
            usize::MAX / 32 + 1,
            1 << 40,
        ] {
            let f = check_n(n).unwrap_err();
            assert_eq!(f.status, evd_status::EVD_ERR_TOO_LARGE, "{n}");
        }
    }

    #[test]
    fn try_map_copies() {
        let v = try_map(&[1u32, 2, 3], "numbers", |x| x * 2).unwrap();
        assert_eq!(v, vec![2, 4, 6]);
        assert!(try_map(&[] as &[u32], "numbers", |x| *x)
            .unwrap()
            .is_empty());
    }
}
