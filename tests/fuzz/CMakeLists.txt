# libFuzzer targets, one per reader (-DODAM_FUZZ=ON; tools/fuzz.sh builds, seeds and runs them).
# Every library is already built with ASan, UBSan and libFuzzer's coverage (CMakeLists.txt); the
# targets link libFuzzer's main().
add_custom_target(odam_fuzz)
function(odam_fuzz_target name)
  add_executable(fuzz_${name} ${name}_fuzz.cpp)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(odam_fuzz fuzz_${name})
endfunction()

odam_fuzz_target(pickle odam_io)
odam_fuzz_target(zip odam_io)
odam_fuzz_target(checkpoint_pth odam_io)
odam_fuzz_target(checkpoint_safetensors odam_io)
odam_fuzz_target(detections odam_io)
odam_fuzz_target(ground_truth odam_eval)
odam_fuzz_target(predictions odam_eval)
odam_fuzz_target(map odam_backend)
odam_fuzz_target(fit_input odam_backend)
odam_fuzz_target(associator_config odam_associator)
odam_fuzz_target(ply odam_io)
odam_fuzz_target(matrix_rows odam_io)
odam_fuzz_target(intrinsics odam_io)
odam_fuzz_target(scan2cad odam_io)

# The seed corpora, written from the project's fixtures when tools/fuzz.sh runs.
add_executable(odam_fuzz_seeds make_seeds.cpp)
target_link_libraries(odam_fuzz_seeds PRIVATE odam_eval)
add_dependencies(odam_fuzz odam_fuzz_seeds)
