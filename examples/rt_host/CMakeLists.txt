# A stand-alone application built against the installed library:
#   cmake -S examples/rt_host -B build/rt_host -DCMAKE_PREFIX_PATH=/where/antisway/is/installed
#   cmake --build build/rt_host && build/rt_host/rt_host --duration 5
cmake_minimum_required(VERSION 3.18)
project(antisway_rt_host LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Inside the antisway source tree (ANTISWAY_BUILD_EXAMPLES) the target already exists.
if(NOT TARGET antisway::antisway)
  find_package(antisway 0.2 REQUIRED)
endif()

add_executable(rt_host main.cpp)
target_link_libraries(rt_host PRIVATE antisway::antisway)
