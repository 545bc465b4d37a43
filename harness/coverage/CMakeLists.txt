add_library(crosscheck_coverage coverage_doc.cpp matrix.cpp probe.cpp registry.cpp)
    target_link_libraries(
        crosscheck_coverage PUBLIC crosscheck_references crosscheck_store crosscheck_process
            crosscheck_exporters crosscheck_scene nlohmann_json::nlohmann_json)
