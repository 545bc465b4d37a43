add_library(crosscheck_bench
    bare_embree.cpp
    bench.cpp
    chart.cpp
    cheapest.cpp
    choice_html.cpp
    cycles.cpp
    measure.cpp
    perf.cpp
    plan.cpp
    process_timing.cpp
    results.cpp
    scene_file.cpp
    sweep.cpp
    tessellation.cpp
    tolerance.cpp
    write.cpp
)
target_link_libraries(crosscheck_bench
    PUBLIC crosscheck_references crosscheck_compare crosscheck_common crosscheck_process
           crosscheck_engine nlohmann_json::nlohmann_json)
