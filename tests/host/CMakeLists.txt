# Tests of host/ (one executable; every test runs with the validation layer).
# ODAM_HOST_TEST_DIRS picks folders of tests/host (every *_cli_test.cpp is kept): the CI sanitizer
# job builds the readers', evaluation's and back-end's tests and the CLI tests only
# (tools/test_sanitized.sh --ci), as the whole suite under ASan takes a 45-minute build.
set(ODAM_HOST_TEST_DIRS "" CACHE STRING "Folders of tests/host to build (e.g. io;eval;backend); empty for all")
if(ODAM_HOST_TEST_DIRS)
  file(GLOB_RECURSE host_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_cli_test.cpp)
  foreach(folder ${ODAM_HOST_TEST_DIRS})
    file(GLOB_RECURSE picked CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*_test.cpp)
    list(APPEND host_tests ${picked})
  endforeach()
  list(REMOVE_DUPLICATES host_tests)
else()
  file(GLOB_RECURSE host_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
endif()
if(host_tests)
  add_executable(odam_host_tests ${host_tests} ${PROJECT_SOURCE_DIR}/tests/support/vulkan_test.cpp)
  target_link_libraries(odam_host_tests PRIVATE odam_host odam_reference odam_reference_scenes GTest::gtest GTest::gtest_main)
  # The io tests write colour and 16-bit instance images.
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
  target_include_directories(odam_host_tests PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(odam_host_tests PRIVATE ${OpenCV_LIBS})

  # Checkpoints written by PyTorch itself (Debian's python3-torch), for the io tests.
  set(ODAM_TORCH_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with torch, to write the test checkpoints")
  set(io_fixtures ${CMAKE_CURRENT_BINARY_DIR}/io_fixtures)
  add_test(NAME io.checkpoint_fixtures
    COMMAND ${ODAM_TORCH_PYTHON} ${PROJECT_SOURCE_DIR}/tools/python/make_checkpoint_fixtures.py ${io_fixtures})
  set_tests_properties(io.checkpoint_fixtures PROPERTIES FIXTURES_SETUP io_fixtures)

  # The CLI tests (tests/support/cli_test.h) run the odam executable built beside them.
  target_compile_definitions(odam_host_tests PRIVATE "ODAM_CLI=\"$<TARGET_FILE:odam>\"" "ODAM_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
  add_dependencies(odam_host_tests odam)

  # Random ODAM detectors with PyTorch's outputs on an image (full and tiny), for the parity tests.
  set(detector_fixtures ${CMAKE_CURRENT_BINARY_DIR}/detector_fixtures)
  add_test(NAME detector.parity_fixtures
    COMMAND ${ODAM_TORCH_PYTHON} ${PROJECT_SOURCE_DIR}/tools/python/make_detector_fixtures.py ${detector_fixtures})
  set_tests_properties(detector.parity_fixtures PROPERTIES FIXTURES_SETUP detector_fixtures)

  # Random ODAM associators with association problems and PyTorch's answers, for the parity tests
  # and the `odam associate` test.
  set(associator_fixtures ${CMAKE_CURRENT_BINARY_DIR}/associator_fixtures)
  add_test(NAME associator.parity_fixtures
    COMMAND ${ODAM_TORCH_PYTHON} ${PROJECT_SOURCE_DIR}/tools/python/make_associator_fixtures.py ${associator_fixtures})
  set_tests_properties(associator.parity_fixtures PROPERTIES FIXTURES_SETUP associator_fixtures)

  odam_discover_tests(odam_host_tests FIXTURES io_fixtures detector_fixtures associator_fixtures
    ENVIRONMENT ODAM_IO_FIXTURES=${io_fixtures} ODAM_DETECTOR_FIXTURES=${detector_fixtures}
      ODAM_ASSOCIATOR_FIXTURES=${associator_fixtures})
endif()
