# Float RGB images and their files: EXR through OpenEXR, PNG through libpng.
add_library(crosscheck_image image.cpp image_io.cpp image_limits.cpp)
target_link_libraries(crosscheck_image
    PUBLIC crosscheck_core
    PRIVATE OpenEXR::OpenEXR OpenEXR::OpenEXRCore PNG::PNG)
# image_io.cpp uses only OpenImageIO's inline pixel conversions (headers, no library).
target_include_directories(crosscheck_image PRIVATE
    $<TARGET_PROPERTY:OpenImageIO::OpenImageIO,INTERFACE_INCLUDE_DIRECTORIES>)
