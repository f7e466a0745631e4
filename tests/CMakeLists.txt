# CPU references (Eigen, double precision): the independent answer every kernel is checked
# against.
file(GLOB reference_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/reference/*.cpp)
add_library(odam_reference STATIC ${reference_sources})
target_include_directories(odam_reference PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(odam_reference PUBLIC Eigen3::Eigen)

file(GLOB runtime_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/runtime/*_test.cpp)
add_executable(odam_runtime_tests ${runtime_tests} support/vulkan_test.cpp)
target_link_libraries(odam_runtime_tests PRIVATE odam_runtime odam_reference GTest::gtest GTest::gtest_main)
include(GoogleTest)
# Every test runs with the Khronos validation layer; a validation message fails the test.
gtest_discover_tests(odam_runtime_tests
  PROPERTIES ENVIRONMENT "ODAM_VALIDATION=1;ODAM_PIPELINE_CACHE=0"
  DISCOVERY_TIMEOUT 60)
