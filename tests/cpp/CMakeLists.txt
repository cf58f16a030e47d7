find_package(GTest REQUIRED)
include(GoogleTest)
# The test files to build: every test_*.cpp, or the list ANTISWAY_TEST_FILES names. The builds of
# .ci/run that run a subset (TSan: the threaded tests; armhf: the no-allocation, flush-to-zero and
# C ABI tests) compile only the files that hold it; .ci/cross_test.sh checks that the subset run
# there is the one the native build finds in the whole suite.
set(ANTISWAY_TEST_FILES "" CACHE STRING "Test files to build (names in tests/cpp, ;-separated); empty: every test_*.cpp")
if(ANTISWAY_TEST_FILES)
  list(TRANSFORM ANTISWAY_TEST_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ OUTPUT_VARIABLE ANTISWAY_TEST_SOURCES)
  foreach(f IN LISTS ANTISWAY_TEST_SOURCES)
    if(NOT EXISTS ${f})
      message(FATAL_ERROR "ANTISWAY_TEST_FILES names ${f}, which does not exist")
    endif()
  endforeach()
else()
  file(GLOB ANTISWAY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
endif()
add_executable(antisway_tests ${ANTISWAY_TEST_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/alloc_counter.cpp)
target_link_libraries(antisway_tests PRIVATE antisway::antisway GTest::gtest GTest::gtest_main)
gtest_discover_tests(antisway_tests DISCOVERY_TIMEOUT 60)
# test_config_reference.cpp reads the committed docs/configuration.md.
target_compile_definitions(antisway_tests PRIVATE ANTISWAY_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
target_compile_options(antisway_tests PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)

# The EIGEN_RUNTIME_NO_MALLOC tests alone, for the cross builds (make test-cross): the no-malloc
# library with only the one test file that needs it, instead of the whole suite a second time.
if(ANTISWAY_EIGEN_NO_MALLOC)
  add_executable(antisway_nomalloc_tests test_eigen_no_malloc.cpp)
  target_link_libraries(antisway_nomalloc_tests PRIVATE antisway::antisway GTest::gtest GTest::gtest_main)
  target_compile_options(antisway_nomalloc_tests PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
  gtest_discover_tests(antisway_nomalloc_tests TEST_PREFIX "nomalloc." DISCOVERY_TIMEOUT 60)
endif()

# The golden logs from C++ alone, on every platform (docs/platforms.md): antisway_golden_log runs
# the cases that export_cases.py wrote from the Python presets and writes the raw arrays; the host's
# python3 hashes them against golden_v01.json (the paper's scenarios) and golden_industrial.json
# (the industrial chain). In a cross build the first runs under the emulator, the second on the host
# (a plain path, not the imported Python3::Interpreter, which CMake would run under the emulator).
add_executable(antisway_golden_log golden/golden_log.cpp)
target_link_libraries(antisway_golden_log PRIVATE antisway::antisway)
target_compile_options(antisway_golden_log PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>)
find_package(Python3 COMPONENTS Interpreter REQUIRED)
set(ANTISWAY_GOLDEN_OUT ${CMAKE_CURRENT_BINARY_DIR}/golden_out)
add_test(NAME GoldenLog.Write COMMAND antisway_golden_log ${CMAKE_CURRENT_SOURCE_DIR}/golden/cases ${ANTISWAY_GOLDEN_OUT})
set_tests_properties(GoldenLog.Write PROPERTIES FIXTURES_SETUP golden_logs)
# A platform's cases that cannot be bit-identical (golden/platform_bounds.json, with the reason)
# are compared with the x86-64 program's arrays instead, within a bound: make test-cross passes
# the native build's output as ANTISWAY_GOLDEN_REFERENCE.
set(ANTISWAY_GOLDEN_REFERENCE "" CACHE PATH "x86-64 output of antisway_golden_log, for the bounded golden cases")
set(_golden_reference)
if(ANTISWAY_GOLDEN_REFERENCE)
  set(_golden_reference --reference ${ANTISWAY_GOLDEN_REFERENCE})
endif()
add_test(NAME GoldenLog.BitIdentical
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/golden/compare_golden.py ${ANTISWAY_GOLDEN_OUT}
                 ${PROJECT_SOURCE_DIR}/tests/python/data/golden_v01.json ${CMAKE_CURRENT_SOURCE_DIR}/golden/golden_industrial.json
                 --label ${CMAKE_SYSTEM_PROCESSOR} --bounds ${CMAKE_CURRENT_SOURCE_DIR}/golden/platform_bounds.json
                 ${_golden_reference})
set_tests_properties(GoldenLog.BitIdentical PROPERTIES FIXTURES_REQUIRED golden_logs)
