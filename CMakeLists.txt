cmake_minimum_required(VERSION 3.25)
project(odam LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

option(ODAM_WERROR "Treat compiler warnings as errors" OFF)
# Vulkan structs are written {VK_STRUCTURE_TYPE_...}: the rest is zero-initialised on purpose.
# GCC 12 reports false -Wrestrict positives inside std::string concatenation (GCC PR105651).
add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(ODAM_WERROR)
  add_compile_options(-Werror)
endif()
# -DODAM_SANITIZE=address,undefined: the sanitizer build of the reliability checks (docs/reliability.md).
set(ODAM_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list (address, undefined), empty for none")
# -DODAM_FUZZ=ON: the libFuzzer targets of tests/fuzz (tools/fuzz.sh), under ASan and UBSan. Every
# library gets libFuzzer's coverage instrumentation; only the fuzz targets link its main().
option(ODAM_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)
if(ODAM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "-DODAM_FUZZ=ON needs clang, which has libFuzzer; this is ${CMAKE_CXX_COMPILER_ID}. "
                        "Configure a fresh tree with -DCMAKE_CXX_COMPILER=clang++-14 (tools/fuzz.sh does)")
  endif()
  if(NOT ODAM_SANITIZE)
    set(ODAM_SANITIZE address,undefined)
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(ODAM_SANITIZE)
  add_compile_options(-fsanitize=${ODAM_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${ODAM_SANITIZE})
endif()

find_package(Vulkan REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(EmbedShaders)
add_subdirectory(shaders)
add_subdirectory(runtime)
add_subdirectory(host)
add_subdirectory(reference)
add_subdirectory(tools)

if(ODAM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
