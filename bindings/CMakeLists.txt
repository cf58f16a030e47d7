find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)
file(GLOB ANTISWAY_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The docstrings: the /// comments of the C++ headers, written into a generated header of the
# build tree (tools/gen_docstrings.py) that the bindings include as "antisway_docstrings.hpp".
file(GLOB_RECURSE ANTISWAY_DOC_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/cpp/include/antisway/*.hpp)
set(ANTISWAY_DOCSTRINGS ${CMAKE_CURRENT_BINARY_DIR}/generated/antisway_docstrings.hpp)
add_custom_command(OUTPUT ${ANTISWAY_DOCSTRINGS}
  COMMAND ${Python_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tools/gen_docstrings.py --include ${PROJECT_SOURCE_DIR}/cpp/include
          --out ${ANTISWAY_DOCSTRINGS}
  DEPENDS ${ANTISWAY_DOC_HEADERS} ${PROJECT_SOURCE_DIR}/tools/gen_docstrings.py
  COMMENT "Generating the binding's docstrings from the headers' /// comments" VERBATIM)
pybind11_add_module(_core ${ANTISWAY_BINDING_SOURCES} ${ANTISWAY_DOCSTRINGS})
target_include_directories(_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# The version comes from the generated antisway/version.hpp (ANTISWAY_VERSION_STRING).
target_link_libraries(_core PRIVATE antisway::antisway)
install(TARGETS _core DESTINATION antisway)
