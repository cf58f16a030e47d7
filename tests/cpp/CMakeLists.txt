find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB ANTISWAY_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(antisway_tests ${ANTISWAY_TEST_SOURCES})
target_link_libraries(antisway_tests PRIVATE antisway::antisway GTest::gtest GTest::gtest_main)
gtest_discover_tests(antisway_tests DISCOVERY_TIMEOUT 60)
# test_config_reference.cpp reads the committed docs/configuration.md.
target_compile_definitions(antisway_tests PRIVATE ANTISWAY_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
