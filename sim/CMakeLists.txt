file(GLOB sim_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(locomod_sim STATIC ${sim_sources})
# tinyxml: the URDF reader checks numbers before urdfdom (which reads some leniently) parses.
target_link_libraries(locomod_sim PUBLIC locomod_core PkgConfig::BULLET PkgConfig::URDFDOM tinyxml)
