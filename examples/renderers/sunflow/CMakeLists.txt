# Sunflow 0.07 under test (docs/testing-your-renderer.md): sunflow-adapter.py writes each scene as
# a Sunflow scene and renders it with SunflowDriver, compiled here against Debian's sunflow.jar
# (tools/install-deps.sh installs the sunflow package and the JDK).
find_package(Java 17 REQUIRED COMPONENTS Development)
find_file(SUNFLOW_JAR sunflow.jar PATHS /usr/share/java NO_DEFAULT_PATH REQUIRED)

# The renderer under test sees only the executables its command names (the repository and the
# build folder are hidden from it): the driver's jar is made executable so that naming it in the
# command keeps it visible, as the adapter script is.
set(SUNFLOW_DRIVER ${CMAKE_CURRENT_BINARY_DIR}/sunflow-driver.jar)
add_custom_command(OUTPUT ${SUNFLOW_DRIVER}
    COMMAND ${CMAKE_COMMAND} -E rm -rf classes
    COMMAND ${Java_JAVAC_EXECUTABLE} -Xlint:all -Werror -encoding UTF-8 -cp ${SUNFLOW_JAR} -d classes
            ${CMAKE_CURRENT_SOURCE_DIR}/SunflowDriver.java
    COMMAND ${Java_JAR_EXECUTABLE} cf sunflow-driver.jar.tmp -C classes .
    COMMAND chmod +x sunflow-driver.jar.tmp
    COMMAND ${CMAKE_COMMAND} -E rename sunflow-driver.jar.tmp ${SUNFLOW_DRIVER}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/SunflowDriver.java
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    COMMENT "Compiling the Sunflow driver")
add_custom_target(sunflow_driver ALL DEPENDS ${SUNFLOW_DRIVER})

# conformance.sunflow: the whole suite with Sunflow under test. `report` exits 1 when a
# comparison fails, which Sunflow's known differences do: the run passes when the report is
# written (its summary line), and conformance.table judges what it found.
set(SUNFLOW_COMMAND "${CMAKE_CURRENT_SOURCE_DIR}/sunflow-adapter.py ${SUNFLOW_DRIVER} {scene} {out}")
add_test(NAME conformance.sunflow
    COMMAND crosscheck report --no-stability --out ${CMAKE_BINARY_DIR}/conformance/sunflow
            --renderer-command ${SUNFLOW_COMMAND} --timeout 120
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
# Attribution renders the failing scenes' variants with POV-Ray and Blender too.
set_tests_properties(conformance.sunflow PROPERTIES LABELS conformance
    FIXTURES_SETUP conformance.sunflow RESOURCE_LOCK "povray;blender" TIMEOUT 900 COST 35
    PASS_REGULAR_EXPRESSION "report: [0-9]+ comparisons, ")

# conformance.sunflow-highlight: a Phong highlight without ⟨N·L⟩ under an inverse-square light
# (checks/phong-inverse-square.json; no scene of the suite has one), which Sunflow renders with
# ⟨N·L⟩ (ShadingState.specularPhong): the report must name the highlight. Its POV-Ray reference
# is made in the build folder first.
set(_checks ${CMAKE_BINARY_DIR}/conformance/sunflow-checks)
add_test(NAME conformance.sunflow-highlight-reference
    COMMAND crosscheck refs --scenes-dir ${CMAKE_CURRENT_SOURCE_DIR}/checks
            --references ${_checks}/references)
set_tests_properties(conformance.sunflow-highlight-reference PROPERTIES LABELS conformance
    FIXTURES_SETUP conformance.sunflow-checks RESOURCE_LOCK povray COST 2)
add_test(NAME conformance.sunflow-highlight
    COMMAND crosscheck report --no-stability --scenes-dir ${CMAKE_CURRENT_SOURCE_DIR}/checks
            --references ${_checks}/references --out ${_checks}/report
            --renderer-command ${SUNFLOW_COMMAND} --timeout 120)
set_tests_properties(conformance.sunflow-highlight PROPERTIES LABELS conformance
    FIXTURES_REQUIRED conformance.sunflow-checks RESOURCE_LOCK povray COST 9
    PASS_REGULAR_EXPRESSION "FAIL phong-inverse-square vs povray: [^\n]*highlight of light 'key'")
