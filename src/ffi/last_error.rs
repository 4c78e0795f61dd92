//! The thread-local message of the last failed call, read with `evd_last_error`.

use std::cell::RefCell;
use std::ffi::CString;
use std::os::raw::c_char;

thread_local! {
    static LAST_ERROR: RefCell<CString> = RefCell::new(CString::default());
}

/// Records `message` as this thread's last error (interior NULs become spaces).
pub(crate) fn set(message: &str) {
    let text = CString::new(message.replace('\0', " ")).unwrap_or_default();
    // During thread teardown the slot may be gone; then there is nobody left to read it.
    let _ = LAST_ERROR.try_with(|slot| {
        if let Ok(mut slot) = slot.try_borrow_mut() {
            *slot = text;
        }
    });
}

/// This thread's last error as a Rust string (for tests).
#[cfg(test)]
pub(crate) fn current() -> String {
    LAST_ERROR.with(|slot| slot.borrow().to_string_lossy().into_owned())
}

/// The message of the last failed evd call on the calling thread, or "" if no call has failed on
/// this thread.
///
/// Ownership: the string belongs to evd and to the calling thread; never NULL; do not free it.
/// It stays valid until the next evd call on this thread (in practice it is replaced only by the
/// next failing call) and never outlives the thread. Successful calls do not clear it: check the
/// returned `evd_status` first, then read the message.
#[no_mangle]
pub extern "C" fn evd_last_error() -> *const c_char {
    static EMPTY: &[u8] = b"\0";
    super::guard::guard_value(EMPTY.as_ptr().cast(), || {
        LAST_ERROR
            .try_with(|slot| slot.borrow().as_ptr())
            .unwrap_or(EMPTY.as_ptr().cast())
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::ffi::CStr;

    fn read() -> String {
        unsafe { CStr::from_ptr(evd_last_error()) }
            .to_str()
            .unwrap()
            .to_owned()
    }

    #[test]
    fn empty_on_a_fresh_thread() {
        let s = std::thread::spawn(read).join().unwrap();
        assert_eq!(s, "");
    }

    #[test]
    fn set_replaces_and_nul_is_escaped() {
        std::thread::spawn(|| {
            set("first");
            assert_eq!(read(), "first");
            set("sec\0ond");
            assert_eq!(read(), "sec ond");
        })
        .join()
        .unwrap();
    }

    #[test]
    fn threads_do_not_share_messages() {
        set("main thread message");
        let other = std::thread::spawn(|| {
            set("other thread message");
            read()
        })
        .join()
        .unwrap();
        assert_eq!(other, "other thread message");
        assert_eq!(read(), "main thread message");
    }
}
