# A C program (compiled by a C compiler) running a PLC-style fixed-cycle task through the C ABI
# only, against the installed package:
#   cmake -S examples/c_host -B build/c_host -DCMAKE_PREFIX_PATH=/where/antisway/is/installed
#   cmake --build build/c_host && build/c_host/c_host
cmake_minimum_required(VERSION 3.18)
project(antisway_c_host LANGUAGES C CXX)  # CXX: the static library needs the C++ runtime to link

set(CMAKE_C_STANDARD 99)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT TARGET antisway::antisway)
  find_package(antisway 0.2 REQUIRED)
endif()
add_executable(c_host main.c)
target_link_libraries(c_host PRIVATE antisway::antisway m)
set_target_properties(c_host PROPERTIES LINKER_LANGUAGE CXX)
target_compile_options(c_host PRIVATE -Wall -Wextra -pedantic -Werror)

# The PLCopen motion blocks driving a whole cycle, as an IEC 61131-3 program would (docs/operator.md).
add_executable(c_host_motion motion_blocks.c)
target_link_libraries(c_host_motion PRIVATE antisway::antisway m)
set_target_properties(c_host_motion PROPERTIES LINKER_LANGUAGE CXX)
target_compile_options(c_host_motion PRIVATE -Wall -Wextra -pedantic -Werror)

# Lowering the load during a move: the hoist's calls (ABI minor version 3, docs/c_api.md).
add_executable(c_host_hoist hoist.c)
target_link_libraries(c_host_hoist PRIVATE antisway::antisway m)
set_target_properties(c_host_hoist PROPERTIES LINKER_LANGUAGE CXX)
target_compile_options(c_host_hoist PRIVATE -Wall -Wextra -pedantic -Werror)
