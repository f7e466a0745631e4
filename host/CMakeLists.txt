# ODAM on top of the runtime: io/, detector/, associator/, mapping/, backend/, eval/.
file(GLOB_RECURSE host_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(host_sources)
  add_library(odam_host STATIC ${host_sources})
  target_include_directories(odam_host PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(odam_host PUBLIC odam_runtime Eigen3::Eigen nlohmann_json::nlohmann_json)
  # Bundled models, priors and the sample (host/io/assets.h); $ODAM_ASSETS overrides it.
  target_compile_definitions(odam_host PRIVATE "ODAM_SOURCE_ASSETS=\"${PROJECT_SOURCE_DIR}/assets\"")
  # Image decoding and resizing for the detector's pre-processing (detector/preprocess.cpp).
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
  target_include_directories(odam_host PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(odam_host PRIVATE ${OpenCV_LIBS})
  # The back-end's least squares (backend/fit.cpp).
  find_package(Ceres REQUIRED)
  target_link_libraries(odam_host PUBLIC Ceres::ceres)
endif()
