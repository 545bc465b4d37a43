# three.js under test (label conformance): examples/renderers/threejs/conformance.mjs starts one
# headless Chromium holding three.js (the render server) and runs the report over the canonical
# suite with the client as the renderer command; results.json goes to
# <build>/conformance/threejs. three.js and playwright-core are pinned by package-lock.json here
# and installed by tools/install-deps.sh (npm ci).
find_program(NODE_EXECUTABLE node)
if(NODE_EXECUTABLE AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/node_modules/three)
    add_test(NAME conformance.threejs
        COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/conformance.mjs $<TARGET_FILE:crosscheck>
                --out ${CMAKE_BINARY_DIR}/conformance/threejs --no-stability
                --scenes-dir ${PROJECT_SOURCE_DIR}/scenes --references ${PROJECT_SOURCE_DIR}/references
        WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    # Attribution renders the failing scenes' variants with POV-Ray and Blender.
    set_tests_properties(conformance.threejs PROPERTIES LABELS conformance
        RESOURCE_LOCK "povray;blender" TIMEOUT 1800 FIXTURES_SETUP conformance.threejs COST 65)
    # Lambert, ambient and camera agree within the bound bound.mjs states (the rasteriser's
    # sub-pixel vertex positions), on the images the run kept.
    add_test(NAME conformance.threejs-lambert-bound
        COMMAND ${NODE_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/bound.mjs
                ${CMAKE_BINARY_DIR}/conformance/threejs/images ${PROJECT_SOURCE_DIR}/scenes
                ${PROJECT_SOURCE_DIR}/references)
    set_tests_properties(conformance.threejs-lambert-bound PROPERTIES LABELS conformance
        FIXTURES_REQUIRED conformance.threejs)
else()
    message(WARNING "node or examples/renderers/threejs/node_modules not found: conformance.threejs is not registered (tools/install-deps.sh installs them)")
endif()
