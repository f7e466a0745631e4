# The sanitizer build catches odam's own leaks: a probe that leaks on purpose must be reported,
# and the same probe without the leak must not (tools/test_sanitized.sh, docs/reliability.md).
if(ODAM_SANITIZE MATCHES "address")
  add_executable(odam_leak_probe leak_probe.cpp)
  target_link_libraries(odam_leak_probe PRIVATE odam_runtime)
  add_test(NAME sanitizers.lsan_reports_a_heap_leak COMMAND odam_leak_probe heap)
  set_tests_properties(sanitizers.lsan_reports_a_heap_leak PROPERTIES
    PASS_REGULAR_EXPRESSION "Direct leak of 40 byte\\(s\\) in 1 object\\(s\\)")
  add_test(NAME sanitizers.lsan_reports_an_undestroyed_vkbuffer COMMAND odam_leak_probe vulkan)
  set_tests_properties(sanitizers.lsan_reports_an_undestroyed_vkbuffer PROPERTIES
    ENVIRONMENT "ODAM_VALIDATION=1;ODAM_PIPELINE_CACHE=0"
    PASS_REGULAR_EXPRESSION "LeakSanitizer: detected memory leaks")
  # The layer names it too, at vkDestroyDevice (counted as a failure by the gtest suites).
  add_test(NAME sanitizers.layer_reports_an_undestroyed_vkbuffer COMMAND odam_leak_probe vulkan)
  set_tests_properties(sanitizers.layer_reports_an_undestroyed_vkbuffer PROPERTIES
    ENVIRONMENT "ODAM_VALIDATION=1;ODAM_PIPELINE_CACHE=0"
    PASS_REGULAR_EXPRESSION "vulkan validation error: .*VUID-vkDestroyDevice-device-00378")
  add_test(NAME sanitizers.lsan_quiet_when_all_is_destroyed COMMAND odam_leak_probe clean)
  set_tests_properties(sanitizers.lsan_quiet_when_all_is_destroyed PROPERTIES
    ENVIRONMENT "ODAM_VALIDATION=1;ODAM_PIPELINE_CACHE=0"
    FAIL_REGULAR_EXPRESSION "LeakSanitizer|vulkan validation")
endif()
