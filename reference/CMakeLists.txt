# The independent answers odam is checked against, outside the tests because `odam demo` and
# `odam bench` use them too.
# CPU references of the kernels (Eigen, double precision), one family per file.
file(GLOB reference_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(odam_reference STATIC ${reference_sources})
target_include_directories(odam_reference PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(odam_reference PUBLIC Eigen3::Eigen)
# Simulated scans with their exact 2D boxes (scenes/, header-only), in the back-end's types.
add_library(odam_reference_scenes INTERFACE)
target_link_libraries(odam_reference_scenes INTERFACE odam_backend)
