# The dashboard page of `locomod serve`, built into the binary so that the server needs no file
# of its own tree and the page no network at run time.
#
# locomod_embed_dashboard(TARGET <library> PAGE <folder> UPLOT <folder>)
# Fills PAGE/dashboard.html with the page's scripts and style (PAGE/*.js in the order
# embed_dashboard_step.cmake lists them, PAGE/dashboard.css) and uPlot from UPLOT
# (uPlot.iife.min.js, uPlot.min.css) and adds the result to TARGET as dashboard_page() (see
# server/jobs/dashboard_page.h). Without uPlot the page carries a note instead of the library.
function(locomod_embed_dashboard)
  cmake_parse_arguments(arg "" "TARGET;PAGE;UPLOT" "" ${ARGN})
  set(output ${CMAKE_CURRENT_BINARY_DIR}/dashboard_page.cpp)
  file(GLOB inputs CONFIGURE_DEPENDS ${arg_PAGE}/*)
  # uPlot installed after this configure run is embedded once cmake configures again.
  if(EXISTS ${arg_UPLOT}/uPlot.iife.min.js AND EXISTS ${arg_UPLOT}/uPlot.min.css)
    list(APPEND inputs ${arg_UPLOT}/uPlot.iife.min.js ${arg_UPLOT}/uPlot.min.css)
  endif()
  add_custom_command(OUTPUT ${output}
    COMMAND ${CMAKE_COMMAND} -DPAGE=${arg_PAGE} -DUPLOT=${arg_UPLOT} -DOUTPUT=${output}
            -P ${CMAKE_SOURCE_DIR}/cmake/embed_dashboard_step.cmake
    DEPENDS ${inputs} ${CMAKE_SOURCE_DIR}/cmake/embed_dashboard_step.cmake
    COMMENT "Embedding the dashboard page"
    VERBATIM)
  target_sources(${arg_TARGET} PRIVATE ${output})
endfunction()
