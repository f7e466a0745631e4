# ODAM on top of the runtime: one static library per folder, in the order of the data flow
# (docs/architecture.md). A folder links, and may include, only the folders it names, and
# those names' own: an include against the order stops the configure (cmake/OdamLayers.cmake),
# a call against it fails the link.
include(OdamLayers)
odam_check_includes(${PROJECT_SOURCE_DIR} runtime)

# odam_host_layer(FOLDER [DEPENDS layer...]): odam_<FOLDER> from host/FOLDER/*.cpp.
set(ODAM_LAYERS "")
function(odam_host_layer folder)
  cmake_parse_arguments(ARG "" "" "DEPENDS" ${ARGN})
  set(allowed ${ARG_DEPENDS})
  foreach(dep ${ARG_DEPENDS})
    list(APPEND allowed ${ODAM_LAYER_${dep}_ALLOWED})
  endforeach()
  list(REMOVE_DUPLICATES allowed)
  set(ODAM_LAYER_${folder}_ALLOWED ${allowed} PARENT_SCOPE)
  odam_check_includes(${PROJECT_SOURCE_DIR}/host ${folder} ${allowed})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  add_library(odam_${folder} STATIC ${sources})
  target_include_directories(odam_${folder} PUBLIC ${PROJECT_SOURCE_DIR})
  target_link_libraries(odam_${folder} PUBLIC odam_runtime Eigen3::Eigen nlohmann_json::nlohmann_json)
  foreach(dep ${ARG_DEPENDS})
    target_link_libraries(odam_${folder} PUBLIC odam_${dep})
  endforeach()
  set(ODAM_LAYERS ${ODAM_LAYERS} odam_${folder} PARENT_SCOPE)
endfunction()

find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Ceres REQUIRED)

odam_host_layer(core)
odam_host_layer(io DEPENDS core)
# Image decoding and encoding (io/image.cpp, io/sequence.cpp).
target_include_directories(odam_io PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(odam_io PRIVATE ${OpenCV_LIBS})
# Bundled models, priors and the sample (io/assets.h); $ODAM_ASSETS overrides it.
target_compile_definitions(odam_io PRIVATE "ODAM_SOURCE_ASSETS=\"${PROJECT_SOURCE_DIR}/assets\"")
odam_host_layer(nn DEPENDS io)
odam_host_layer(detector DEPENDS nn)
# Resizing for the detector's pre-processing (detector/preprocess.cpp).
target_include_directories(odam_detector PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(odam_detector PRIVATE ${OpenCV_LIBS})
odam_host_layer(associator DEPENDS nn)
odam_host_layer(mapping DEPENDS detector associator)
odam_host_layer(backend DEPENDS mapping)
# The back-end's least squares (backend/fit.cpp).
target_link_libraries(odam_backend PUBLIC Ceres::ceres)
odam_host_layer(eval DEPENDS backend)
odam_host_layer(oracle DEPENDS eval)
odam_host_layer(synth DEPENDS eval)
target_include_directories(odam_synth PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(odam_synth PRIVATE ${OpenCV_LIBS})
odam_host_layer(viewer DEPENDS eval)
# map.html's parts (viewer/viewer_assets.h): the page from viewer/, and three.js from Debian's
# libjs-three (docs/viewer.md says why).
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
target_sources(odam_viewer PRIVATE ${viewer_assets})
odam_host_layer(pipeline DEPENDS oracle viewer)
target_include_directories(odam_pipeline PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(odam_pipeline PRIVATE ${OpenCV_LIBS})

# Everything above, for the CLI and the tests.
add_library(odam_host INTERFACE)
target_link_libraries(odam_host INTERFACE ${ODAM_LAYERS})
