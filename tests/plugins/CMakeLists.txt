# Tests of the plugin loader (core/plugin_*) and of the shipped behaviour plugins, whichever
# plugins/ holds (locomod_add_plugin records their names).

# Fixture plugins, one source built with different defines. fixtures/mixed holds one good
# plugin next to one broken in each way the loader must survive; fixtures/path holds one good
# plugin for the LOCOMOD_PLUGIN_PATH test.
set(fixture_root ${CMAKE_CURRENT_BINARY_DIR}/fixtures)
function(locomod_fixture_plugin name folder)
  add_library(fixture_${name} MODULE ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/fixture_plugin.c)
  target_include_directories(fixture_${name} PRIVATE ${CMAKE_SOURCE_DIR}/core)
  target_compile_definitions(fixture_${name} PRIVATE ${ARGN})
  set_target_properties(fixture_${name} PROPERTIES
    PREFIX "lib" OUTPUT_NAME fixture_${name} LIBRARY_OUTPUT_DIRECTORY ${fixture_root}/${folder})
  list(APPEND fixture_targets fixture_${name})
  set(fixture_targets ${fixture_targets} PARENT_SCOPE)
endfunction()

locomod_fixture_plugin(good mixed FIXTURE_NAME="fixture")
locomod_fixture_plugin(wrong_abi mixed FIXTURE_NAME="fixture_wrong_abi" FIXTURE_ABI=99u)
locomod_fixture_plugin(no_entry mixed FIXTURE_NAME="fixture_no_entry" FIXTURE_NO_ENTRY)
locomod_fixture_plugin(duplicate mixed FIXTURE_NAME="base")
locomod_fixture_plugin(on_path path FIXTURE_NAME="fixture_on_path")
# The minimal plugin of docs/plugins.md (its first ```c block), built as the docs say, so that
# the example cannot rot.
file(READ ${CMAKE_SOURCE_DIR}/docs/plugins.md plugins_doc)
string(FIND "${plugins_doc}" "```c\n" doc_start)
if(doc_start EQUAL -1)
  message(FATAL_ERROR "docs/plugins.md: no ```c block with the example plugin")
endif()
math(EXPR doc_start "${doc_start} + 5")
string(SUBSTRING "${plugins_doc}" ${doc_start} -1 doc_rest)
string(FIND "${doc_rest}" "```" doc_length)
string(SUBSTRING "${doc_rest}" 0 ${doc_length} doc_example)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/docs_example/yaw_hold.c CONTENT "${doc_example}" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/docs/plugins.md)
add_library(fixture_docs_example MODULE ${CMAKE_CURRENT_BINARY_DIR}/docs_example/yaw_hold.c)
target_include_directories(fixture_docs_example PRIVATE ${CMAKE_SOURCE_DIR}/core)
set_target_properties(fixture_docs_example PROPERTIES
  PREFIX "lib" OUTPUT_NAME yaw_hold LIBRARY_OUTPUT_DIRECTORY ${fixture_root}/docs
  C_VISIBILITY_PRESET hidden)
list(APPEND fixture_targets fixture_docs_example)

# Not a shared library at all: dlopen itself must fail.
file(WRITE ${fixture_root}/mixed/libfixture_not_elf.so "this is not an ELF file\n")

file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(test_plugins ${test_sources})
target_link_libraries(test_plugins PRIVATE locomod_core locomod_test_main)
get_property(shipped_plugins GLOBAL PROPERTY LOCOMOD_PLUGIN_NAMES)
list(LENGTH shipped_plugins shipped_count)
math(EXPR with_fixture "${shipped_count} + 1")
list(JOIN shipped_plugins "," shipped_names)
target_compile_definitions(test_plugins PRIVATE LOCOMOD_TEST_FIXTURE_DIR="${fixture_root}"
                           LOCOMOD_SHIPPED_PLUGINS="${shipped_names}")
add_dependencies(test_plugins locomod_plugins ${fixture_targets})
catch_discover_tests(test_plugins)

# End to end: `locomod plugins` lists the good fixture and reports the broken ones, and goes on.
if(TARGET locomod)
  add_test(NAME cli_plugins_lists_fixture_and_diagnostics COMMAND locomod plugins --json)
  set_tests_properties(cli_plugins_lists_fixture_and_diagnostics PROPERTIES
    ENVIRONMENT "LOCOMOD_PLUGIN_PATH=${fixture_root}/mixed"
    PASS_REGULAR_EXPRESSION "libfixture_wrong_abi.so: abi_version[^\n]*\n.*\"name\": \"fixture\"")
  add_test(NAME cli_plugins_text_lists_fixture COMMAND locomod plugins)
  set_tests_properties(cli_plugins_text_lists_fixture PROPERTIES
    ENVIRONMENT "LOCOMOD_PLUGIN_PATH=${fixture_root}/mixed"
    PASS_REGULAR_EXPRESSION "${with_fixture} behaviour plugins loaded.*fixture \\(advanced\\): Test fixture")
endif()
