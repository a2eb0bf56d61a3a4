# libbodyForces.so: the accelerations a scene imposes on the fluid
# (constant/physicalProperties bodyForces), the same for every solver.
file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
spume_add_plugin(bodyForces SOURCES ${sources})
