# The Python module's tests (pytest), where the module is built.
if(NOT TARGET locomod_python)
  return()
endif()
add_test(NAME python_module COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}
         WORKING_DIRECTORY ${CMAKE_SOURCE_DIR})
set_tests_properties(python_module PROPERTIES TIMEOUT 600
                     ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;LOCOMOD_CLI=$<TARGET_FILE:locomod>")
