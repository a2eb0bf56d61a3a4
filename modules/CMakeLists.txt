# Every plugin folder has its own CMakeLists.txt calling spume_add_plugin().
file(GLOB_RECURSE SPUME_MODULE_LISTS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list ${SPUME_MODULE_LISTS})
  get_filename_component(dir ${list} DIRECTORY)
  add_subdirectory(${dir})
endforeach()
