# One test per canonical scene and reference renderer it declares in meta.references, listed by
# tests/scene_tests.cmake.in each time ctest starts (not when CMake configures), so a scene
# added under scenes/ is tested without a re-configure:
#   <renderer>.<scene>        the engine's render against the committed reference, under the
#                             scene's tolerance, or the statistical z-test for sampled
#                             references (label <renderer>; needs no renderer)
#   <renderer>-drift.<scene>  the renderer re-renders the exported scene; it must reproduce the
#                             committed reference (label <renderer>-drift). Blender's are
#                             rendered by one batch, blender-drift.batch, whose verdict on the
#                             scene the test reads (tests/drift_batch.cmake)
#   <renderer>-under-test.<scene>  for a statistical reference: the engine run as a renderer
#                             under test, `render --seed {seed}` 8 times, passes the z-test
#                             (label <renderer>)
# Labels: povray, povray-drift, blender, blender-drift.
set(CROSSCHECK_BIN ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/crosscheck)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/scene_tests.cmake.in
               ${CMAKE_CURRENT_BINARY_DIR}/scene_tests.cmake @ONLY)
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES
             ${CMAKE_CURRENT_BINARY_DIR}/scene_tests.cmake)

# Tolerances discriminate: perturbed scenes and deliberate engine faults must fail against the
# committed references (label povray: needs the references, not POV-Ray).
add_executable(tolerance_tests ${CMAKE_CURRENT_SOURCE_DIR}/discrimination/tolerance_test.cpp)
target_link_libraries(tolerance_tests PRIVATE crosscheck_compare GTest::gtest_main)
target_compile_definitions(tolerance_tests PRIVATE CROSSCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tolerance_tests PROPERTIES LABELS povray)

# The physical profile's scenes discriminate, against both renderers' committed references
# (labels povray and blender: needs the references, neither renderer).
add_executable(physical_discrimination_tests
               ${CMAKE_CURRENT_SOURCE_DIR}/discrimination/physical_test.cpp)
target_link_libraries(physical_discrimination_tests PRIVATE crosscheck_compare GTest::gtest_main)
target_compile_definitions(physical_discrimination_tests
                           PRIVATE CROSSCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Both labels are set in tests/list_properties.cmake.
gtest_discover_tests(physical_discrimination_tests)
