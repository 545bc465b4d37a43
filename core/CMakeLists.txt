# What every layer uses: the 3-vector, files written atomically, mapped and checked to be regular
# files, SHA-256, an allocator of huge pages for large buffers.
add_library(crosscheck_core atomic_file.cpp huge_page_allocator.cpp mapped_file.cpp regular_file.cpp
                            sha256.cpp)
target_include_directories(crosscheck_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crosscheck_core PRIVATE crypto)
