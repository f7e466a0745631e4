# odam_discover_tests(TARGET [FIXTURES f...] [ENVIRONMENT VAR=value...])
# Registers every GoogleTest case of TARGET with ctest, running with the Khronos validation
# layer (ODAM_VALIDATION=1), no persistent pipeline cache, and the extra environment given.
# gtest_discover_tests flattens its PROPERTIES list, which would keep only the first entry of
# an ENVIRONMENT or FIXTURES_REQUIRED list, so both are applied by a ctest include file instead.
include(GoogleTest)
function(odam_discover_tests target)
  cmake_parse_arguments(ARG "" "" "FIXTURES;ENVIRONMENT" ${ARGN})
  gtest_discover_tests(${target} TEST_LIST ${target}_tests DISCOVERY_TIMEOUT 60)
  set(env "ODAM_VALIDATION=1;ODAM_PIPELINE_CACHE=0;${ARG_ENVIRONMENT}")
  set(include_file ${CMAKE_CURRENT_BINARY_DIR}/${target}_environment.cmake)
  file(WRITE ${include_file}
    "if(${target}_tests)\n"
    "  set_tests_properties(\${${target}_tests} PROPERTIES ENVIRONMENT \"${env}\"\n"
    "    FIXTURES_REQUIRED \"${ARG_FIXTURES}\")\n"
    "endif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${include_file})
endfunction()
