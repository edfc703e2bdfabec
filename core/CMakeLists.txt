file(GLOB core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(locomod_core STATIC ${core_sources})
target_include_directories(locomod_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(locomod_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                      ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_definitions(locomod_core PUBLIC
  LOCOMOD_VERSION="${PROJECT_VERSION}"
  LOCOMOD_BUILD_PLUGIN_DIR="${LOCOMOD_PLUGIN_DIR}"
  LOCOMOD_DEFAULT_HOME="${LOCOMOD_HOME_DIR}")
