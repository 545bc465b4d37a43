include(GoogleTest)

# The tests' own code only sets up and asserts: -O1 (the code under test keeps its level).
add_compile_options($<$<CONFIG:Release>:-O1>)

# Engine unit tests: one executable built from every tests/engine/*_test.cpp.
file(GLOB ENGINE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/engine/*_test.cpp)
add_executable(engine_tests ${ENGINE_TEST_SOURCES})
target_link_libraries(engine_tests
    PRIVATE crosscheck_engine GTest::gtest_main nlohmann_json::nlohmann_json
            # glb_mesh_test edits .glb files as tinygltf models.
            TinyGLTF::TinyGLTF)
target_compile_definitions(engine_tests PRIVATE CROSSCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# GoogleTest's and nlohmann/json's headers, compiled once per test executable of many files
# rather than once per file.
target_precompile_headers(engine_tests PRIVATE <gtest/gtest.h> <nlohmann/json.hpp>)
gtest_discover_tests(engine_tests PROPERTIES LABELS unit)

# Further test executables (e.g. the harness tests) go below, each with its own
# add_executable / target_link_libraries / gtest_discover_tests(... PROPERTIES LABELS ...).

# One test per (canonical scene, reference renderer), labelled for CI sharding: see scenes.cmake.
include(${CMAKE_CURRENT_SOURCE_DIR}/scenes.cmake)

# Harness and POV-Ray exporter unit tests: one executable built from every tests/harness/*_test.cpp
# (the POV-Ray end-to-end cases skip themselves when povray is not on PATH).
file(GLOB HARNESS_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/harness/*_test.cpp)
add_executable(harness_tests ${HARNESS_TEST_SOURCES})
target_link_libraries(harness_tests
    PRIVATE crosscheck_harness GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(harness_tests PRIVATE CROSSCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                 CROSSCHECK_BINARY="$<TARGET_FILE:crosscheck>")
add_dependencies(harness_tests crosscheck)
target_precompile_headers(harness_tests PRIVATE <gtest/gtest.h> <nlohmann/json.hpp>)
gtest_discover_tests(harness_tests PROPERTIES LABELS unit)
include(${CMAKE_CURRENT_SOURCE_DIR}/browser.cmake)

# Stability where methods fail (label stability): finite, bounded, continuous, deterministic.
add_executable(stability_tests ${CMAKE_CURRENT_SOURCE_DIR}/stability/stability_test.cpp)
target_link_libraries(stability_tests PRIVATE crosscheck_engine GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(stability_tests PRIVATE CROSSCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(stability_tests PROPERTIES LABELS stability)
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz.cmake)

# Reference regeneration killed at random moments (label stability; runs POV-Ray and Blender).
add_executable(kill_tests ${CMAKE_CURRENT_SOURCE_DIR}/stability/kill_test.cpp)
target_link_libraries(kill_tests PRIVATE crosscheck_store GTest::gtest_main)
target_compile_definitions(kill_tests PRIVATE CROSSCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              CROSSCHECK_BINARY="$<TARGET_FILE:crosscheck>")
add_dependencies(kill_tests crosscheck)
gtest_discover_tests(kill_tests PROPERTIES LABELS stability RESOURCE_LOCK "povray;blender")

# Bad input, clear errors: every input class of docs/bad-input.md, made on the fly (label unit).
add_test(NAME bad_input.command_line
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_input/bad_input_test.sh $<TARGET_FILE:crosscheck>
            ${PROJECT_SOURCE_DIR}/scenes ${PROJECT_SOURCE_DIR}/references)
set_tests_properties(bad_input.command_line PROPERTIES LABELS unit)

# The JSON Schema agrees with the loader (label unit): every scene of the repository is valid
# under schema/scene.schema.json, and each schema class of bad input is refused by both the
# loader and Ajv at the same pointer (tests/schema/schema_test.mjs; Ajv is installed in
# tests/schema by tools/install-deps.sh).
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE)
    add_test(NAME schema.agrees-with-loader
        COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/schema/schema_test.mjs
                $<TARGET_FILE:crosscheck> ${PROJECT_SOURCE_DIR})
    set_tests_properties(schema.agrees-with-loader PROPERTIES LABELS unit)
else()
    message(WARNING "node not found: the schema test is not registered (tools/install-deps.sh installs it)")
endif()

# The statistical comparison of sampled (area-light, environment, global-illumination) scenes against committed Cycles
# references neither flakes nor hides a 1 % bias (label blender: needs the references, not
# Blender).
add_executable(statistical_tests ${CMAKE_CURRENT_SOURCE_DIR}/statistical/area_light_test.cpp
                                 ${CMAKE_CURRENT_SOURCE_DIR}/statistical/environment_test.cpp
                                 ${CMAKE_CURRENT_SOURCE_DIR}/statistical/global_illumination_test.cpp
                                 ${CMAKE_CURRENT_SOURCE_DIR}/statistical/light_field_test.cpp)
target_link_libraries(statistical_tests PRIVATE crosscheck_references GTest::gtest_main)
target_compile_definitions(statistical_tests PRIVATE CROSSCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(statistical_tests PROPERTIES LABELS blender)

# Measured materials against the analytic lobes they tabulate (label unit) and, transitively,
# against the committed Cycles references of those lobes (label blender: needs the references,
# not Blender), and the report's row of that check.
add_executable(measured_tests ${CMAKE_CURRENT_SOURCE_DIR}/measured/measured_twin_test.cpp)
target_link_libraries(measured_tests PRIVATE crosscheck_compare GTest::gtest_main)
target_compile_definitions(measured_tests PRIVATE CROSSCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(measured_tests PROPERTIES LABELS unit)
add_executable(measured_reference_tests
               ${CMAKE_CURRENT_SOURCE_DIR}/measured/measured_reference_test.cpp)
target_link_libraries(measured_reference_tests PRIVATE crosscheck_report GTest::gtest_main)
target_compile_definitions(measured_reference_tests
                           PRIVATE CROSSCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(measured_reference_tests PROPERTIES LABELS blender)

# Reference regeneration as a user runs it (labels povray-drift and blender-drift: runs both
# renderers): batched renders reproduce single renders bit for bit, and `crosscheck refs` on a
# clean checkout writes nothing and exits 0.
add_executable(batch_tests ${CMAKE_CURRENT_SOURCE_DIR}/references/batch_test.cpp)
target_link_libraries(batch_tests PRIVATE crosscheck_references GTest::gtest_main)
target_compile_definitions(batch_tests PRIVATE CROSSCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(batch_tests PROPERTIES LABELS "povray-drift;blender-drift"
                     RESOURCE_LOCK "povray;blender")
add_test(NAME refs.unchanged
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/references/refs_unchanged_test.sh
            $<TARGET_FILE:crosscheck> ${PROJECT_SOURCE_DIR}/scenes ${PROJECT_SOURCE_DIR}/references)
set_tests_properties(refs.unchanged PROPERTIES LABELS "povray-drift;blender-drift"
                     RESOURCE_LOCK "povray;blender")

# Error attribution with Cycles as the reference (label blender-drift: runs Blender): a glossy
# lobe broken on purpose is named, term and light, from one batched Blender run of the variants.
add_test(NAME attribution.blender
    COMMAND crosscheck report --out ${CMAKE_BINARY_DIR}/attribution-blender --no-stability
            --scenes blender-plastic --inject-fault scale:highlight:key:1.05
            --scenes-dir ${PROJECT_SOURCE_DIR}/scenes --references ${PROJECT_SOURCE_DIR}/references)
set_tests_properties(attribution.blender PROPERTIES LABELS blender-drift RESOURCE_LOCK blender
    PASS_REGULAR_EXPRESSION "FAIL blender-plastic vs blender: highlight of light 'key' \\(100%")

# Another renderer under test (label povray: needs the references, not POV-Ray): the engine run
# as an external command passes the report; a command that crashes fails it, with the crash.
add_test(NAME report.renderer-command
    COMMAND crosscheck report --out ${CMAKE_BINARY_DIR}/report-renderer-command --no-stability
            --scenes lambert-* --renderer-command "$<TARGET_FILE:crosscheck> render {scene} -o {out}"
            --scenes-dir ${PROJECT_SOURCE_DIR}/scenes --references ${PROJECT_SOURCE_DIR}/references)
set_tests_properties(report.renderer-command PROPERTIES LABELS povray
    PASS_REGULAR_EXPRESSION "report: 4 comparisons, 0 fail, 0 warn, 4 pass")
add_test(NAME report.renderer-command-crash
    COMMAND crosscheck report --out ${CMAKE_BINARY_DIR}/report-renderer-command-crash --no-stability
            --scenes lambert-point --renderer-command "kill -SEGV $$ # {scene} {out}"
            --scenes-dir ${PROJECT_SOURCE_DIR}/scenes --references ${PROJECT_SOURCE_DIR}/references)
set_tests_properties(report.renderer-command-crash PROPERTIES LABELS povray
    PASS_REGULAR_EXPRESSION "FAIL lambert-point vs povray: the renderer under test killed by signal 11")
# Each other way a renderer under test goes wrong fails its scene's row with its cause: missing,
# hanging, writing nothing, garbage, an image of another size (the engine on its copy of the
# scene, made wider), a write outside its folder, a committed reference copied (the repository
# is hidden from it), {out} left a FIFO or a link to the reference.
set(_wider "sed 's/\"width\": 160/\"width\": 200/' {scene} > wide.json && $<TARGET_FILE:crosscheck> render wide.json -o {out}")
set(_reference "${PROJECT_SOURCE_DIR}/references/povray/lambert-point.exr")
foreach(_case
        "missing@no-such-renderer {scene} {out}@not found"
        "hang@sleep 60 # {scene} {out}@timed out after 1 s"
        "nothing@true {scene} {out}@wrote no image at"
        "garbage@echo garbage > {out} # {scene}@wrote an unreadable image"
        "wrong-size@${_wider}@wrote a 200x120 image. the scene's image is 160x120"
        "outside@touch /tmp/crosscheck-outside-probe # {scene} {out}@exited with status 1 .it may write only in its work folder"
        "reference@cp ${_reference} {out} || true # {scene}@wrote no image at"
        "fifo@mkfifo {out} # {scene}@wrote a FIFO at {out}"
        "link@ln -s ${_reference} {out} # {scene}@wrote a symbolic link at {out}")
    string(REPLACE "@" ";" _case "${_case}")
    list(GET _case 0 _name)
    list(GET _case 1 _command)
    list(GET _case 2 _cause)
    add_test(NAME report.renderer-command-${_name}
        COMMAND crosscheck report --out ${CMAKE_BINARY_DIR}/report-renderer-command-${_name}
                --no-stability --scenes lambert-point --renderer-command "${_command}" --timeout 1
                --scenes-dir ${PROJECT_SOURCE_DIR}/scenes --references ${PROJECT_SOURCE_DIR}/references)
    set_tests_properties(report.renderer-command-${_name} PROPERTIES LABELS povray
        PASS_REGULAR_EXPRESSION "FAIL lambert-point vs povray: the renderer under test .*${_cause}")
endforeach()

# One pixel of the engine's image made white (oiiotool, installed with OpenImageIO): the row's
# cause is that isolated pixel, the rest of the image within the threshold, no edge shift and no
# term (label povray: needs the references, not POV-Ray; docs/report.md, "Isolated pixels").
find_program(OIIOTOOL_EXECUTABLE oiiotool)
if(OIIOTOOL_EXECUTABLE)
    add_test(NAME report.renderer-command-isolated-pixel
        COMMAND crosscheck report --out ${CMAKE_BINARY_DIR}/report-renderer-command-isolated-pixel
                --no-stability --no-attribution --scenes lambert-point
                --renderer-command "$<TARGET_FILE:crosscheck> render {scene} -o e.exr && ${OIIOTOOL_EXECUTABLE} e.exr --fill:color=1,1,1 1x1+30+35 -o {out}"
                --scenes-dir ${PROJECT_SOURCE_DIR}/scenes --references ${PROJECT_SOURCE_DIR}/references)
    set_tests_properties(report.renderer-command-isolated-pixel PROPERTIES LABELS povray
        PASS_REGULAR_EXPRESSION "FAIL lambert-point vs povray: 1 isolated pixel at \\(30, 35\\), off by 1 \\(65535 steps\\), over the hard bound [0-9.e-]+; elsewhere no pixel over 2 steps, max [0-9.e-]+ \\(0\\.[0-9]+ steps\\)\n")
endif()

# The worked example of docs/testing-your-renderer.md, examples/renderer-under-test.sh: the engine
# without the highlight of light 'green', declining grid area lights (exit status 3). It passes
# phong-ramp (no light 'green'; label povray: needs the references, not POV-Ray), is "not
# supported" on area-light-soft-shadows (povray), and fails complete-colored, the report naming
# the term and the light from its own runs of the variant scenes (povray-drift: POV-Ray renders
# the variants' references).
set(EXAMPLE_RENDERER
    "${PROJECT_SOURCE_DIR}/examples/renderer-under-test.sh $<TARGET_FILE:crosscheck> {scene} {out}")
foreach(_case pass:phong-ramp not-supported:area-light-soft-shadows fail:complete-colored)
    string(REPLACE ":" ";" _case "${_case}")
    list(GET _case 0 _name)
    list(GET _case 1 _scene)
    add_test(NAME example-renderer.${_name}
        COMMAND crosscheck report --out ${CMAKE_BINARY_DIR}/example-renderer-${_name}
                --no-stability --scenes ${_scene} --renderer-command "${EXAMPLE_RENDERER}"
                --scenes-dir ${PROJECT_SOURCE_DIR}/scenes --references ${PROJECT_SOURCE_DIR}/references)
endforeach()
set_tests_properties(example-renderer.pass PROPERTIES LABELS povray
    PASS_REGULAR_EXPRESSION "report: 1 comparisons, 0 fail, 0 warn, 1 pass, 0 not supported")
set_tests_properties(example-renderer.not-supported PROPERTIES LABELS povray
    PASS_REGULAR_EXPRESSION "report: 1 comparisons, 0 fail, 0 warn, 0 pass, 1 not supported")
# A renderer under test that fails on the variant scenes: the row says attribution failed, why.
add_test(NAME report.renderer-command-variants-fail
    COMMAND crosscheck report --out ${CMAKE_BINARY_DIR}/report-renderer-command-variants-fail
            --no-stability --scenes complete-colored
            --renderer-command "echo {scene} | grep -qv variant && $<TARGET_FILE:crosscheck> render {scene} -o {out} --without-term highlight:green"
            --scenes-dir ${PROJECT_SOURCE_DIR}/scenes --references ${PROJECT_SOURCE_DIR}/references)
set_tests_properties(report.renderer-command-variants-fail PROPERTIES LABELS povray-drift
    RESOURCE_LOCK povray
    PASS_REGULAR_EXPRESSION "FAIL complete-colored vs povray: attribution failed: the renderer under test exited with status 1")
set_tests_properties(example-renderer.fail PROPERTIES LABELS povray-drift RESOURCE_LOCK povray
    PASS_REGULAR_EXPRESSION "FAIL complete-colored vs povray: highlight of light 'green' \\(100% of the difference by term, 100% by light\\); from 7 extra runs of the renderer under test")

# The engine's image files (OpenEXR, libpng) against OpenImageIO, bit for bit (label unit).
add_executable(image_io_tests ${CMAKE_CURRENT_SOURCE_DIR}/images/image_io_test.cpp)
target_link_libraries(image_io_tests PRIVATE crosscheck_engine OpenImageIO::OpenImageIO GTest::gtest_main)
target_include_directories(image_io_tests PRIVATE ${PROJECT_SOURCE_DIR})
gtest_discover_tests(image_io_tests PROPERTIES LABELS unit)

# The folders are layers (label unit): every include runs down the chain scene → engine /
# exporters → references → compare → report (docs/architecture.md).
add_test(NAME architecture.layers
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/architecture/layers_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture.layers PROPERTIES LABELS unit)

# The project cites itself (label unit): no tracked file refers to documents outside the
# repository; every Markdown link, anchor and "docs/NAME.md §N" citation resolves.
add_test(NAME architecture.self-citation
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/architecture/self_citation_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture.self-citation PROPERTIES LABELS unit)
find_program(PYTHON3_EXECUTABLE python3 REQUIRED)
add_test(NAME docs.links
    COMMAND ${PYTHON3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/architecture/docs_links_test.py
            ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.links PROPERTIES LABELS unit)

# The POV-Ray facts no canonical scene exercises (label facts: runs POV-Ray, under a minute):
# pairs of small scenes that must render identical or different images (docs/povray-facts.md).
add_test(NAME facts.povray
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/facts/povray_facts.sh ${CMAKE_CURRENT_BINARY_DIR}/facts)
set_tests_properties(facts.povray PROPERTIES LABELS facts RESOURCE_LOCK povray)
# The Cycles facts no canonical scene shows (label facts: runs Blender, a few seconds): one light per
# light-sampling step, and a constant world lighting a diffuse surface by ρ·W.
add_test(NAME facts.cycles
    COMMAND blender -b --factory-startup --python-exit-code 1
            -P ${CMAKE_CURRENT_SOURCE_DIR}/facts/cycles_facts.py -- ${CMAKE_CURRENT_BINARY_DIR}/facts)
set_tests_properties(facts.cycles PROPERTIES LABELS facts RESOURCE_LOCK blender)

# Scenes written from the documentation alone, against POV-Ray equivalents written by hand
# (tests/docs_alone/run.sh): one test per scene, label povray-drift (runs POV-Ray).
file(GLOB _docs_alone_scenes ${CMAKE_CURRENT_SOURCE_DIR}/docs_alone/*.json)
foreach(_file ${_docs_alone_scenes})
    get_filename_component(_name ${_file} NAME_WE)
    add_test(NAME docs-alone.${_name}
             COMMAND env OUT=${CMAKE_CURRENT_BINARY_DIR}/docs_alone WT=1
                     bash ${CMAKE_CURRENT_SOURCE_DIR}/docs_alone/run.sh $<TARGET_FILE:crosscheck>
                     ${_name})
    set_tests_properties(docs-alone.${_name} PROPERTIES LABELS povray-drift RESOURCE_LOCK povray)
endforeach()
