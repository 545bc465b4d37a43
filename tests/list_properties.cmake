# Included by ctest after the test executables' lists (TEST_INCLUDE_FILES, tests/CMakeLists.txt):
# the properties whose value is a list, which gtest_discover_tests(... PROPERTIES ...) cannot pass
# (GoogleTest's module splits every list into separate arguments, so that
# `RESOURCE_LOCK "povray;blender"` would lock POV-Ray only and make "blender" a property name).
foreach(_test IN LISTS kill_tests_TESTS)
    set_tests_properties("${_test}" PROPERTIES RESOURCE_LOCK "povray;blender")
endforeach()
foreach(_test IN LISTS batch_tests_TESTS)
    set_tests_properties("${_test}" PROPERTIES LABELS "povray-drift;blender-drift"
                         RESOURCE_LOCK "povray;blender")
endforeach()
foreach(_test IN LISTS physical_discrimination_tests_TESTS)
    set_tests_properties("${_test}" PROPERTIES LABELS "povray;blender")
endforeach()
