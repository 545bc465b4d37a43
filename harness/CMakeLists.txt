add_library(crosscheck_harness
    attribution.cpp
    bench.cpp
    bench_scenes.cpp
    blender_renderer.cpp
    compare.cpp
    data_uri.cpp
    edges.cpp
    gnuplot.cpp
    povray_renderer.cpp
    progress.cpp
    reference_store.cpp
    report_entry.cpp
    report_runner.cpp
    report_writer.cpp
    scene_check.cpp
    stability_charts.cpp
    statistical.cpp
    subprocess.cpp
    suite.cpp
    work_dir.cpp
)
target_link_libraries(crosscheck_harness
    PUBLIC crosscheck_exporters crosscheck_engine nlohmann_json::nlohmann_json)
target_compile_definitions(crosscheck_harness
    PUBLIC CROSSCHECK_BLENDER_SCRIPT="${PROJECT_SOURCE_DIR}/exporters/blender/render_scene.py")
