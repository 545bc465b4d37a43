add_library(crosscheck_harness
    compare.cpp
    povray_renderer.cpp
    progress.cpp
    reference_store.cpp
    scene_check.cpp
    subprocess.cpp
    suite.cpp
    work_dir.cpp
)
target_link_libraries(crosscheck_harness
    PUBLIC crosscheck_exporters crosscheck_engine nlohmann_json::nlohmann_json)
