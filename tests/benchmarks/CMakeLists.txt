# Google Benchmark programs: built by default, never run by CTest. Each
# bench*.cpp is one program in bin/.
if(SPUME_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  file(GLOB SPUME_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench*.cpp)
  foreach(src ${SPUME_BENCHES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE spumeCore benchmark::benchmark ${VTK_LIBRARIES})
  endforeach()
endif()
