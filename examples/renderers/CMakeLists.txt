# Real renderers under test, one folder each (docs/testing-your-renderer.md).
add_subdirectory(threejs)
