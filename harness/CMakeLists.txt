add_library(crosscheck_harness
    attribution.cpp
    bench.cpp
    bench_bare_embree.cpp
    bench_chart.cpp
    bench_cycles.cpp
    bench_measure.cpp
    bench_plan.cpp
    bench_process.cpp
    bench_scene_file.cpp
    bench_results.cpp
    bench_scenes.cpp
    bench_tessellation.cpp
    blender_reference_renderer.cpp
    blender_renderer.cpp
    command_renderer.cpp
    compare.cpp
    data_uri.cpp
    edges.cpp
    gnuplot.cpp
    image_algorithms_loader.cpp
    povray_reference_renderer.cpp
    povray_renderer.cpp
    progress.cpp
    reference_renderer.cpp
    reference_store.cpp
    report_bench_section.cpp
    report_entry.cpp
    report_runner.cpp
    report_writer.cpp
    scene_check.cpp
    stability_charts.cpp
    stability_geometry.cpp
    stability_lighting.cpp
    statistical.cpp
    subprocess.cpp
    suite.cpp
    work_dir.cpp
)
target_link_libraries(crosscheck_harness
    PUBLIC crosscheck_exporters crosscheck_engine nlohmann_json::nlohmann_json)
target_compile_definitions(crosscheck_harness
    PUBLIC CROSSCHECK_BLENDER_SCRIPT="${PROJECT_SOURCE_DIR}/exporters/blender/render_scene.py")

# OpenImageIO's algorithms in a library of their own, loaded with dlopen by the commands that
# compare images (harness/image_algorithms.h); nothing links it, so nothing else loads
# OpenImageIO's dependencies.
add_library(crosscheck_oiio SHARED image_algorithms_oiio.cpp ${PROJECT_SOURCE_DIR}/engine/image.cpp)
target_include_directories(crosscheck_oiio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(crosscheck_oiio PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(crosscheck_oiio PROPERTIES
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
target_link_libraries(crosscheck_harness PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(crosscheck_harness crosscheck_oiio)
