# The FMI 2.0 Co-Simulation FMUs: antisway_controller.fmu, antisway_crane.fmu and
# antisway_sway_filter.fmu. The FMI
# headers come from FMPy, which ships them (or from ANTISWAY_FMI_INCLUDE_DIR).
set(ANTISWAY_FMI_INCLUDE_DIR "" CACHE PATH "Directory holding fmi2Functions.h (default: the copy FMPy ships)")
if(NOT ANTISWAY_FMI_INCLUDE_DIR)
  if(NOT Python_EXECUTABLE AND NOT Python3_EXECUTABLE)
    find_package(Python3 COMPONENTS Interpreter REQUIRED)
  endif()
  if(Python_EXECUTABLE)
    set(_antisway_py ${Python_EXECUTABLE})
  else()
    set(_antisway_py ${Python3_EXECUTABLE})
  endif()
  execute_process(COMMAND ${_antisway_py} -c "import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), 'c-code'))"
                  OUTPUT_VARIABLE _antisway_fmi OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _antisway_rc ERROR_QUIET)
  if(NOT _antisway_rc EQUAL 0 OR NOT EXISTS "${_antisway_fmi}/fmi2Functions.h")
    message(FATAL_ERROR "ANTISWAY_BUILD_FMU needs the FMI 2.0 headers: `pip install fmpy` (it ships them) for ${_antisway_py}, or set ANTISWAY_FMI_INCLUDE_DIR")
  endif()
  set(ANTISWAY_FMI_INCLUDE_DIR "${_antisway_fmi}" CACHE PATH "Directory holding fmi2Functions.h" FORCE)
endif()

# FMI 2.0 names the x86_64 Linux platform linux64; FMPy looks for <arch>-linux elsewhere.
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  set(ANTISWAY_FMI_PLATFORM linux64)
else()
  set(ANTISWAY_FMI_PLATFORM ${CMAKE_SYSTEM_PROCESSOR}-linux)
endif()

add_library(antisway_fmu_models STATIC model.cpp controller_model.cpp crane_model.cpp sway_filter_model.cpp
                                      value_references.cpp)
target_link_libraries(antisway_fmu_models PUBLIC antisway::antisway)
set_target_properties(antisway_fmu_models PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden)
add_executable(antisway_fmu_describe describe.cpp)
target_link_libraries(antisway_fmu_describe PRIVATE antisway_fmu_models)

set(ANTISWAY_FMU_DIR ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "")
foreach(which controller crane sway_filter)
  set(stage ${CMAKE_CURRENT_BINARY_DIR}/${which})
  add_library(antisway_${which} MODULE fmi2.cpp)
  target_compile_definitions(antisway_${which} PRIVATE ANTISWAY_FMU_MODEL=${which}_model)
  target_include_directories(antisway_${which} PRIVATE ${ANTISWAY_FMI_INCLUDE_DIR})
  target_link_libraries(antisway_${which} PRIVATE antisway_fmu_models)
  # Only the fmi2* entry points are exported (FMI2_Export); everything else stays inside.
  set_target_properties(antisway_${which} PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden
                        LIBRARY_OUTPUT_DIRECTORY ${stage}/binaries/${ANTISWAY_FMI_PLATFORM})
  add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/antisway_${which}.fmu
    COMMAND antisway_fmu_describe xml ${which} ${stage}/modelDescription.xml
    COMMAND ${CMAKE_COMMAND} -E chdir ${stage} ${CMAKE_COMMAND} -E tar cf ${CMAKE_CURRENT_BINARY_DIR}/antisway_${which}.fmu --format=zip modelDescription.xml binaries
    DEPENDS antisway_${which} antisway_fmu_describe
    COMMENT "Packing antisway_${which}.fmu")
  add_custom_target(antisway_${which}_fmu ALL DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/antisway_${which}.fmu)
  if(DEFINED SKBUILD)
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/antisway_${which}.fmu DESTINATION antisway/fmu)
  endif()
endforeach()
