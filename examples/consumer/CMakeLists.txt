# A minimal consumer of an installed evd:
#   cmake -S examples/consumer -B build/consumer -DCMAKE_PREFIX_PATH=<evd install prefix>
#   cmake --build build/consumer && build/consumer/app
cmake_minimum_required(VERSION 3.16)
project(evd_consumer LANGUAGES C)

find_package(evd 0.1 CONFIG REQUIRED)
message(STATUS "found evd ${evd_VERSION} in ${evd_DIR}")

add_executable(app main.c)
target_link_libraries(app evd::evd)

# The same program linked statically (evd::evd_static brings the system libraries Rust needs).
add_executable(app_static main.c)
target_link_libraries(app_static evd::evd_static)
