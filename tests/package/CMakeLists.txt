# The Debian package built, unpacked into an empty root and used from outside the tree.
find_program(DPKG_DEB dpkg-deb)
if(NOT DPKG_DEB)
  return()
endif()
add_test(NAME package_unpacked_runs_outside_the_tree
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_SOURCE_DIR})
set_tests_properties(package_unpacked_runs_outside_the_tree PROPERTIES TIMEOUT 900)
