file(GLOB cli_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/odam/*.cpp)
add_executable(odam ${cli_sources})
target_link_libraries(odam PRIVATE odam_runtime Eigen3::Eigen Threads::Threads)
