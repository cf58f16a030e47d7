# One source file per concept; the list grows with the library.
file(GLOB ANTISWAY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(antisway STATIC ${ANTISWAY_SOURCES})
add_library(antisway::antisway ALIAS antisway)
target_include_directories(antisway PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(Threads REQUIRED)
target_link_libraries(antisway PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_options(antisway PRIVATE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>)
set_target_properties(antisway PROPERTIES POSITION_INDEPENDENT_CODE ON)
if(ANTISWAY_EIGEN_NO_MALLOC)
  # Eigen's malloc guard is an eigen_assert: keep assertions on in this build (-UNDEBUG).
  target_compile_definitions(antisway PUBLIC EIGEN_RUNTIME_NO_MALLOC)
  target_compile_options(antisway PUBLIC -UNDEBUG)
endif()
# The noise generator promises bit-identical numbers everywhere: no fused multiply-add.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/noise.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
