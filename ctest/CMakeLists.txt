# CGAL comparison and C API tests of evd (CTest).
#
#   cmake -S ctest -B build/ctest -DCMAKE_BUILD_TYPE=Release
#   cmake --build build/ctest -j2
#   ctest --test-dir build/ctest --output-on-failure      (-R dt_ | rt_ | api_ to select)
#
# or simply scripts/cgal-tests.sh. Needs Debian's cmake, libcgal-dev (CGAL 5.5), libgmp-dev,
# libmpfr-dev, valgrind, and cargo.
#
# evd is linked IN-TREE: this project add_subdirectory()s the repository's top-level
# CMakeLists.txt, which builds the crate with cargo (into build/ctest/cargo) and provides the
# imported targets evd::evd / evd::evd_static — exactly what a consumer using add_subdirectory
# sees. The installed package (find_package(evd CONFIG), pkg-config) is exercised separately by
# scripts/cgal-tests.sh with examples/consumer/.
#
# Tests (named by category):
#   dt_*   equal radii vs CGAL::Delaunay_triangulation_3      (src/dt_compare.cpp)
#   rt_*   weighted vs CGAL::Regular_triangulation_3 + exact certification (src/rt_compare.cpp)
#   cdt_*  face meshes vs CGAL::Constrained_Delaunay_triangulation_2 of the same samples
#          (src/cdt_compare.cpp)
#   api_*  header compiles alone (C11, C++17), statuses on bad input (diagram, edge geometry,
#          face meshes, measures), ASan+UBSan, valgrind (api/api_test.c)
cmake_minimum_required(VERSION 3.16)
project(evd_cgal_tests LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# CGAL translation units are slow to compile: -O2, no debug info in Release.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
set(CMAKE_C_FLAGS_RELEASE "-O2")
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)

# evd itself (the repository root), built by cargo.
add_subdirectory("${CMAKE_CURRENT_SOURCE_DIR}/.." evd)

set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.0 REQUIRED COMPONENTS Core)
find_library(GMP_LIBRARY NAMES gmp REQUIRED)
find_library(MPFR_LIBRARY NAMES mpfr REQUIRED)
message(STATUS "CGAL ${CGAL_VERSION}; GMP ${GMP_LIBRARY}; MPFR ${MPFR_LIBRARY}")

enable_testing()

set(EVD_REPO_ROOT "${CMAKE_CURRENT_SOURCE_DIR}/..")
# Inputs: data/ ships with the repository; ../shared/data/balls/ (next to the repository, where
# the project keeps its data sets) is used when present, for files data/ does not have.
set(EVD_SHARED_BALLS "${CMAKE_CURRENT_SOURCE_DIR}/../../shared/data/balls")
function(evd_input_file name out)
  if(EXISTS "${EVD_REPO_ROOT}/data/${name}")
    set(${out} "${EVD_REPO_ROOT}/data/${name}" PARENT_SCOPE)
  elseif(EXISTS "${EVD_SHARED_BALLS}/${name}")
    set(${out} "${EVD_SHARED_BALLS}/${name}" PARENT_SCOPE)
  else()
    message(WARNING "input ${name} found neither in data/ nor in ${EVD_SHARED_BALLS}: its tests are skipped")
    set(${out} "" PARENT_SCOPE)
  endif()
endfunction()

# ---------------------------------------------------------------------------------------------
# dt_: equal radii vs Delaunay
add_executable(dt_compare src/dt_compare.cpp)
target_link_libraries(dt_compare PRIVATE evd::evd CGAL::CGAL ${MPFR_LIBRARY} ${GMP_LIBRARY})

foreach(n 100 1000 10000)
  foreach(seed 1 2 3)
    add_test(NAME dt_random_n${n}_s${seed} COMMAND dt_compare dt_random_n${n}_s${seed} random ${n} ${seed} 1.5)
  endforeach()
endforeach()
foreach(protein 1crn 4hhb)
  evd_input_file(${protein}.xyzr _path)
  if(_path)
    add_test(NAME dt_${protein} COMMAND dt_compare dt_${protein} file "${_path}" 1.5)
  endif()
endforeach()

# Minimal inputs cut out of failing runs (see the comment at the top of each file).
foreach(case hull_sliver hull_sliver_degenerate)
  add_test(NAME dt_case_${case} COMMAND dt_compare dt_case_${case} file
           "${CMAKE_CURRENT_SOURCE_DIR}/cases/dt_${case}.xyzr" 1.5)
endforeach()

# ---------------------------------------------------------------------------------------------
# rt_: weighted vs Regular_triangulation_3 (weights r^2), with exact certification
add_executable(rt_compare src/rt_compare.cpp)
target_link_libraries(rt_compare PRIVATE evd::evd CGAL::CGAL CGAL::CGAL_Core ${MPFR_LIBRARY} ${GMP_LIBRARY})

# (a) radii within 1e-7 of 1.5: neighbour pairs must match exactly.
foreach(n 100 1000 10000)
  foreach(seed 1 2 3)
    add_test(NAME rt_equal_n${n}_s${seed} COMMAND rt_compare rt_equal_n${n}_s${seed} equal ${n} ${seed})
  endforeach()
endforeach()

# (b) molecular radii: Jaccard index of neighbour pairs (evd faces vs RT edges) >= floor.
# The power diagram is a different diagram, so 1.0 is not expected; the floor guards against
# regressions. Floors are set a little below the minimum MEASURED (rt_compare prints the value on
# every run, in its RESULT line); measured with the first tracer version, CGAL 5.5.1:
#   n = 50     40 seeds (1..40): min 0.8477, median 0.900, max 0.972   -> floor 0.84
#   n = 1000   17 seeds (1..20; 3 failed to build): min 0.8764, max 0.8989 -> floor 0.87
#   n = 10000  4 seeds (2, 5, 7, 8; 1, 3, 4, 6 failed to build): 0.8890 .. 0.8942 -> floor 0.885
#   1crn 0.9584, 4hhb 0.9546 (deterministic inputs)                        -> floor 0.95
set(EVD_JACCARD_FLOOR_N50 0.84)
set(EVD_JACCARD_FLOOR_N1000 0.87)
set(EVD_JACCARD_FLOOR_N10000 0.885)
set(EVD_JACCARD_FLOOR_PROTEIN 0.95)
foreach(n 50 1000 10000)
  foreach(seed 1 2 3 4 5)
    if(n EQUAL 10000 AND seed GREATER 3)
      continue()
    endif()
    add_test(NAME rt_mol_n${n}_s${seed}
             COMMAND rt_compare rt_mol_n${n}_s${seed} molecular ${n} ${seed} ${EVD_JACCARD_FLOOR_N${n}})
  endforeach()
endforeach()
foreach(protein 1crn 4hhb)
  evd_input_file(${protein}.xyzr _path)
  if(_path)
    add_test(NAME rt_${protein} COMMAND rt_compare rt_${protein} file "${_path}" ${EVD_JACCARD_FLOOR_PROTEIN})
  endif()
endforeach()

# rt_mol_n10000_s1 used to fail (EVD_ERR_DEGENERATE at a vertex with tangent radius ~4e6 on a
# nearly flat hull quadruple); far edge frames now order touches by height over the gates' plane
# and read their direction near the balls (src/height_order.rs), and it builds and passes.

# Minimal inputs cut out of failing runs; with four balls both diagrams have all 6 pairs.
foreach(case far_second_tangent_sphere hull_sliver_edge_frame hull_sliver_traced_edge)
  add_test(NAME rt_case_${case} COMMAND rt_compare rt_case_${case} file
           "${CMAKE_CURRENT_SOURCE_DIR}/cases/rt_${case}.xyzr" 1.0)
endforeach()

# ---------------------------------------------------------------------------------------------
# cdt_: evd's face meshes (faces of bounded regions) vs CGAL's constrained Delaunay triangulation
# of the same samples in the canonical plane; the last argument is max_edge_length (A).
add_executable(cdt_compare src/cdt_compare.cpp)
target_link_libraries(cdt_compare PRIVATE evd::evd CGAL::CGAL ${MPFR_LIBRARY} ${GMP_LIBRARY})

foreach(seed 1 2 3)
  add_test(NAME cdt_random_n50_s${seed} COMMAND cdt_compare cdt_random_n50_s${seed} random 50 ${seed} 0.5)
endforeach()
evd_input_file(1crn.xyzr _path)
if(_path)
  add_test(NAME cdt_1crn COMMAND cdt_compare cdt_1crn file "${_path}" 0.5)
endif()

# ---------------------------------------------------------------------------------------------
# api_: the C API
get_target_property(EVD_HEADER_DIR evd::evd INTERFACE_INCLUDE_DIRECTORIES)
set(_strict -Wall -Wextra -Wpedantic -Werror)
add_test(NAME api_header_c11
         COMMAND ${CMAKE_C_COMPILER} -std=c11 ${_strict} -I "${EVD_HEADER_DIR}" -fsyntax-only
                 "${CMAKE_CURRENT_SOURCE_DIR}/api/header_only.c")
add_test(NAME api_header_cxx17
         COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 ${_strict} -I "${EVD_HEADER_DIR}" -fsyntax-only
                 -x c++ "${CMAKE_CURRENT_SOURCE_DIR}/api/header_only.c")

set(_api_defs EVD_EXPECTED_VERSION="${evd_VERSION}")
add_executable(api_test api/api_test.c)
target_compile_options(api_test PRIVATE -Wall -Wextra)
target_compile_definitions(api_test PRIVATE ${_api_defs})
target_link_libraries(api_test PRIVATE evd::evd m)
add_test(NAME api_status COMMAND api_test)

# ASan + UBSan, against the static library (so the sanitizers see evd's allocations directly).
add_executable(api_test_asan api/api_test.c)
target_compile_options(api_test_asan PRIVATE -Wall -Wextra -g -O1 -fsanitize=address,undefined
                       -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_link_options(api_test_asan PRIVATE -fsanitize=address,undefined)
target_compile_definitions(api_test_asan PRIVATE ${_api_defs})
target_link_libraries(api_test_asan PRIVATE evd::evd_static m)
add_test(NAME api_asan COMMAND api_test_asan)
set_tests_properties(api_asan PROPERTIES ENVIRONMENT
  "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:halt_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")

# valgrind, against the shared library. Rust's std may keep "still reachable" blocks: allowed.
# valgrind.supp holds the (explained) false positives of optimised Rust code; nothing else.
find_program(VALGRIND_EXECUTABLE valgrind)
if(VALGRIND_EXECUTABLE)
  add_test(NAME api_valgrind
           COMMAND ${VALGRIND_EXECUTABLE} --error-exitcode=1 --leak-check=full
                   --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect
                   "--suppressions=${CMAKE_CURRENT_SOURCE_DIR}/valgrind.supp"
                   $<TARGET_FILE:api_test>)
else()
  message(WARNING "valgrind not found: api_valgrind will fail (apt-get install valgrind)")
  add_test(NAME api_valgrind COMMAND ${CMAKE_COMMAND} -E echo "valgrind not installed")
  set_tests_properties(api_valgrind PROPERTIES WILL_FAIL TRUE)
endif()
