# Your own controller in the simulator, built against the installed library:
#   cmake -S examples/custom_controller -B build/custom -DCMAKE_PREFIX_PATH=/where/antisway/is/installed
#   cmake --build build/custom && build/custom/custom_controller
cmake_minimum_required(VERSION 3.18)
project(antisway_custom_controller LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

if(NOT TARGET antisway::antisway)
  find_package(antisway 0.2 REQUIRED)
endif()

add_executable(custom_controller main.cpp)
target_link_libraries(custom_controller PRIVATE antisway::antisway)
