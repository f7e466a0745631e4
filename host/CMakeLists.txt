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
# map.html's parts (host/viewer/viewer_assets.h): the page from viewer/, and three.js from
# Debian's libjs-three (docs/viewer.md says why).
if(host_sources)
  find_path(ODAM_THREE_DIR three.min.js PATHS /usr/share/javascript/three NO_DEFAULT_PATH REQUIRED)
  find_file(ODAM_THREE_ORBIT OrbitControls.js PATHS ${ODAM_THREE_DIR}/examples/js/controls NO_DEFAULT_PATH REQUIRED)
  find_file(ODAM_THREE_LICENCE copyright PATHS /usr/share/doc/libjs-three NO_DEFAULT_PATH REQUIRED)
  include(EmbedText)
  set(viewer_assets ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp)
  odam_embed_text(${viewer_assets} NAMESPACE odam::viewer::assets ENTRIES
    page_html ${PROJECT_SOURCE_DIR}/viewer/page.html
    viewer_css ${PROJECT_SOURCE_DIR}/viewer/viewer.css
    viewer_js ${PROJECT_SOURCE_DIR}/viewer/viewer.js
    three_js ${ODAM_THREE_DIR}/three.min.js
    orbit_controls ${ODAM_THREE_ORBIT}
    three_licence ${ODAM_THREE_LICENCE})
  target_sources(odam_host PRIVATE ${viewer_assets})
endif()
