add_library(crosscheck_common generated_scenes.cpp gnuplot.cpp html.cpp progress.cpp stage_clock.cpp)
target_link_libraries(crosscheck_common PUBLIC crosscheck_process crosscheck_engine)
