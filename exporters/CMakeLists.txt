add_library(crosscheck_exporters
    povray/povray_exporter.cpp
)
target_link_libraries(crosscheck_exporters PUBLIC crosscheck_engine)
