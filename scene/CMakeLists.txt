# The scene model, its loader (the validation of a scene file) and its inverse, the writer.
add_library(crosscheck_scene glb_mesh.cpp json_node.cpp merl_table.cpp obj_mesh.cpp ray_budget.cpp
                             scene_features.cpp scene_loader.cpp scene_writer.cpp transform.cpp)
target_link_libraries(crosscheck_scene
    # nlohmann: json_node.h, the reader of the project's JSON inputs, is part of the interface.
    PUBLIC crosscheck_core crosscheck_image nlohmann_json::nlohmann_json
    PRIVATE tinyobjloader::tinyobjloader TinyGLTF::TinyGLTF)
