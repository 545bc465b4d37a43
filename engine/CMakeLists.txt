add_library(crosscheck_engine
    camera.cpp
    direct_lighting.cpp
    visibility.cpp
    embree_scene.cpp
    integrator.cpp
    shadow_ambiguity.cpp
    lights/light.cpp
    lights/positional.cpp
    lights/spot.cpp
    lights/grid_area.cpp
    lights/rect_area.cpp
    lights/light_field.cpp
    lights/environment.cpp
    path_tracer.cpp
    measured.cpp
    merl_tabulation.cpp
    microfacet.cpp
    shapes.cpp
    sobol.cpp
    transparency.cpp
    transparency_packet.cpp
    ward.cpp
)
target_link_libraries(crosscheck_engine PUBLIC crosscheck_scene crosscheck_image embree TBB::tbb)
# One translation unit (CMake's unity build, every file in one batch): the packet integrator
# calls the light, shape and shading code of the other files for every ray, and only within one
# unit can the compiler inline those calls. Link-time optimisation gives the same, but at every
# executable's link (a dozen, most of them tests), each compiling again all that it links.
set_target_properties(crosscheck_engine PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
target_compile_options(crosscheck_engine PRIVATE $<$<CONFIG:Release>:-O3>)
