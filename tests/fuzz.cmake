# libFuzzer target for the scene loader (clang only). ctest runs a short smoke run over the
# corpus in tests/fuzz/corpus (label fuzz); a long run is
#   build-asan/bin/scene_loader_fuzzer -max_total_time=600 tests/fuzz/corpus
# with the asan preset (cmake --preset asan && cmake --build --preset asan).
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND CROSSCHECK_FUZZ)
    add_executable(scene_loader_fuzzer ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/scene_loader_fuzzer.cpp)
    target_compile_options(scene_loader_fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_options(scene_loader_fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_libraries(scene_loader_fuzzer PRIVATE crosscheck_scene)
    file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz-corpus)
    add_test(NAME fuzz.scene_loader.smoke
        COMMAND scene_loader_fuzzer -runs=20000 -max_len=4096 -timeout=10
                ${CMAKE_BINARY_DIR}/fuzz-corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
    set_tests_properties(fuzz.scene_loader.smoke PROPERTIES LABELS fuzz)
endif()
