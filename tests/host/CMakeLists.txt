# Tests of host/ (one executable; every test runs with the validation layer).
file(GLOB_RECURSE host_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
if(host_tests)
  add_executable(odam_host_tests ${host_tests} ${PROJECT_SOURCE_DIR}/tests/support/vulkan_test.cpp)
  target_link_libraries(odam_host_tests PRIVATE odam_host odam_reference GTest::gtest GTest::gtest_main)
  gtest_discover_tests(odam_host_tests
    PROPERTIES ENVIRONMENT "ODAM_VALIDATION=1;ODAM_PIPELINE_CACHE=0"
    DISCOVERY_TIMEOUT 60)
endif()
