# CGAL (header-only, Debian libcgal-dev): the AABB tree of STL surfaces.
find_package(CGAL REQUIRED)
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
spume_add_plugin(geometry SOURCES ${sources} LIBS ${VTK_LIBRARIES} CGAL::CGAL)
