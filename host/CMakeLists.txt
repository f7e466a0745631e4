# ODAM on top of the runtime: io/, detector/, associator/, mapping/, backend/, eval/.
file(GLOB_RECURSE host_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(host_sources)
  add_library(odam_host STATIC ${host_sources})
  target_include_directories(odam_host PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(odam_host PUBLIC odam_runtime Eigen3::Eigen nlohmann_json::nlohmann_json)
endif()
