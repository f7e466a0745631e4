# The one-way layers of host/ (docs/architecture.md), checked on every configure.
#
# odam_check_includes(ROOT FOLDER ALLOWED...): every .h/.cpp under ROOT/FOLDER may include
# headers of host/FOLDER and of host/<a> for each allowed folder a, nothing else of host/; any
# other include stops the configure, naming the file, the header and what FOLDER may include.
# runtime/ is checked the same way with no host/ folder allowed: it knows nothing of ODAM.
if(CMAKE_SCRIPT_MODE_FILE)
  cmake_minimum_required(VERSION 3.25)  # IN_LIST, outside a project
endif()
function(odam_check_includes root folder)
  file(GLOB_RECURSE sources ${root}/${folder}/*.h ${root}/${folder}/*.cpp)
  foreach(source ${sources})
    file(STRINGS ${source} includes REGEX "^#include \"host/")
    foreach(line ${includes})
      string(REGEX REPLACE "^#include \"host/([^/\"]+)/.*" "\\1" included "${line}")
      string(REGEX REPLACE "^#include \"([^\"]+)\".*" "\\1" header "${line}")
      if(NOT included STREQUAL folder AND NOT included IN_LIST ARGN)
        file(RELATIVE_PATH name ${root} ${source})
        string(REPLACE ";" ", " allowed "${ARGN}")
        message(FATAL_ERROR "layers: ${name} includes ${header}, but ${folder}/ may include only "
                            "host/${folder}/ and [${allowed}] (host/CMakeLists.txt)")
      endif()
    endforeach()
  endforeach()
endfunction()

# Script mode, for the test that the check fails: cmake -DROOT=dir -DFOLDER=f -DALLOWED=a;b -P
if(CMAKE_SCRIPT_MODE_FILE AND DEFINED ROOT)
  odam_check_includes(${ROOT} ${FOLDER} ${ALLOWED})
endif()
