include(GoogleTest)

# crosscheck_gtests(TARGET LABEL SHARDS [ALONE TEST...]): a GoogleTest executable's tests. In the
# default build each is a CTest test of its own (gtest_discover_tests), run, labelled and timed
# alone. The sanitizer build (CROSSCHECK_SANITIZE, `make test-sanitizers`) runs the same tests in
# SHARDS processes (GoogleTest's sharding, each shard a CTest test): a sanitized process takes
# 0.09 CPU s to start, which one process per test pays some 550 times (docs/performance.md §7).
# The ALONE tests, which measure their own process (its peak memory, or a child's, which starts
# from the parent's), keep a process each. Only the executables that build builds
# (SANITIZER_TARGETS in the Makefile) are registered so there.
function(crosscheck_gtests target label shards)
    cmake_parse_arguments(PARSE_ARGV 3 _arg "" "" "ALONE")
    if(NOT CROSSCHECK_SANITIZE)
        gtest_discover_tests(${target} PROPERTIES LABELS ${label})
        return()
    endif()
    set(_flags --gtest_also_run_disabled_tests --gtest_brief=1)
    set(_others "*")
    foreach(_test IN LISTS _arg_ALONE)
        add_test(NAME ${_test} COMMAND ${target} ${_flags} --gtest_filter=${_test})
        set_tests_properties(${_test} PROPERTIES LABELS ${label})
        string(APPEND _others ":-${_test}")
    endforeach()
    string(REPLACE "*:-" "-" _others "${_others}")
    string(REPLACE ":-" ":" _others "${_others}")
    math(EXPR _last "${shards} - 1")
    foreach(_i RANGE ${_last})
        set(_name ${target})
        if(shards GREATER 1)
            math(EXPR _n "${_i} + 1")
            set(_name ${target}.shard-${_n}-of-${shards})
        endif()
        add_test(NAME ${_name} COMMAND ${target} ${_flags} --gtest_filter=${_others})
        # Tens of seconds each: the long tests start first (COST).
        set_tests_properties(${_name} PROPERTIES LABELS ${label} COST 30)
        if(shards GREATER 1)
            set_tests_properties(${_name} PROPERTIES ENVIRONMENT
                                 "GTEST_TOTAL_SHARDS=${shards};GTEST_SHARD_INDEX=${_i}")
        endif()
    endforeach()
endfunction()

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
crosscheck_gtests(engine_tests unit 2)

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
crosscheck_gtests(harness_tests unit 2
                  ALONE ImageInput.AnExrBombIsRefusedFromItsHeaderWithLittleMemory)
include(${CMAKE_CURRENT_SOURCE_DIR}/browser.cmake)

# Stability where methods fail (label stability): finite, bounded, continuous, deterministic.
add_executable(stability_tests ${CMAKE_CURRENT_SOURCE_DIR}/stability/stability_test.cpp)
target_link_libraries(stability_tests PRIVATE crosscheck_engine GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(stability_tests PRIVATE CROSSCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
crosscheck_gtests(stability_tests stability 1)
include(${CMAKE_CURRENT_SOURCE_DIR}/fuzz.cmake)

# Reference regeneration killed at random moments (label stability; runs POV-Ray and Blender).
add_executable(kill_tests ${CMAKE_CURRENT_SOURCE_DIR}/stability/kill_test.cpp)
target_link_libraries(kill_tests PRIVATE crosscheck_store GTest::gtest_main)
target_compile_definitions(kill_tests PRIVATE CROSSCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                              CROSSCHECK_BINARY="$<TARGET_FILE:crosscheck>")
add_dependencies(kill_tests crosscheck)
# Its lock on both renderers is set in tests/list_properties.cmake.
gtest_discover_tests(kill_tests PROPERTIES LABELS stability COST 20)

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
                                 ${CMAKE_CURRENT_SOURCE_DIR}/statistical/combinations_test.cpp
                                 ${CMAKE_CURRENT_SOURCE_DIR}/statistical/cycles_ashikhmin_sampler_test.cpp
                                 ${CMAKE_CURRENT_SOURCE_DIR}/statistical/environment_test.cpp
                                 ${CMAKE_CURRENT_SOURCE_DIR}/statistical/global_illumination_test.cpp
                                 ${CMAKE_CURRENT_SOURCE_DIR}/statistical/light_field_test.cpp)
target_link_libraries(statistical_tests PRIVATE crosscheck_references GTest::gtest_main)
target_compile_definitions(statistical_tests PRIVATE CROSSCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(statistical_tests PROPERTIES LABELS blender COST 5)

# Measured materials against the analytic lobes they tabulate (label unit) and, transitively,
# against the committed Cycles references of those lobes (label blender: needs the references,
# not Blender), and the report's row of that check.
add_executable(measured_tests ${CMAKE_CURRENT_SOURCE_DIR}/measured/measured_twin_test.cpp)
target_link_libraries(measured_tests PRIVATE crosscheck_compare GTest::gtest_main)
target_compile_definitions(measured_tests PRIVATE CROSSCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The tests of canonical scenes' twins read the bounds recorded with the references, which
# measured.twin-bounds-current (below) holds equal to the computed ones: it is their fixture.
gtest_discover_tests(measured_tests PROPERTIES LABELS unit FIXTURES_REQUIRED measured.twin-bounds
                     COST 10)
add_executable(measured_reference_tests
               ${CMAKE_CURRENT_SOURCE_DIR}/measured/measured_reference_test.cpp)
target_link_libraries(measured_reference_tests PRIVATE crosscheck_report GTest::gtest_main)
target_compile_definitions(measured_reference_tests
                           PRIVATE CROSSCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(measured_reference_tests PROPERTIES LABELS blender
                     FIXTURES_REQUIRED measured.twin-bounds COST 10)
# The twins' tabulation bounds recorded with the references are the ones the engine computes
# (bit for bit), so the report may read them (label blender: beside the Cycles references).
add_test(NAME measured.twin-bounds-current
         COMMAND crosscheck twin-bounds --check --scenes-dir ${PROJECT_SOURCE_DIR}/scenes
                 --references ${PROJECT_SOURCE_DIR}/references)
set_tests_properties(measured.twin-bounds-current PROPERTIES LABELS blender
                     FIXTURES_SETUP measured.twin-bounds)

# Reference regeneration as a user runs it (labels povray-drift and blender-drift: runs both
# renderers): batched renders reproduce single renders bit for bit, and `crosscheck refs` on a
# clean checkout writes nothing and exits 0.
add_executable(batch_tests ${CMAKE_CURRENT_SOURCE_DIR}/references/batch_test.cpp)
target_link_libraries(batch_tests PRIVATE crosscheck_references GTest::gtest_main)
target_compile_definitions(batch_tests PRIVATE CROSSCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Its labels and lock are set in tests/list_properties.cmake.
gtest_discover_tests(batch_tests PROPERTIES COST 5)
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

# The physical profile (label povray: needs the references): of the two scenes the glob names,
# only blender-lambert-point is in it (lambert-point's light does not fall off), with both rows.
add_test(NAME report.profile-physical
    COMMAND crosscheck report --out ${CMAKE_BINARY_DIR}/report-profile-physical --no-stability
            --no-attribution --profile physical --scenes *lambert-point
            --scenes-dir ${PROJECT_SOURCE_DIR}/scenes --references ${PROJECT_SOURCE_DIR}/references)
set_tests_properties(report.profile-physical PROPERTIES LABELS povray
    PASS_REGULAR_EXPRESSION "report: profile physical, 2 comparisons, 0 fail, 0 warn, 2 pass")

# The report's scenes at once (label povray: needs the references): --jobs 1 and --jobs 3 write the
# same rows, images included (blender-area-light is sampled: its seeded runs overlap the others).
add_test(NAME report.jobs-same
    COMMAND ${CMAKE_COMMAND} -DCROSSCHECK=$<TARGET_FILE:crosscheck>
            -DSCENES=${PROJECT_SOURCE_DIR}/scenes -DREFERENCES=${PROJECT_SOURCE_DIR}/references
            -DOUT=${CMAKE_BINARY_DIR}/report-jobs "-DGLOB=blender-[al]*"
            -P ${CMAKE_CURRENT_SOURCE_DIR}/report_jobs.cmake)
set_tests_properties(report.jobs-same PROPERTIES LABELS povray
    PASS_REGULAR_EXPRESSION "of --jobs 1 and --jobs 3: the same rows")

# Attribution's visibility term (label povray-drift: POV-Ray renders the variants): a renderer
# that shadows every light, its copy of the scene edited so, is named by the shadows of the light
# stated without shadows.
add_test(NAME attribution.shadows-of-a-light-without-shadows
    COMMAND crosscheck report --out ${CMAKE_BINARY_DIR}/attribution-shadows --no-stability
            --scenes lambert-directional
            --renderer-command "sed -i -E 's/\"shadows\": *false/\"shadows\": true/g' {scene} && $<TARGET_FILE:crosscheck> render {scene} -o {out}"
            --scenes-dir ${PROJECT_SOURCE_DIR}/scenes --references ${PROJECT_SOURCE_DIR}/references)
set_tests_properties(attribution.shadows-of-a-light-without-shadows PROPERTIES
    LABELS povray-drift RESOURCE_LOCK povray
    PASS_REGULAR_EXPRESSION "FAIL lambert-directional vs povray: shadows of light 'sun' \\(100% of the light's difference")

# A failing statistical row is attributed by the z-tests of its variants (label blender: each
# variant of these scenes is the scene itself, so the committed reference serves and Blender is
# not run): a 5 % diffuse fault of the light, or of the environment, is named.
foreach(_case "cornell-box-1@panel@light 'panel'" "env-lambert-forest@environment@the environment")
    string(REPLACE "@" ";" _case "${_case}")
    list(GET _case 0 _scene)
    list(GET _case 1 _light)
    list(GET _case 2 _named)
    add_test(NAME attribution.statistical.${_scene}
        COMMAND crosscheck report --out ${CMAKE_BINARY_DIR}/attribution-statistical-${_scene}
                --no-stability --scenes ${_scene} --inject-fault scale:diffuse:${_light}:1.05
                --scenes-dir ${PROJECT_SOURCE_DIR}/scenes --references ${PROJECT_SOURCE_DIR}/references)
    set_tests_properties(attribution.statistical.${_scene} PROPERTIES LABELS blender
        PASS_REGULAR_EXPRESSION "FAIL ${_scene} vs blender: diffuse of ${_named} \\(z = [0-9.e+]+, [0-9]+ pixels failing by term")
endforeach()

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

# A statistical reference against a renderer under test (label blender: needs the references,
# not Blender): the engine's seeded runs through {seed} pass (blender-under-test.<scene>,
# tests/scene_tests.cmake.in); with one light's intensity 2 % higher in its copy of the scene
# (python3 edits it) they fail the z-test; without {seed}, the one image is judged under the
# stated assumption and the check says so.
set(_scale_panel "/usr/bin/python3 -c \"import json,sys; f=sys.argv[1]; s=json.load(open(f)); [l.update(intensity=[1.02*c for c in l['intensity']]) for l in s['lights'] if l['name']=='panel']; json.dump(s,open(f,'w'))\" {scene}")
foreach(_scene blender-area-light cornell-box-1)
    add_test(NAME statistical-under-test.light-2-percent.${_scene}
        COMMAND crosscheck check ${PROJECT_SOURCE_DIR}/scenes/${_scene}.json --renderer blender
                --references ${PROJECT_SOURCE_DIR}/references
                --renderer-command "${_scale_panel} && $<TARGET_FILE:crosscheck> render {scene} -o {out} --seed {seed}")
    set_tests_properties(statistical-under-test.light-2-percent.${_scene} PROPERTIES LABELS blender
        PASS_REGULAR_EXPRESSION "8 runs of the renderer under test .* z-test: .*: FAIL")
endforeach()
add_test(NAME statistical-under-test.one-image
    COMMAND crosscheck check ${PROJECT_SOURCE_DIR}/scenes/blender-area-light.json --renderer blender
            --references ${PROJECT_SOURCE_DIR}/references
            --renderer-command "$<TARGET_FILE:crosscheck> render {scene} -o {out}")
set_tests_properties(statistical-under-test.one-image PROPERTIES LABELS blender
    PASS_REGULAR_EXPRESSION "of one image \\(the command has no \\{seed\\}\\), assuming it is one draw with the per-pixel variance of one of the reference's 8 runs")
add_test(NAME statistical-under-test.report
    COMMAND crosscheck report --out ${CMAKE_BINARY_DIR}/statistical-under-test-report --no-stability
            --scenes blender-area-light --renderer-command "$<TARGET_FILE:crosscheck> render {scene} -o {out} --seed {seed}"
            --scenes-dir ${PROJECT_SOURCE_DIR}/scenes --references ${PROJECT_SOURCE_DIR}/references)
set_tests_properties(statistical-under-test.report PROPERTIES LABELS blender
    PASS_REGULAR_EXPRESSION "report: 1 comparisons, 0 fail, 0 warn, 1 pass")

# A renderer under test held to a looser stated tolerance (label povray: needs the references):
# the engine with its diffuse 6e-5 too bright fails lambert-point's tolerance and passes 4 x it,
# the check saying which it was held to.
set(_slightly_off "$<TARGET_FILE:crosscheck> render {scene} -o {out} --inject-fault scale:diffuse:key:1.00006")
add_test(NAME check.tolerance-scale.scene
    COMMAND crosscheck check ${PROJECT_SOURCE_DIR}/scenes/lambert-point.json
            --references ${PROJECT_SOURCE_DIR}/references --renderer-command "${_slightly_off}")
set_tests_properties(check.tolerance-scale.scene PROPERTIES LABELS povray WILL_FAIL TRUE)
add_test(NAME check.tolerance-scale.loosened
    COMMAND crosscheck check ${PROJECT_SOURCE_DIR}/scenes/lambert-point.json
            --references ${PROJECT_SOURCE_DIR}/references --renderer-command "${_slightly_off}"
            --tolerance-scale 4 --tolerance-reason "float32 arithmetic")
set_tests_properties(check.tolerance-scale.loosened PROPERTIES LABELS povray
    PASS_REGULAR_EXPRESSION "tolerance: held to 4 x the scene's tolerance \\(fail_steps 8, hard_fail 0.004, fail_percent 0.1\\): float32 arithmetic;.*PASS")
add_test(NAME report.tolerance-scale
    COMMAND crosscheck report --out ${CMAKE_BINARY_DIR}/report-tolerance-scale --no-stability
            --scenes lambert-point --renderer-command "${_slightly_off}"
            --tolerance-scale 4 --tolerance-reason "float32 arithmetic"
            --scenes-dir ${PROJECT_SOURCE_DIR}/scenes --references ${PROJECT_SOURCE_DIR}/references)
set_tests_properties(report.tolerance-scale PROPERTIES LABELS povray
    PASS_REGULAR_EXPRESSION "report: 1 comparisons, 0 fail, 0 warn, 1 pass")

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
# The adapter skeleton of docs/testing-your-renderer.md, examples/renderers/minimal (label povray:
# needs the references): it passes the camera calibration scene against both references and
# declines a scene with a sphere (exit status 3: not supported).
if(OIIOTOOL_EXECUTABLE)
    set(MINIMAL_ADAPTER
        "${PROJECT_SOURCE_DIR}/examples/renderers/minimal/minimal-adapter.py {scene} {out}")
    foreach(_case pass:camera-calibration not-supported:blender-lambert-sun)
        string(REPLACE ":" ";" _case "${_case}")
        list(GET _case 0 _name)
        list(GET _case 1 _scene)
        add_test(NAME example-minimal.${_name}
            COMMAND crosscheck report --out ${CMAKE_BINARY_DIR}/example-minimal-${_name}
                    --no-stability --no-attribution --scenes ${_scene}
                    --renderer-command "${MINIMAL_ADAPTER}"
                    --scenes-dir ${PROJECT_SOURCE_DIR}/scenes
                    --references ${PROJECT_SOURCE_DIR}/references)
    endforeach()
    set_tests_properties(example-minimal.pass PROPERTIES LABELS povray
        PASS_REGULAR_EXPRESSION "report: 2 comparisons, 0 fail, 0 warn, 2 pass, 0 not supported")
    set_tests_properties(example-minimal.not-supported PROPERTIES LABELS povray
        PASS_REGULAR_EXPRESSION "report: 2 comparisons, 0 fail, 0 warn, 0 pass, 2 not supported")
endif()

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
# Both "EXR bomb" tests (ImageIoTest.AnExrOverTheLimitIsRefusedFromItsHeaderBeforeAnyPixelIsAllocated,
# ImageInput.AnExrBombIsRefusedFromItsHeaderWithLittleMemory) read tests/images/data/
# bomb-12000x6000.exr, made once by
#   oiiotool --pattern constant:color=0,0,0 12000x6000 3 -d half --compression dwab -o bomb-12000x6000.exr
# 28 KB that decode to 864 MB as float RGB: made in each run instead, such a file takes 1.8 CPU s
# to write with OpenImageIO's writer and 5.6 CPU s and 1 GB of memory with oiiotool
# (docs/performance.md §7).
target_compile_definitions(image_io_tests PRIVATE CROSSCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
crosscheck_gtests(image_io_tests unit 1
    ALONE ImageIoTest.AnExrOverTheLimitIsRefusedFromItsHeaderBeforeAnyPixelIsAllocated)

# The folders are layers (label unit): every include runs down the chain scene → engine /
# exporters → references → compare → report (docs/architecture.md).
add_test(NAME architecture.layers
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/architecture/layers_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(architecture.layers PROPERTIES LABELS unit)

# The coverage matrix from the suite (label unit; docs/coverage.md): the committed page and the
# generated lines of docs/scene-format.md are what `crosscheck coverage --write` writes, and
# everything the loader accepts is validated by something, the test registry's names
# (tests/coverage/registry.json) held to this build's `ctest -N`.
add_test(NAME coverage.matches-docs
    COMMAND $<TARGET_FILE:crosscheck> coverage --source ${PROJECT_SOURCE_DIR} --check)
set_tests_properties(coverage.matches-docs PROPERTIES LABELS unit)
# The registry is held to a build that registers every test: the sanitizer build
# (CROSSCHECK_SANITIZE, `make test-sanitizers`) builds the unit executables only.
if(NOT CROSSCHECK_SANITIZE)
    add_test(NAME coverage.nothing-unvalidated
        COMMAND $<TARGET_FILE:crosscheck> coverage --source ${PROJECT_SOURCE_DIR}
                --ctest-dir ${PROJECT_BINARY_DIR} --require-validated)
    set_tests_properties(coverage.nothing-unvalidated PROPERTIES LABELS unit)
endif()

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
    set_tests_properties(docs-alone.${_name} PROPERTIES LABELS povray-drift RESOURCE_LOCK povray
                         COST 3)
endforeach()

# The order of a first run, when CTest has no timings of its own yet
# (Testing/Temporary/CTestCostData.txt, which a fresh clone lacks): CTest starts tests in
# descending COST, so the longest ones, and those holding a renderer's lock (one at a time),
# start first and the short ones fill the other core instead of leaving it idle at the end
# (docs/performance.md §7). Roughly their seconds on 2 cores; the executables' tests above, the
# scene tests (tests/scene_tests.cmake.in) and the conformance runs (examples/renderers) have
# theirs where they are registered.
set_tests_properties(measured.twin-bounds-current PROPERTIES COST 60)
set_tests_properties(bad_input.command_line PROPERTIES COST 23)
set_tests_properties(example-renderer.fail report.renderer-command-variants-fail
                     PROPERTIES COST 11)
set_tests_properties(facts.povray facts.cycles PROPERTIES COST 10)
set_tests_properties(attribution.blender attribution.shadows-of-a-light-without-shadows
                     PROPERTIES COST 4)

# List-valued properties of the executables' tests, set after their lists are read.
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
             ${CMAKE_CURRENT_SOURCE_DIR}/list_properties.cmake)
