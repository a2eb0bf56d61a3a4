# spume_add_plugin(<target> SOURCES ... [LIBS ...])
# A plugin is a MODULE library: never linked, only dlopen()ed by the loader,
# which finds it in lib/spume/ of the build tree or the install prefix.
function(spume_add_plugin target)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE spumeCore ${ARG_LIBS})
  set_target_properties(${target} PROPERTIES
    PREFIX "lib"
    LIBRARY_OUTPUT_DIRECTORY ${SPUME_PLUGIN_BUILD_DIR}
    INSTALL_RPATH "${CMAKE_INSTALL_FULL_LIBDIR}")
  install(TARGETS ${target} LIBRARY DESTINATION ${SPUME_PLUGIN_INSTALL_DIR})
endfunction()
