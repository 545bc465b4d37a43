add_library(crosscheck_engine
    camera.cpp
    embree_scene.cpp
    integrator.cpp
    shadow_ambiguity.cpp
    lights.cpp
    environment.cpp
    path_tracer.cpp
    measured.cpp
    merl_tabulation.cpp
    microfacet.cpp
    shapes.cpp
    transparency.cpp
    ward.cpp
)
target_link_libraries(crosscheck_engine PUBLIC crosscheck_scene crosscheck_image embree TBB::tbb)
