# The Voronoi neighbours of each atom, from C++17, through an installed evd:
#   cmake -S examples/cpp -B build/cpp -DCMAKE_PREFIX_PATH=<evd install prefix>
#   cmake --build build/cpp && build/cpp/neighbours data/1crn.xyzr
cmake_minimum_required(VERSION 3.16)
project(evd_cpp_example LANGUAGES CXX)

find_package(evd 0.1 CONFIG REQUIRED)
message(STATUS "found evd ${evd_VERSION} in ${evd_DIR}")

add_executable(neighbours neighbours.cpp)
target_link_libraries(neighbours evd::evd)
set_target_properties(neighbours PROPERTIES CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON
  CXX_EXTENSIONS OFF)
