add_library(crosscheck_report bench_section.cpp conformance.cpp data_uri.cpp entry.cpp local_global.cpp outliers.cpp
                              runner.cpp writer.cpp)
target_link_libraries(crosscheck_report
    PUBLIC crosscheck_attribution crosscheck_bench crosscheck_stability crosscheck_references
           crosscheck_compare crosscheck_common crosscheck_store crosscheck_engine)
