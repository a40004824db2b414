# One Qt Test executable per area; each registered with CTest under a label
# (core, io, widgets, app) so that e.g. the sanitizer build can run `-L core`.
function(stampforge_add_test name)
  cmake_parse_arguments(ARG "" "LABEL;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE Qt6::Test ${ARG_LIBS})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_compile_definitions(${name} PRIVATE
    STAMPFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    STAMPFORGE_BINARY_DIR="${PROJECT_BINARY_DIR}")
  stampforge_target_defaults(${name})
  add_test(NAME ${name} COMMAND ${name})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABEL}" TIMEOUT ${ARG_TIMEOUT})
endfunction()

add_subdirectory(core)
add_subdirectory(io)
if(STAMPFORGE_BUILD_GUI)
  add_subdirectory(widgets)
  add_subdirectory(app)
endif()
add_subdirectory(bench)

# The layering rule of docs/architecture: core/ includes no GUI or VTK header,
# and no Qt outside core/io and core/script.
add_test(NAME layering
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckLayering.cmake)
set_tests_properties(layering PROPERTIES LABELS "core")
# The same check on a tree with one violation (core/sim including core/train)
# must report it: a check that cannot fail is no check.
add_test(NAME layering_catches_violation
  COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/fixtures/layering
          -P ${CMAKE_CURRENT_SOURCE_DIR}/CheckLayering.cmake)
set_tests_properties(layering_catches_violation PROPERTIES LABELS "core"
  PASS_REGULAR_EXPRESSION "KnowsTraining.h: the solvers know nothing of training")
