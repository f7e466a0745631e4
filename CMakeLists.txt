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

include(CTest)
if(BUILD_TESTING)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
