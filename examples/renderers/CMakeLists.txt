# Real renderers under test, one folder each (docs/testing-your-renderer.md). Each folder adds
# the CTest conformance.NAME (label conformance), which runs `crosscheck report` over the suite
# with the renderer in the engine's place, writes <build>/conformance/NAME/results.json and sets
# up the fixture of the same name.
add_subdirectory(sunflow)
add_subdirectory(threejs)

# conformance.table: the conformance table (docs/conformance.md) made from the runs' results
# must be the committed one. Every renderer's run is required: a run that is absent (its test not
# registered, or its results.json not written) fails the table, it is not left out of it.
set(CONFORMANCE_RENDERERS sunflow threejs)
set(_results "")
set(_fixtures "")
foreach(_renderer IN LISTS CONFORMANCE_RENDERERS)
    list(APPEND _results --results "${_renderer}=${CMAKE_BINARY_DIR}/conformance/${_renderer}/results.json")
    list(APPEND _fixtures conformance.${_renderer})
endforeach()
add_test(NAME conformance.table
    COMMAND crosscheck conformance ${_results} --check ${PROJECT_SOURCE_DIR}/docs/conformance.md
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(conformance.table PROPERTIES LABELS conformance
    FIXTURES_REQUIRED "${_fixtures}")
