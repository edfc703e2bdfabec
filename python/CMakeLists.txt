# `import locomod`: the Python module (docs/python.md), built where Debian's pybind11 is installed.
# Debian's Python, whose dist-packages the package installs into and whose numpy the module
# uses, before any other python3 on PATH (pyenv, a virtualenv).
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python of the locomod module")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT (Python3_FOUND AND pybind11_FOUND))
  message(STATUS "pybind11 or the Python headers not found: no Python module (apt-get install python3-pybind11 python3-dev)")
  return()
endif()
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
pybind11_add_module(locomod_python MODULE ${sources})
set_target_properties(locomod_python PROPERTIES OUTPUT_NAME locomod LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_include_directories(locomod_python PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(locomod_python PRIVATE locomod_server)
add_dependencies(locomod_python locomod_plugins)
# A front end like the command line: the rooms it uses, and nothing of the job server.
locomod_check_includes(NAME python DIR ${CMAKE_CURRENT_SOURCE_DIR} ALLOWED execution training evaluation sim core
                       TARGETS locomod_python)
set(LOCOMOD_WITH_PYTHON ON PARENT_SCOPE)
# Debian's own place for Python modules, whichever Python 3 it is.
install(TARGETS locomod_python LIBRARY DESTINATION lib/python3/dist-packages)
