# libFuzzer targets (clang only), each with a seed corpus in tests/fuzz/ and a short smoke run in
# ctest (label fuzz; new inputs go to build-asan/fuzz-corpus*/):
#   scene_loader_fuzzer     scene files (tests/fuzz/corpus)
#   obj_mesh_fuzzer         OBJ mesh files, scene/obj_mesh.h (tests/fuzz/obj_corpus)
#   glb_mesh_fuzzer         binary glTF mesh files, scene/glb_mesh.h (tests/fuzz/glb_corpus)
#   environment_map_fuzzer  EXR environment maps as the scene loader reads them (exr_corpus)
#   merl_table_fuzzer       MERL tables, scene/merl_table.h (tests/fuzz/merl_corpus)
# The seeds are made by tests/fuzz/make_seeds.sh. A long run, with the asan preset
# (cmake --preset asan && cmake --build --preset asan --target NAME):
#   build-asan/bin/NAME -max_total_time=600 -rss_limit_mb=2048 -timeout=10 DIR tests/fuzz/SEEDS
# environment_map_fuzzer also wants -malloc_limit_mb=4096 (OpenEXR 3.1 allocates an unknown
# header attribute's declared size, up to 2 GiB, before it finds the file too short: address
# space, never touched, that the default limit reports), and -fork=1 -ignore_ooms=1 to go on
# past the EXR headers that do ask for that much memory.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND CROSSCHECK_FUZZ)
    # The code under test carries libFuzzer's coverage counters too, not only the fuzzers' own
    # files: without them a fuzzer sees a few dozen edges and mutates blind. Other executables
    # of the build link the sanitizer runtime, whose no-op hooks take the counters.
    foreach(lib crosscheck_core crosscheck_image crosscheck_scene)
        target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link)
    endforeach()
    # crosscheck_fuzzer(NAME SEEDS RUNS [libFuzzer flags...]): the target and its smoke run.
    function(crosscheck_fuzzer name seeds runs)
        add_executable(${name} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${name}.cpp)
        target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
        target_link_options(${name} PRIVATE -fsanitize=fuzzer)
        target_link_libraries(${name} PRIVATE crosscheck_scene)
        string(REPLACE "_fuzzer" "" short ${name})
        set(found ${CMAKE_BINARY_DIR}/fuzz-corpus-${short})
        file(MAKE_DIRECTORY ${found})
        add_test(NAME fuzz.${short}.smoke
            COMMAND ${name} -runs=${runs} -timeout=10 -rss_limit_mb=2048 ${ARGN}
                    ${found} ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/${seeds})
        set_tests_properties(fuzz.${short}.smoke PROPERTIES LABELS fuzz)
    endfunction()

    add_executable(scene_loader_fuzzer ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/scene_loader_fuzzer.cpp)
    target_compile_options(scene_loader_fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_options(scene_loader_fuzzer PRIVATE -fsanitize=fuzzer)
    target_link_libraries(scene_loader_fuzzer PRIVATE crosscheck_scene)
    file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz-corpus)
    add_test(NAME fuzz.scene_loader.smoke
        COMMAND scene_loader_fuzzer -runs=20000 -max_len=4096 -timeout=10
                ${CMAKE_BINARY_DIR}/fuzz-corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
    set_tests_properties(fuzz.scene_loader.smoke PROPERTIES LABELS fuzz)

    # Runs sized for a few seconds each under the sanitizers, with a fixed seed so that a smoke
    # run is the same run each time.
    crosscheck_fuzzer(obj_mesh_fuzzer obj_corpus 20000 -seed=1 -max_len=4096)
    crosscheck_fuzzer(glb_mesh_fuzzer glb_corpus 20000 -seed=1 -max_len=4096)
    # An EXR's header sizes what is decoded: a mutated one soon asks for hundreds of MB.
    crosscheck_fuzzer(environment_map_fuzzer exr_corpus 60 -seed=1 -max_len=4096)
    # Each run reads a 35 MB table.
    crosscheck_fuzzer(merl_table_fuzzer merl_corpus 100 -seed=1 -max_len=1024)

    # Inputs long runs found, each run once. Both make OpenEXR 3.1's C++ reader (Imf::InputFile,
    # from read_image) zero-fill a string attribute of the size its header declares before it
    # finds the file short: a 610-byte file, 1919877249 bytes, and a 751-byte one, 1801676177
    # bytes (each: exit 2 after about 1.8 GB and 6 to 8 s). They pass once image/image_io.cpp
    # refuses such a header before Imf::InputFile reads it (OpenEXRCore's exr_start_read refuses
    # both with EXR_CONTEXT_FLAG_STRICT_HEADER; without the flag it refuses only the first).
    add_test(NAME fuzz.environment_map.regressions
        COMMAND environment_map_fuzzer -rss_limit_mb=1024
                ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/exr_regressions/string-attribute-of-1919877249-bytes.exr
                ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/exr_regressions/string-attribute-of-1801676177-bytes.exr)
    set_tests_properties(fuzz.environment_map.regressions PROPERTIES LABELS fuzz)
endif()
