find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)
file(GLOB ANTISWAY_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(_core ${ANTISWAY_BINDING_SOURCES})
# The version comes from the generated antisway/version.hpp (ANTISWAY_VERSION_STRING).
target_link_libraries(_core PRIVATE antisway::antisway)
install(TARGETS _core DESTINATION antisway)
