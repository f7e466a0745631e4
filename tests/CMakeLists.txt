file(GLOB runtime_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/runtime/*_test.cpp)
add_executable(odam_runtime_tests ${runtime_tests} support/vulkan_test.cpp)
target_link_libraries(odam_runtime_tests PRIVATE odam_runtime odam_reference GTest::gtest GTest::gtest_main)
include(OdamTesting)
odam_discover_tests(odam_runtime_tests)
# The kernel tests again at llvmpipe's 8-lane subgroups: on a CPU with AVX-512 the run above has
# 16 lanes (runtime/adapter.h, kCpuVectorWidthVar), and the cpu tier's tiles follow the lanes.
add_test(NAME runtime.kernels_at_8_lanes
         COMMAND odam_runtime_tests "--gtest_filter=Configs/*:CpuTier/*:Capabilities.*" --gtest_brief=1)
set_tests_properties(runtime.kernels_at_8_lanes PROPERTIES TIMEOUT 900
  ENVIRONMENT "ODAM_VALIDATION=1;ODAM_PIPELINE_CACHE=0;LP_NATIVE_VECTOR_WIDTH=256")
add_subdirectory(host)
add_subdirectory(sanitizers)

# The layer check (cmake/OdamLayers.cmake) stops at an include against the order: io/ including
# eval/ is refused, naming the file and the header; io/ including core/ passes.
set(layers_scratch ${CMAKE_CURRENT_BINARY_DIR}/layers_scratch)
add_test(NAME layers.upward_include_is_refused COMMAND sh -c
  "rm -rf '${layers_scratch}' && mkdir -p '${layers_scratch}/io' && printf '#include \"host/core/box3d.h\"\\n#include \"host/eval/protocol.h\"\\n' > '${layers_scratch}/io/bad.cpp' && ${CMAKE_COMMAND} -DROOT=${layers_scratch} -DFOLDER=io -DALLOWED=core -P ${PROJECT_SOURCE_DIR}/cmake/OdamLayers.cmake")
set_tests_properties(layers.upward_include_is_refused PROPERTIES
  PASS_REGULAR_EXPRESSION "layers: io/bad.cpp includes host/eval/protocol.h, but io/ may include only")
add_test(NAME layers.allowed_include_passes COMMAND sh -c
  "rm -rf '${layers_scratch}_ok' && mkdir -p '${layers_scratch}_ok/io' && printf '#include \"host/core/box3d.h\"\\n' > '${layers_scratch}_ok/io/good.cpp' && ${CMAKE_COMMAND} -DROOT=${layers_scratch}_ok -DFOLDER=io -DALLOWED=core -P ${PROJECT_SOURCE_DIR}/cmake/OdamLayers.cmake")

# Command-line behaviour on bad input: exit code 2 and one clear line on stderr.
set(expect_error ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect_error.sh)
function(odam_cli_error_test name code regex)
  add_test(NAME cli.${name} COMMAND ${expect_error} ${code} ${regex} ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES ENVIRONMENT "ODAM_VALIDATION=1;ODAM_PIPELINE_CACHE=0")
endfunction()
odam_cli_error_test(no_vulkan_driver 2 "no Vulkan.*mesa-vulkan-drivers"
  env ODAM_VALIDATION=0 VK_ICD_FILENAMES=/nonexistent/icd.json VK_DRIVER_FILES=/nonexistent/icd.json $<TARGET_FILE:odam> devices)
odam_cli_error_test(unknown_device 2 "'no-such-gpu' matches no Vulkan device. found 0: "
  $<TARGET_FILE:odam> devices --device no-such-gpu)
odam_cli_error_test(unknown_verb 2 "unknown verb 'frobnicate'" $<TARGET_FILE:odam> frobnicate)
odam_cli_error_test(unknown_option 2 "unknown option --bogus" $<TARGET_FILE:odam> devices --bogus)
odam_cli_error_test(bad_integer 2 "--repeat expects an integer, got 'many'" $<TARGET_FILE:odam> bench kernels --repeat many)
add_test(NAME cli.devices_lists_capabilities COMMAND $<TARGET_FILE:odam> devices)
set_tests_properties(cli.devices_lists_capabilities PROPERTIES
  ENVIRONMENT "ODAM_VALIDATION=1"
  PASS_REGULAR_EXPRESSION "subgroup size.*maxStorageBufferRange.*timestamps")

# The demo network on the device against the CPU reference, in both kernel tiers.
foreach(tier portable cpu-driver)
  add_test(NAME cli.demo_matches_reference.${tier} COMMAND $<TARGET_FILE:odam> demo --repeat 1)
  set_tests_properties(cli.demo_matches_reference.${tier} PROPERTIES
    ENVIRONMENT "ODAM_VALIDATION=1;ODAM_PIPELINE_CACHE=0;ODAM_TIER=${tier}")
endforeach()
# The same on a device capped to Vulkan's minimum compute limits ($ODAM_MIN_LIMITS).
add_test(NAME cli.demo_matches_reference.min_limits COMMAND $<TARGET_FILE:odam> demo --repeat 1)
set_tests_properties(cli.demo_matches_reference.min_limits PROPERTIES
  ENVIRONMENT "ODAM_VALIDATION=1;ODAM_PIPELINE_CACHE=0;ODAM_TIER=portable;ODAM_MIN_LIMITS=1")
odam_cli_error_test(bad_tier 2 "ODAM_TIER is 'gpu', expected" env ODAM_TIER=gpu $<TARGET_FILE:odam> demo)

# tools/gpu_check.sh starts and writes its report without a GPU: --quick on this build, a 50 s
# budget (the steps that do not fit are listed as skipped), exit 0 and the steps table.
set(gpu_check_report ${CMAKE_CURRENT_BINARY_DIR}/gpu_check_report.md)
add_test(NAME tools.gpu_check_quick COMMAND sh -c
  "rm -f '${gpu_check_report}' && bash '${PROJECT_SOURCE_DIR}/tools/gpu_check.sh' --quick --no-build --build-dir '${CMAKE_BINARY_DIR}' --budget 50 --out '${gpu_check_report}' && grep -q '^| devices | ok |' '${gpu_check_report}' && grep -q '^## Machine' '${gpu_check_report}'")
# After the fixture setups: the script would otherwise make the same fixtures beside them.
set_tests_properties(tools.gpu_check_quick PROPERTIES TIMEOUT 90
  FIXTURES_REQUIRED "detector_fixtures;associator_fixtures")

# The PyTorch reference of the detector checked against torchvision's ResNet, torch's own
# transformer layers and a functional re-implementation (tools/python/check_odam_detr.py).
find_program(ODAM_SYSTEM_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(ODAM_SYSTEM_PYTHON)
  add_test(NAME python.odam_detr_reference COMMAND ${ODAM_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/tools/python/check_odam_detr.py)
  set_tests_properties(python.odam_detr_reference PROPERTIES TIMEOUT 300)
  # The associator's PyTorch mirror against the released inference, written from its formulas
  # (tools/python/check_odam_associator.py): the 30-column padding, the cut, Sinkhorn's block.
  add_test(NAME python.odam_associator_reference
           COMMAND ${ODAM_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/tools/python/check_odam_associator.py)
  # The training labels' modal and amodal 2D boxes against odam oracle on a rendered scene.
  add_test(NAME python.training_labels_match_odam
           COMMAND ${ODAM_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/tools/python/train/check_labels.py $<TARGET_FILE:odam>
                   ${CMAKE_CURRENT_BINARY_DIR}/training_labels_scratch)
  # The associator's training problems: the C++ track estimate and instance labels, mirrored, against
  # answers worked out by hand (tools/python/train/check_associator_data.py).
  add_test(NAME python.associator_training_data
           COMMAND ${ODAM_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/tools/python/train/check_associator_data.py)
  # The associator rolled out as odam's tracker runs it, and the problems at its states, against
  # answers worked out by hand with two stand-in associators (tools/python/train/check_rollout.py).
  add_test(NAME python.rollout
           COMMAND ${ODAM_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/tools/python/train/check_rollout.py)
  # The training labels' yaw conventions against the released formulas in vector form.
  add_test(NAME python.label_conventions
           COMMAND ${ODAM_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/tools/python/train/check_label_conventions.py)
  # The bundled detector, converted to the released camera azimuth, gives the world yaws it gave before.
  add_test(NAME python.yaw_conversion
           COMMAND ${ODAM_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/tools/python/check_yaw_conversion.py $<TARGET_FILE:odam>
                   ${CMAKE_CURRENT_BINARY_DIR}/yaw_conversion_scratch)
  set_tests_properties(python.yaw_conversion PROPERTIES ENVIRONMENT "ODAM_VALIDATION=1")
  # switch_causes.py sorts the ID switches of a sequence worked out by hand.
  add_test(NAME python.switch_causes
           COMMAND ${ODAM_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/tools/python/check_switch_causes.py)
  # swap_detections.py changes exactly the asked part of exactly the matched detections.
  add_test(NAME python.swap_detections_checks
           COMMAND ${ODAM_SYSTEM_PYTHON} ${PROJECT_SOURCE_DIR}/tools/python/check_swap_detections.py $<TARGET_FILE:odam>
                   ${CMAKE_CURRENT_BINARY_DIR}/swap_detections_scratch)
endif()
