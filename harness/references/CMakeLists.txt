add_library(crosscheck_references
    blender_reference_renderer.cpp
    blender_renderer.cpp
    command_estimate.cpp
    command_renderer.cpp
    povray_reference_renderer.cpp
    povray_renderer.cpp
    reference_renderer.cpp
    suite.cpp
)
target_link_libraries(crosscheck_references
    PUBLIC crosscheck_compare crosscheck_store crosscheck_process crosscheck_exporters
           crosscheck_engine nlohmann_json::nlohmann_json)
target_compile_definitions(crosscheck_references
    PUBLIC CROSSCHECK_BLENDER_SCRIPT="${PROJECT_SOURCE_DIR}/exporters/blender/render_scene.py")
