# The harness, one library per folder, in the order data flows through them; each links only the
# folders before it (tests/architecture/layers_test.sh checks the includes).
#   process/     confined child processes and their work folders
#   store/       the committed references and their provenance
#   common/      terminal progress, HTML text, gnuplot charts, generated scenes
#   compare/     images in, verdicts out: per-pixel, statistical, edges, a scene's tolerance
#   references/  the renderers that make references (POV-Ray, Blender) and the renderer under
#                test run as a command; the canonical suite and its declared renderers
#   attribution/ the single-light and single-term variants of a failing scene
#   stability/   the regimes where methods fail, and their series
#   bench/       speed against accuracy
#   report/      the HTML page, JUnit, results.json
#   coverage/    the coverage matrix: probe scenes, the test registry, docs/coverage.md
add_subdirectory(process)
add_subdirectory(store)
add_subdirectory(common)
add_subdirectory(compare)
add_subdirectory(references)
add_subdirectory(attribution)
add_subdirectory(stability)
add_subdirectory(bench)
add_subdirectory(report)
add_subdirectory(coverage)

# Everything above, for the command line and the tests.
add_library(crosscheck_harness INTERFACE)
target_link_libraries(crosscheck_harness INTERFACE crosscheck_report crosscheck_coverage)
