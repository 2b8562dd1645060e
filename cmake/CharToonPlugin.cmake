# chartoon_add_plugin(NAME SOURCES...): a plugin module built as a third party would build
# one — linking only the SDK — and placed where the SDK looks for plugins.
function(chartoon_add_plugin name)
  add_library(${name} MODULE ${ARGN})
  target_link_libraries(${name} PRIVATE chartoon-sdk chartoon_warnings)
  set_target_properties(${name} PROPERTIES
    PREFIX ""
    LIBRARY_OUTPUT_DIRECTORY ${CHARTOON_BUILD_PLUGIN_DIR}
    INSTALL_RPATH "$ORIGIN/../..")
  install(TARGETS ${name} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/${CHARTOON_PLUGIN_SUBDIR})
endfunction()
