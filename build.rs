//! Build script: only gives the C shared library (cdylib) an ELF SONAME on Linux, so that
//! programs linked against `libevd.so` record `libevd.so.<major>` (the CMake install ships
//! libevd.so.X.Y.Z with the symlinks libevd.so.X and libevd.so). No other effect.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        let major = std::env::var("CARGO_PKG_VERSION_MAJOR").expect("set by cargo");
        println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libevd.so.{major}");
    }
}
