add_library(crosscheck_engine
    atomic_file.cpp
    camera.cpp
    embree_scene.cpp
    image.cpp
    image_io.cpp
    integrator.cpp
    json_node.cpp
    lights.cpp
    microfacet.cpp
    scene_loader.cpp
    sha256.cpp
    shapes.cpp
    transform.cpp
    transparency.cpp
    ward.cpp
)
target_include_directories(crosscheck_engine PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crosscheck_engine
    # nlohmann: json_node.h, the reader of the project's JSON inputs, is part of the interface.
    PUBLIC embree TBB::tbb nlohmann_json::nlohmann_json
    # image_io.cpp uses only OpenImageIO's inline pixel conversions (headers, no library).
    PRIVATE tinyobjloader::tinyobjloader crypto OpenEXR::OpenEXR PNG::PNG)
target_include_directories(crosscheck_engine PRIVATE
    $<TARGET_PROPERTY:OpenImageIO::OpenImageIO,INTERFACE_INCLUDE_DIRECTORIES>)
