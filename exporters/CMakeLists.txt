add_library(crosscheck_exporters
    blender/blender_exporter.cpp
    povray/povray_exporter.cpp
)
target_link_libraries(crosscheck_exporters PUBLIC crosscheck_scene)
