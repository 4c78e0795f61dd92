//! Handing freed memory back to the system between the stages of a build.
//!
//! glibc's malloc serves an allocation from its heap, not from a mapping of its own, once a
//! freed mapping has raised its threshold (up to 32 MiB): after the first large temporary of
//! a build is freed, nearly every array below that size lives in the heap. Freed heap memory
//! below the top stays resident, so the preparation's temporaries (the renumbered balls, the
//! grid's points, the sort keys: about 97 of 156 bytes per ball resident at the start of
//! tracing at 1e6 balls) and later the scene stayed in the resident set for the whole build
//! while the large arrays went to new mappings. `malloc_trim` returns the free pages of every
//! arena; it took under a millisecond at 1e5 balls.

/// Returns the allocator's free memory to the system where the allocator is glibc's; elsewhere
/// does nothing.
pub(crate) fn release() {
    #[cfg(all(target_os = "linux", target_env = "gnu"))]
    // SAFETY: malloc_trim only gives back pages that malloc holds free, under malloc's own locks.
    unsafe {
        libc::malloc_trim(0);
    }
}
