# Contact areas of a molecule through an installed evd:
#   cmake -S examples/contacts -B build/contacts -DCMAKE_PREFIX_PATH=<evd install prefix>
#   cmake --build build/contacts && build/contacts/contacts data/1crn.xyzr
# Without an argument the program reads the repository's data/1crn.xyzr.
cmake_minimum_required(VERSION 3.16)
project(evd_contacts_example LANGUAGES C)

find_package(evd 0.1 CONFIG REQUIRED)
message(STATUS "found evd ${evd_VERSION} in ${evd_DIR}")

add_executable(contacts contacts.c)
target_link_libraries(contacts evd::evd)
set_target_properties(contacts PROPERTIES C_STANDARD 11 C_STANDARD_REQUIRED ON)
target_compile_definitions(contacts PRIVATE
  EVD_DEFAULT_XYZR="${CMAKE_CURRENT_SOURCE_DIR}/../../data/1crn.xyzr")
