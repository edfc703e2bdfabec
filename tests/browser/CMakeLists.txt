# Browser tests: every tests/browser/<name>.test.mjs is one ctest, run by node in Debian's
# chromium (browser.mjs). Exit code 77 (chromium or playwright-core missing) reports "skipped".
find_program(NODE node)
file(GLOB browser_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.test.mjs)
foreach(file ${browser_tests})
  get_filename_component(name ${file} NAME_WE)
  if(NODE)
    add_test(NAME browser_${name} COMMAND ${NODE} ${file})
  else()
    add_test(NAME browser_${name} COMMAND sh -c "echo skipped: node is not installed\; exit 77")
  endif()
  set_tests_properties(browser_${name} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
    ENVIRONMENT "LOCOMOD_BIN=${CMAKE_BINARY_DIR}/locomod;LOCOMOD_SOURCE_DIR=${CMAKE_SOURCE_DIR};LOCOMOD_BINARY_DIR=${CMAKE_BINARY_DIR}")
endforeach()
