# The Vulkan compute runtime. It knows nothing about ODAM.
file(GLOB op_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ops/*.cpp)
add_library(odam_runtime STATIC
  adapter.cpp device.cpp error.cpp half.cpp hazard.cpp memory.cpp pipeline.cpp pipeline_cache.cpp
  query_pool.cpp shaders.cpp stream.cpp tensor.cpp
  ${op_sources}
  $<TARGET_OBJECTS:odam_shaders>)
target_include_directories(odam_runtime PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(odam_runtime PUBLIC Vulkan::Vulkan)
