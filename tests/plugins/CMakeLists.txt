# Tests of the plugin loader (core/plugin_*) and of the shipped behaviour plugins, whichever
# plugins/ holds (locomod_add_plugin records their names).

# Fixture behaviours: one manifest template and one source built with different defines.
# fixtures/mixed holds one good behaviour next to one broken in each way the loader must survive;
# fixtures/path holds one good behaviour for the LOCOMOD_PLUGIN_PATH test; fixtures/compat the
# descriptors of other ABI shapes; fixtures/crashing one whose load check crashes.
set(fixture_root ${CMAKE_CURRENT_BINARY_DIR}/fixtures)
set(fixture_targets)
# locomod_fixture(FOLDER NAME [SLIP formula] [DISTANCE term] [SCENE file] [SOURCE file] [NO_LIBRARY] [DEFINES ...]):
# FOLDER/NAME/manifest.json and FOLDER/NAME/libNAME.so built from SOURCE (fixture_plugin.c), whose
# descriptor names FIXTURE_NAME (NAME unless a define says).
function(locomod_fixture folder name)
  cmake_parse_arguments(F "NO_LIBRARY" "SLIP;DISTANCE;SOURCE;SCENE" "DEFINES" ${ARGN})
  set(FIXTURE_SCENE base.json)
  if(F_SCENE)
    set(FIXTURE_SCENE ${F_SCENE})
  endif()
  set(FIXTURE_NAME ${name})
  set(FIXTURE_SLIP "-slip")
  if(F_SLIP)
    set(FIXTURE_SLIP ${F_SLIP})
  endif()
  set(FIXTURE_DISTANCE "{\"term\": \"distance\", \"code\": true}")
  if(F_DISTANCE)
    set(FIXTURE_DISTANCE ${F_DISTANCE})
  endif()
  set(source fixture_plugin.c)
  if(F_SOURCE)
    set(source ${F_SOURCE})
  endif()
  set(dir ${fixture_root}/${folder}/${name})
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/fixtures/manifest.json.in ${dir}/manifest.json @ONLY)
  if(F_NO_LIBRARY)
    return()
  endif()
  add_library(fixture_${folder}_${name} MODULE ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/${source})
  target_include_directories(fixture_${folder}_${name} PRIVATE ${CMAKE_SOURCE_DIR}/core)
  target_compile_definitions(fixture_${folder}_${name} PRIVATE FIXTURE_NAME="${name}" ${F_DEFINES})
  set_target_properties(fixture_${folder}_${name} PROPERTIES
    PREFIX "lib" OUTPUT_NAME ${name} LIBRARY_OUTPUT_DIRECTORY ${dir})
  set(fixture_targets ${fixture_targets} fixture_${folder}_${name} PARENT_SCOPE)
endfunction()

locomod_fixture(mixed fixture)
locomod_fixture(mixed fixture_wrong_abi DEFINES FIXTURE_ABI=99u)
locomod_fixture(mixed fixture_old_abi DEFINES FIXTURE_ABI=3u)
locomod_fixture(mixed fixture_no_entry DEFINES FIXTURE_NO_ENTRY)
locomod_fixture(mixed fixture_undeclared DEFINES FIXTURE_GAIN="gian")
locomod_fixture(mixed fixture_bad_formula SLIP "-slipp")
locomod_fixture(mixed fixture_no_library NO_LIBRARY)
locomod_fixture(mixed base)  # a name the shipped base took
locomod_fixture(mixed fixture_not_elf NO_LIBRARY)
file(WRITE ${fixture_root}/mixed/fixture_not_elf/libfixture_not_elf.so "this is not an ELF file\n")
file(WRITE ${fixture_root}/mixed/fixture_broken_json/manifest.json "{\"format\": \"locomod.behaviour\",\n")
locomod_fixture(compat fixture_abi4 SOURCE abi4_plugin.c)
locomod_fixture(compat fixture_short DEFINES FIXTURE_SHORT
                DISTANCE "{\"term\": \"distance\", \"formula\": \"w_distance * distance_m\"}")
locomod_fixture(compat fixture_six_legs DEFINES FIXTURE_SIX_LEGS)
locomod_fixture(crashing fixture_crash DEFINES FIXTURE_CRASH)
locomod_fixture(bad_scene fixture_bad_scene SCENE field.json)  # its own scene, with a typo
file(WRITE ${fixture_root}/bad_scene/fixture_bad_scene/field.json
     "{\"format\": \"locomod.scene\", \"version\": 1, \"name\": \"field\", \"bodys\": []}\n")
locomod_fixture(path fixture_on_path)

# The complete behaviour of docs/plugins.md (the fenced block after each "`yaw_hold/FILE`:" line),
# built as the docs say, so that the example cannot rot.
file(READ ${CMAKE_SOURCE_DIR}/docs/plugins.md plugins_doc)
function(doc_file name out)
  string(FIND "${plugins_doc}" "`yaw_hold/${name}`" start)
  if(start EQUAL -1)
    message(FATAL_ERROR "docs/plugins.md: no block for yaw_hold/${name}")
  endif()
  string(SUBSTRING "${plugins_doc}" ${start} -1 rest)
  string(FIND "${rest}" "```" fence)
  string(SUBSTRING "${rest}" ${fence} -1 rest)
  string(FIND "${rest}" "\n" line_end)
  math(EXPR line_end "${line_end} + 1")
  string(SUBSTRING "${rest}" ${line_end} -1 rest)
  string(FIND "${rest}" "```" length)
  string(SUBSTRING "${rest}" 0 ${length} block)
  set(${out} "${block}" PARENT_SCOPE)
endfunction()
set(doc_dir ${fixture_root}/docs/yaw_hold)
foreach(file manifest.json yaw_field.json yaw_plan.json)
  doc_file(${file} doc_block)
  file(CONFIGURE OUTPUT ${doc_dir}/${file} CONTENT "${doc_block}" @ONLY)
endforeach()
doc_file(yaw_hold.c doc_source)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/docs_example/yaw_hold.c CONTENT "${doc_source}" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/docs/plugins.md)
add_library(fixture_docs_example MODULE ${CMAKE_CURRENT_BINARY_DIR}/docs_example/yaw_hold.c)
target_include_directories(fixture_docs_example PRIVATE ${CMAKE_SOURCE_DIR}/core)
set_target_properties(fixture_docs_example PROPERTIES
  PREFIX "lib" OUTPUT_NAME yaw_hold LIBRARY_OUTPUT_DIRECTORY ${doc_dir} C_VISIBILITY_PRESET hidden)
list(APPEND fixture_targets fixture_docs_example)
set_property(GLOBAL PROPERTY LOCOMOD_PLUGIN_FIXTURES ${fixture_targets})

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

# A new behaviour is one folder: the docs' example (manifest, filter, scene, plan), extracted into
# a temporary folder, compiled there with nothing but core/plugin_api.h, found on
# LOCOMOD_PLUGIN_PATH, trained, run and evaluated; its broken scene reported.
if(TARGET locomod)
  add_test(NAME new_behaviour_is_one_folder_on_the_plugin_path
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/new_behaviour_folder.sh $<TARGET_FILE:locomod>
                   ${CMAKE_SOURCE_DIR} ${CMAKE_C_COMPILER})
  add_test(NAME cli_crashing_plugin_is_reported_and_skipped
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/crashing_plugin.sh $<TARGET_FILE:locomod> ${fixture_root})
endif()

# End to end: `locomod plugins` lists the good fixture and reports the broken ones, and goes on.
if(TARGET locomod)
  add_test(NAME cli_plugins_lists_fixture_and_diagnostics COMMAND locomod plugins --json)
  set_tests_properties(cli_plugins_lists_fixture_and_diagnostics PROPERTIES
    ENVIRONMENT "LOCOMOD_PLUGIN_PATH=${fixture_root}/mixed"
    PASS_REGULAR_EXPRESSION "libfixture_old_abi.so: abi_version[^\n]*\n.*libfixture_wrong_abi.so: abi_version[^\n]*\n.*\"name\": \"fixture\"")
  add_test(NAME cli_plugins_text_lists_fixture COMMAND locomod plugins)
  set_tests_properties(cli_plugins_text_lists_fixture PROPERTIES
    ENVIRONMENT "LOCOMOD_PLUGIN_PATH=${fixture_root}/mixed"
    PASS_REGULAR_EXPRESSION "${with_fixture} behaviour plugins loaded.*fixture \\(advanced\\): Test fixture")
endif()
