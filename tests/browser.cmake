# The report in a real browser (label browser): a report of the canonical suite with one term
# broken on purpose (the diffuse term of every light named 'spot', 5 % too bright: lambert-spot
# and blender-lambert-spot fail, the rest pass) is written into the build folder; the fixture
# passes when the report names that term and light. Then tests/browser/report_test.mjs opens it
# in Debian's headless Chromium and checks console errors, images, swap, filters and zoom, and
# what a person sees at 1366x768 and 1920x1080 (the broken term and light named without
# scrolling among them), saving browser-report-WxH.png beside it. The report embeds a bench of one
# scene, written first (browser.write-bench), whose own page tests/browser/bench_test.mjs checks.
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE)
    # A bench of one small scene (its POV-Ray points, no Blender), whose page is checked and which
    # the report embeds: the cheapest setting within the tolerance, each chart's numbered points.
    set(_bench ${CMAKE_BINARY_DIR}/browser-bench)
    add_test(NAME browser.write-bench
        COMMAND crosscheck bench --out ${_bench} --scenes lambert-point --runs 1 --threads 2
                --no-blender --scenes-dir ${PROJECT_SOURCE_DIR}/scenes
                --references ${PROJECT_SOURCE_DIR}/references
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    # COST: it sets up browser.write-report (COST 45, below), so it starts as early.
    set_tests_properties(browser.write-bench PROPERTIES LABELS browser FIXTURES_SETUP bench
        RESOURCE_LOCK povray COST 45)
    add_test(NAME browser.bench
        COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/bench_test.mjs ${_bench}
                ${CMAKE_BINARY_DIR}/browser-bench)
    set_tests_properties(browser.bench PROPERTIES LABELS browser FIXTURES_REQUIRED bench)
    set(_report ${CMAKE_BINARY_DIR}/browser-report)
    add_test(NAME browser.write-report
        COMMAND crosscheck report --out ${_report} --inject-fault scale:diffuse:spot:1.05
                --scenes-dir ${PROJECT_SOURCE_DIR}/scenes --references ${PROJECT_SOURCE_DIR}/references
                --bench ${_bench}
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    # The report exits 1 on its failing rows; its output must name the broken term and light.
    set_tests_properties(browser.write-report PROPERTIES LABELS browser FIXTURES_SETUP report
        FIXTURES_REQUIRED bench RESOURCE_LOCK "povray;blender" COST 45
        PASS_REGULAR_EXPRESSION "FAIL lambert-spot vs povray: diffuse of light 'spot'")
    add_test(NAME browser.report
        COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/report_test.mjs ${_report}
                ${CMAKE_BINARY_DIR}/browser-report --cause "diffuse of light 'spot'")
    set_tests_properties(browser.report PROPERTIES LABELS browser FIXTURES_REQUIRED report)
else()
    message(WARNING "node not found: the browser test is not registered (tools/install-deps.sh installs it)")
endif()
