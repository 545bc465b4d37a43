# For every canonical scene in scenes/ that has a POV-Ray reference:
#   povray.<scene>        the engine's render against the committed POV-Ray reference, under the
#                         scene's tolerance (label povray; needs no POV-Ray)
#   povray-drift.<scene>  POV-Ray re-renders the exported scene; it must reproduce the committed
#                         reference to within one encoding step (label povray-drift)
file(GLOB CANONICAL_SCENES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenes/*.json)
foreach(scene_file ${CANONICAL_SCENES})
    get_filename_component(scene ${scene_file} NAME_WE)
    # Scenes POV-Ray cannot express (the Blender-only ones) have no POV-Ray reference.
    if(NOT EXISTS ${PROJECT_SOURCE_DIR}/references/povray/${scene}.exr)
        continue()
    endif()
    add_test(NAME povray.${scene}
        COMMAND crosscheck check ${scene_file} --references ${PROJECT_SOURCE_DIR}/references)
    set_tests_properties(povray.${scene} PROPERTIES LABELS povray)
    add_test(NAME povray-drift.${scene}
        COMMAND crosscheck refs --check ${scene_file} --references ${PROJECT_SOURCE_DIR}/references)
    # POV-Ray uses every core: one drift test at a time keeps the machine responsive.
    set_tests_properties(povray-drift.${scene} PROPERTIES LABELS povray-drift RESOURCE_LOCK povray)
endforeach()

# Tolerances discriminate: perturbed scenes and deliberate engine faults must fail against the
# committed references (label povray: needs the references, not POV-Ray).
add_executable(tolerance_tests ${CMAKE_CURRENT_SOURCE_DIR}/discrimination/tolerance_test.cpp)
target_link_libraries(tolerance_tests PRIVATE crosscheck_harness GTest::gtest_main)
target_compile_definitions(tolerance_tests PRIVATE CROSSCHECK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(tolerance_tests PROPERTIES LABELS povray)

# For every canonical scene in scenes/ that has a Blender (Cycles 3.4) reference:
#   blender.<scene>        the engine against the committed Blender reference, under the scene's
#                          tolerance, or the statistical z-test for sampled references (label
#                          blender; needs no Blender)
#   blender-drift.<scene>  Blender re-renders the exported data; it must reproduce the committed
#                          reference (label blender-drift)
foreach(scene_file ${CANONICAL_SCENES})
    get_filename_component(scene ${scene_file} NAME_WE)
    if(NOT EXISTS ${PROJECT_SOURCE_DIR}/references/blender/${scene}.exr)
        continue()
    endif()
    add_test(NAME blender.${scene}
        COMMAND crosscheck check ${scene_file} --renderer blender
                --references ${PROJECT_SOURCE_DIR}/references)
    set_tests_properties(blender.${scene} PROPERTIES LABELS blender)
    add_test(NAME blender-drift.${scene}
        COMMAND crosscheck refs --check --renderer blender ${scene_file}
                --references ${PROJECT_SOURCE_DIR}/references)
    # Blender uses every core: one drift test at a time.
    set_tests_properties(blender-drift.${scene} PROPERTIES LABELS blender-drift RESOURCE_LOCK blender)
endforeach()
