# The report in a real browser (label browser): a report of the canonical suite is written into
# the build folder, then tests/browser/report_test.mjs opens it in Debian's headless Chromium and
# checks console errors, images, swap and filters, saving browser-report.png beside it.
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE)
    set(_report ${CMAKE_BINARY_DIR}/browser-report)
    add_test(NAME browser.write-report
        COMMAND crosscheck report --out ${_report} --no-attribution
                --scenes-dir ${PROJECT_SOURCE_DIR}/scenes --references ${PROJECT_SOURCE_DIR}/references
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    set_tests_properties(browser.write-report PROPERTIES LABELS browser FIXTURES_SETUP report)
    add_test(NAME browser.report
        COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser/report_test.mjs ${_report}
                ${CMAKE_BINARY_DIR}/browser-report.png)
    set_tests_properties(browser.report PROPERTIES LABELS browser FIXTURES_REQUIRED report)
else()
    message(WARNING "node not found: the browser test is not registered (tools/install-deps.sh installs it)")
endif()
