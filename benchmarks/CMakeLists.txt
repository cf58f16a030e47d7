# Benchmarks (configure with -DANTISWAY_BUILD_BENCHMARKS=ON; `make bench` runs them all).
find_package(benchmark REQUIRED)

# Opt-in: compile the library and the benchmarks for the build machine's CPU. The default build
# stays portable (no -march); docs/performance.md reports both.
option(ANTISWAY_BENCH_NATIVE "Benchmarks: build the library and benchmarks with -march=native" OFF)
if(ANTISWAY_BENCH_NATIVE)
  target_compile_options(antisway PRIVATE -march=native)
endif()

add_executable(antisway_bench bench_core.cpp)
target_link_libraries(antisway_bench PRIVATE antisway::antisway benchmark::benchmark)

add_executable(antisway_bench_sensing bench_sensing.cpp)
target_link_libraries(antisway_bench_sensing PRIVATE antisway::antisway benchmark::benchmark)

add_executable(antisway_latency latency.cpp)
target_link_libraries(antisway_latency PRIVATE antisway::antisway)

add_executable(antisway_check_accuracy check_accuracy.cpp)
target_link_libraries(antisway_check_accuracy PRIVATE antisway::antisway)

foreach(t antisway_bench antisway_bench_sensing antisway_latency antisway_check_accuracy)
  target_compile_options(${t} PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
  if(ANTISWAY_BENCH_NATIVE)
    target_compile_options(${t} PRIVATE -march=native)
  endif()
endforeach()

# RealtimeLoop wake-up latency under load (benchmarks/rt_load.sh; docs/performance.md).
add_executable(antisway_rt_load rt_load.cpp)
target_link_libraries(antisway_rt_load PRIVATE antisway::antisway)
target_compile_options(antisway_rt_load PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

# Each trolley law on the hoisting plant while the rope is lowered (benchmarks/rope_schedule.sh;
# docs/controllers.md, "A changing rope length").
add_executable(antisway_rope_schedule rope_schedule.cpp)
target_link_libraries(antisway_rope_schedule PRIVATE antisway::antisway)
target_compile_options(antisway_rope_schedule PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)

# The sway filter on the issue's jog in a closed loop, on named and unnamed cranes (docs/operator.md).
add_executable(antisway_sway_filter_jog sway_filter_jog.cpp)
target_link_libraries(antisway_sway_filter_jog PRIVATE antisway::antisway)
target_compile_options(antisway_sway_filter_jog PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra>)
