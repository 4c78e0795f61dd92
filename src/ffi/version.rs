//! `evd_version`.

use std::os::raw::c_char;

static VERSION_NUL: &str = concat!(env!("CARGO_PKG_VERSION"), "\0");

/// The version of the evd library, e.g. "0.1.0" (the crate version).
///
/// Ownership: the string is static, owned by evd, never NULL; do not free it. Never fails.
#[no_mangle]
pub extern "C" fn evd_version() -> *const c_char {
    super::guard::guard_value(VERSION_NUL.as_ptr().cast(), || VERSION_NUL.as_ptr().cast())
}

#[cfg(test)]
mod tests {
    #[test]
    fn version_is_the_crate_version() {
        let v = unsafe { std::ffi::CStr::from_ptr(super::evd_version()) };
        assert_eq!(v.to_str().unwrap(), crate::VERSION);
    }
}
