# evd as a CMake package.
#
# Builds the Rust library with `cargo build --release --lib --package evd` (the package names
# the library alone: the workspace's default members include the CLI in cli/, which the C
# library does not need). Cargo decides what is stale, so the cargo step runs on every build
# and is a no-op when nothing changed. The results are wrapped in imported targets:
#
#   evd::evd         shared library  libevd.so (SONAME libevd.so.<major>, set by build.rs)
#   evd::evd_static  static library  libevd.a  (+ pthread, dl, m for the Rust std)
#
# Both carry the include directory with evd.h. Use it either
#   - in-tree:     add_subdirectory(path/to/evd)      then target_link_libraries(app evd::evd)
#   - installed:   find_package(evd CONFIG REQUIRED)  then target_link_libraries(app evd::evd)
#   - pkg-config:  pkg-config --cflags --libs evd
#
# Cargo: the `CARGO` environment variable (as set by rustup/cargo) or the cache variable
# CARGO_EXECUTABLE selects the cargo binary; its target directory is ${CMAKE_BINARY_DIR}/cargo.
cmake_minimum_required(VERSION 3.16)

# The version is the crate's: the first `version = "X.Y.Z"` line of Cargo.toml ([package]).
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml" _evd_version_line
     REGEX "^version[ \t]*=[ \t]*\"[0-9]+\\.[0-9]+\\.[0-9]+.*\"" LIMIT_COUNT 1)
if(NOT _evd_version_line MATCHES "\"([0-9]+)\\.([0-9]+)\\.([0-9]+)")
  message(FATAL_ERROR "evd: cannot find the package version in Cargo.toml")
endif()
set(_evd_version "${CMAKE_MATCH_1}.${CMAKE_MATCH_2}.${CMAKE_MATCH_3}")

project(evd VERSION ${_evd_version} LANGUAGES C
        DESCRIPTION "Euclidean (additively weighted) Voronoi diagram of 3D balls")

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# ---------------------------------------------------------------------------------------------
# cargo
if(NOT CARGO_EXECUTABLE)
  if(DEFINED ENV{CARGO} AND EXISTS "$ENV{CARGO}")
    set(_evd_cargo "$ENV{CARGO}")
  else()
    find_program(_evd_cargo NAMES cargo HINTS "$ENV{CARGO_HOME}/bin" "$ENV{HOME}/.cargo/bin")
  endif()
  if(NOT _evd_cargo)
    message(FATAL_ERROR "evd: cargo not found (set CARGO or CARGO_EXECUTABLE)")
  endif()
  set(CARGO_EXECUTABLE "${_evd_cargo}" CACHE FILEPATH "cargo used to build evd")
endif()

set(EVD_CARGO_TARGET_DIR "${CMAKE_BINARY_DIR}/cargo")
set(_evd_cargo_out "${EVD_CARGO_TARGET_DIR}/release")
# Staging directory: the libraries under their installed, versioned names, so that build-tree
# consumers find libevd.so.<major> at run time exactly as installed ones do.
set(EVD_LIBRARY_DIR "${CMAKE_BINARY_DIR}/evd-lib")
set(EVD_INCLUDE_DIR "${CMAKE_CURRENT_SOURCE_DIR}/include")

set(_evd_soname "libevd.so.${PROJECT_VERSION_MAJOR}")
set(_evd_so_real "libevd.so.${PROJECT_VERSION}")
set(_evd_staged_so "${EVD_LIBRARY_DIR}/${_evd_so_real}")
set(_evd_staged_a "${EVD_LIBRARY_DIR}/libevd.a")

add_custom_target(evd_cargo ALL
  COMMAND ${CMAKE_COMMAND} -E env "CARGO_TARGET_DIR=${EVD_CARGO_TARGET_DIR}"
          "${CARGO_EXECUTABLE}" build --release --lib --package evd
          --manifest-path "${CMAKE_CURRENT_SOURCE_DIR}/Cargo.toml"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${EVD_LIBRARY_DIR}"
  COMMAND ${CMAKE_COMMAND} -E copy_if_different "${_evd_cargo_out}/libevd.so" "${_evd_staged_so}"
  COMMAND ${CMAKE_COMMAND} -E copy_if_different "${_evd_cargo_out}/libevd.a" "${_evd_staged_a}"
  COMMAND ${CMAKE_COMMAND} -E create_symlink "${_evd_so_real}" "${EVD_LIBRARY_DIR}/${_evd_soname}"
  COMMAND ${CMAKE_COMMAND} -E create_symlink "${_evd_soname}" "${EVD_LIBRARY_DIR}/libevd.so"
  BYPRODUCTS "${_evd_cargo_out}/libevd.so" "${_evd_cargo_out}/libevd.a"
             "${_evd_staged_so}" "${_evd_staged_a}"
  WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}"
  USES_TERMINAL
  COMMENT "cargo build --release --lib --package evd (evd ${PROJECT_VERSION})"
  VERBATIM)

# Libraries the Rust standard library needs when evd is linked statically (glibc 2.34+ has
# pthread and dl inside libc, but naming them keeps older toolchains working).
set(EVD_STATIC_LINK_LIBRARIES pthread dl m)

add_library(evd::evd SHARED IMPORTED GLOBAL)
set_target_properties(evd::evd PROPERTIES
  IMPORTED_LOCATION "${_evd_staged_so}"
  IMPORTED_SONAME "${_evd_soname}"
  INTERFACE_INCLUDE_DIRECTORIES "${EVD_INCLUDE_DIR}")
add_dependencies(evd::evd evd_cargo)

add_library(evd::evd_static STATIC IMPORTED GLOBAL)
set_target_properties(evd::evd_static PROPERTIES
  IMPORTED_LOCATION "${_evd_staged_a}"
  IMPORTED_LINK_INTERFACE_LANGUAGES "C"
  INTERFACE_INCLUDE_DIRECTORIES "${EVD_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES "${EVD_STATIC_LINK_LIBRARIES}")
add_dependencies(evd::evd_static evd_cargo)

# ---------------------------------------------------------------------------------------------
# install: lib/libevd.so.X.Y.Z, lib/libevd.so.X -> , lib/libevd.so -> , lib/libevd.a,
# include/evd.h, lib/cmake/evd/{evdConfig,evdConfigVersion,evdTargets}.cmake, lib/pkgconfig/evd.pc
set(EVD_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/evd" CACHE STRING
    "Where evdConfig.cmake is installed, relative to the prefix")

install(FILES "${_evd_staged_so}"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}"
        PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                    WORLD_READ WORLD_EXECUTE)
# file(INSTALL) copies symlinks as symlinks.
install(FILES "${EVD_LIBRARY_DIR}/${_evd_soname}" "${EVD_LIBRARY_DIR}/libevd.so"
              "${_evd_staged_a}"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(FILES "${EVD_INCLUDE_DIR}/evd.h" DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")

# The targets file finds the prefix relative to its own location (relocatable install).
file(RELATIVE_PATH EVD_CMAKEDIR_TO_PREFIX
     "/prefix/${EVD_INSTALL_CMAKEDIR}" "/prefix")
set(EVD_TARGETS_LIBDIR "${CMAKE_INSTALL_LIBDIR}")
set(EVD_TARGETS_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
configure_file(cmake/evdTargets.cmake.in "${CMAKE_CURRENT_BINARY_DIR}/evdTargets.cmake" @ONLY)
configure_package_config_file(cmake/evdConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/evdConfig.cmake"
  INSTALL_DESTINATION "${EVD_INSTALL_CMAKEDIR}")
# 0.x releases keep the SONAME libevd.so.0, so "same major" is the matching compatibility rule.
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/evdConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/evdConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/evdConfigVersion.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/evdTargets.cmake"
        DESTINATION "${EVD_INSTALL_CMAKEDIR}")

# pkg-config: the prefix is substituted at install time, so `cmake --install --prefix P` writes
# the right paths even when P differs from CMAKE_INSTALL_PREFIX at configure time.
set(EVD_PC_PREFIX "@EVD_PC_PREFIX@")  # left in place for the install step
foreach(_d LIBDIR INCLUDEDIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${_d}}")
    set(EVD_PC_${_d} "${CMAKE_INSTALL_${_d}}")
  else()
    set(EVD_PC_${_d} "\${prefix}/${CMAKE_INSTALL_${_d}}")
  endif()
endforeach()
string(JOIN " " EVD_PC_LIBS_PRIVATE "-lpthread" "-ldl" "-lm")
configure_file(cmake/evd.pc.in "${CMAKE_CURRENT_BINARY_DIR}/evd.pc.tmpl" @ONLY)
install(CODE "
  file(READ \"${CMAKE_CURRENT_BINARY_DIR}/evd.pc.tmpl\" _evd_pc)
  string(REPLACE \"@EVD_PC_PREFIX@\" \"\${CMAKE_INSTALL_PREFIX}\" _evd_pc \"\${_evd_pc}\")
  file(WRITE \"${CMAKE_CURRENT_BINARY_DIR}/evd.pc\" \"\${_evd_pc}\")
")
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/evd.pc"
        DESTINATION "${CMAKE_INSTALL_LIBDIR}/pkgconfig")

# For a parent project that add_subdirectory()s evd.
get_directory_property(_evd_parent PARENT_DIRECTORY)
if(_evd_parent)
  set(evd_VERSION "${PROJECT_VERSION}" PARENT_SCOPE)
  set(EVD_LIBRARY_DIR "${EVD_LIBRARY_DIR}" PARENT_SCOPE)
  set(EVD_INCLUDE_DIR "${EVD_INCLUDE_DIR}" PARENT_SCOPE)
endif()
