find_package(Catch2 REQUIRED)
include(Catch)

# One Catch2 executable per layer; each source file tests one source file of that layer.
add_library(locomod_test_main STATIC test_main.cpp)
target_link_libraries(locomod_test_main PUBLIC Catch2::Catch2)
target_compile_definitions(locomod_test_main PUBLIC
  LOCOMOD_TEST_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared"
  LOCOMOD_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}")

foreach(layer core sim plugins server)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
