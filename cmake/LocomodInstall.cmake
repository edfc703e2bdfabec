# The install layout (docs/install.md) and the Debian package (`make package`, CPack):
#   bin/locomod
#   lib/locomod/plugins/<behaviour>/       the shipped behaviour folders
#   share/locomod/{robots,environments,weights,jobs,plans,web}
#   include/locomod/                       the plugin API and kit, for behaviours built out of tree
#   lib/cmake/locomod/                     locomodConfig.cmake: find_package(locomod), locomod_add_behaviour()
#   lib/systemd/system/                    locomod-serve.service, locomod-worker@.service
# The binary finds its data from where it lies (core/home.h), so an unpacked package works in any root.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(LOCOMOD_INSTALL_SHARE ${CMAKE_INSTALL_DATADIR}/locomod)
set(LOCOMOD_INSTALL_PLUGINS ${CMAKE_INSTALL_LIBDIR}/locomod/plugins)
set(LOCOMOD_INSTALL_CMAKE ${CMAKE_INSTALL_LIBDIR}/cmake/locomod)

install(TARGETS locomod RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${LOCOMOD_PLUGIN_DIR}/ DESTINATION ${LOCOMOD_INSTALL_PLUGINS} USE_SOURCE_PERMISSIONS)
install(DIRECTORY robots environments weights jobs DESTINATION ${LOCOMOD_INSTALL_SHARE})
install(DIRECTORY plans/ DESTINATION ${LOCOMOD_INSTALL_SHARE}/plans)
# The report and replay pages, with the parts of uPlot and three.js they inline (when npm put them there).
set(web ${CMAKE_SOURCE_DIR}/server/evaluation/web)
install(DIRECTORY ${web}/ DESTINATION ${LOCOMOD_INSTALL_SHARE}/web FILES_MATCHING PATTERN "*.js" PATTERN "*.html"
        PATTERN node_modules EXCLUDE)
install(DIRECTORY ${web}/node_modules/uplot/dist/ DESTINATION ${LOCOMOD_INSTALL_SHARE}/web/node_modules/uplot/dist
        OPTIONAL)
install(FILES ${web}/node_modules/three/build/three.core.js ${web}/node_modules/three/build/three.module.js
        DESTINATION ${LOCOMOD_INSTALL_SHARE}/web/node_modules/three/build OPTIONAL)
install(FILES ${web}/node_modules/three/examples/jsm/controls/OrbitControls.js
        DESTINATION ${LOCOMOD_INSTALL_SHARE}/web/node_modules/three/examples/jsm/controls OPTIONAL)
install(FILES README.md docs/install.md docs/python.md docs/plugins.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES core/plugin_api.h plugins/common/plugin_kit.h DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/locomod)

configure_package_config_file(cmake/locomodConfig.cmake.in ${CMAKE_BINARY_DIR}/locomodConfig.cmake
                              INSTALL_DESTINATION ${LOCOMOD_INSTALL_CMAKE} PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file(${CMAKE_BINARY_DIR}/locomodConfigVersion.cmake COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_BINARY_DIR}/locomodConfig.cmake ${CMAKE_BINARY_DIR}/locomodConfigVersion.cmake
        cmake/locomod_add_behaviour.cmake DESTINATION ${LOCOMOD_INSTALL_CMAKE})

# systemd units: the server, and one worker per instance name (locomod-worker@1 ...). Written at
# install time, so that they name the binary under the prefix installed to (CPack's /usr too).
install(CODE "
  set(LOCOMOD_INSTALLED_BIN \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_BINDIR}/locomod\")
  set(LOCOMOD_INSTALLED_DOC \"\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DOCDIR}\")
  foreach(unit locomod-serve.service locomod-worker@.service)
    configure_file(${CMAKE_SOURCE_DIR}/packaging/\${unit}.in ${CMAKE_BINARY_DIR}/packaging/\${unit} @ONLY)
  endforeach()")
install(FILES ${CMAKE_BINARY_DIR}/packaging/locomod-serve.service ${CMAKE_BINARY_DIR}/packaging/locomod-worker@.service
        DESTINATION lib/systemd/system)
install(FILES packaging/locomod.default DESTINATION /etc/default RENAME locomod)

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME locomod)
set(CPACK_PACKAGE_VENDOR "locomod")
set(CPACK_PACKAGE_CONTACT "locomod maintainers <locomod@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Training server for modular neural locomotion control (CPG-RBF, PI^BB, Bullet)")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
# Debian's own tool works out the run-time libraries' packages from what the binary links.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "redis-server")
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${CMAKE_SOURCE_DIR}/packaging/postinst)
include(CPack)
