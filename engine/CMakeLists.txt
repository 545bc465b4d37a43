add_library(crosscheck_engine
    atomic_file.cpp
    camera.cpp
    embree_scene.cpp
    image_io.cpp
    integrator.cpp
    lights.cpp
    microfacet.cpp
    scene_loader.cpp
    sha256.cpp
    shading.cpp
    shapes.cpp
    transform.cpp
    ward.cpp
)
target_include_directories(crosscheck_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crosscheck_engine
    PUBLIC embree TBB::tbb OpenImageIO::OpenImageIO
    PRIVATE nlohmann_json::nlohmann_json tinyobjloader::tinyobjloader crypto)
