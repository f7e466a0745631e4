file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/odam/*.cpp)
add_executable(odam ${cli_sources})
# `odam demo` checks the device against the same CPU references the kernel tests use, and
# `odam bench fit` fits the back-end tests' simulated scans.
target_link_libraries(odam PRIVATE odam_host odam_runtime odam_reference odam_reference_scenes Eigen3::Eigen Threads::Threads)
# The benches' PyTorch baselines (tools/python/), by absolute path: __FILE__ is relative under
# compiler caches that rewrite paths.
target_compile_definitions(odam PRIVATE "ODAM_PYTHON_TOOLS=\"${PROJECT_SOURCE_DIR}/tools/python\"")
# The Eigen baseline of `odam bench` runs on 2 threads, which Eigen does through OpenMP.
find_package(OpenMP REQUIRED)
target_link_libraries(odam PRIVATE OpenMP::OpenMP_CXX)
# The baseline should be Eigen at its best on this CPU (AVX2/FMA), as the Vulkan CPU driver
# JIT-compiles the shaders for the host CPU too. Only the benchmark file is built this way.
option(ODAM_NATIVE_BASELINE "Build the Eigen benchmark baseline with -march=native" ON)
if(ODAM_NATIVE_BASELINE)
  # GCC 12 warns inside its own AVX-512 intrinsics headers (-Wmaybe-uninitialized).
  set_source_files_properties(odam/bench.cpp PROPERTIES COMPILE_OPTIONS "-march=native;-Wno-maybe-uninitialized")
endif()
