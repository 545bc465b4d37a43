add_library(crosscheck_compare compare.cpp edges.cpp explained.cpp held_tolerance.cpp
                               image_algorithms_loader.cpp
                               measured_twin.cpp scene_check.cpp
                               statistical.cpp)
target_link_libraries(crosscheck_compare PUBLIC crosscheck_store crosscheck_engine
                                         PRIVATE ${CMAKE_DL_LIBS})

# OpenImageIO's algorithms in a library of their own, loaded with dlopen by the commands that
# compare images (image_algorithms.h); nothing links it, so nothing else loads OpenImageIO's
# dependencies.
add_library(crosscheck_oiio SHARED image_algorithms_oiio.cpp ${PROJECT_SOURCE_DIR}/image/image.cpp
                                   ${PROJECT_SOURCE_DIR}/image/image_limits.cpp
                                   ${PROJECT_SOURCE_DIR}/core/regular_file.cpp)
target_include_directories(crosscheck_oiio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(crosscheck_oiio PRIVATE OpenImageIO::OpenImageIO)
set_target_properties(crosscheck_oiio PROPERTIES
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
add_dependencies(crosscheck_compare crosscheck_oiio)
