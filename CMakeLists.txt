cmake_minimum_required(VERSION 3.25)
project(crosscheck VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(CROSSCHECK_WERROR "Treat warnings as errors" ON)
option(CROSSCHECK_FUZZ "Build the libFuzzer targets (clang)" OFF)
option(CROSSCHECK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CROSSCHECK_LANE_CLONES
       "Compile the packet lanes' loops for x86-64-v3 as well, picked at load (engine/lanes.h)" ON)

add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
# Every a·b + c rounds twice, as written, on every processor: the vector clones of the packet
# loops (engine/lanes.h) may use x86-64-v3, whose fused multiply-add would otherwise be
# contracted in and change the last bit of a pixel from one machine to the next. No math
# function sets errno, so the loops' square roots compile to vector instructions.
add_compile_options(-ffp-contract=off -fno-math-errno)
if(NOT CROSSCHECK_LANE_CLONES)
    add_compile_definitions(CROSSCHECK_NO_LANE_CLONES)
endif()
# GCC 12 reports false -Wrestrict positives inside std::string (GCC bug 105329).
add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)
if(CROSSCHECK_WERROR)
    add_compile_options(-Werror)
endif()
if(CROSSCHECK_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
    add_link_options(-fsanitize=address,undefined)
    # GCC's -Wmaybe-uninitialized is unreliable under the sanitizers (false positives inside
    # std::regex and std::function in GCC 12).
    add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()

# Optimisation levels: the engine, where a frame's time goes, at -O3 and as one translation
# unit (engine/CMakeLists.txt); the rest of the program at -O2, and the tests' own code at -O1
# (tests/CMakeLists.txt): most of a build is GCC's optimisation of code that runs once.
if(NOT CMAKE_CONFIGURATION_TYPES AND CMAKE_BUILD_TYPE STREQUAL "Release")
    set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
endif()

# Every target compiles as one translation unit (CMake's unity build, one batch of all its
# files): the compiler parses CLI11's, nlohmann/json's, GoogleTest's and the standard library's
# headers once per target, and generates once the code of their templates and inline functions
# that the files share, which is most of a small file's compile time (docs/performance.md §7).
# Names a file keeps to itself must therefore differ between the files of a target; the compiler
# says so when they do not. -DCMAKE_UNITY_BUILD=OFF compiles file by file.
if(NOT DEFINED CMAKE_UNITY_BUILD)
    set(CMAKE_UNITY_BUILD ON)
endif()
if(NOT DEFINED CMAKE_UNITY_BUILD_BATCH_SIZE)
    set(CMAKE_UNITY_BUILD_BATCH_SIZE 0)
endif()

find_package(embree 3 REQUIRED)
find_package(TBB REQUIRED)
find_package(OpenImageIO REQUIRED)
# Debian 12's OpenImageIO config lists /usr/include/opencv4 as an include directory although
# OpenCV is not a dependency of the -dev package; drop the non-existent path.
get_target_property(_oiio_includes OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
list(FILTER _oiio_includes EXCLUDE REGEX "opencv")
set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_oiio_includes}")
find_package(OpenEXR 3 REQUIRED)
find_package(PNG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(GTest REQUIRED)

# The version stamped into every image and reference provenance.
add_compile_definitions(CROSSCHECK_VERSION="${PROJECT_VERSION}")

add_subdirectory(core)
add_subdirectory(scene)
add_subdirectory(image)
add_subdirectory(engine)
add_subdirectory(exporters)
add_subdirectory(harness)
add_subdirectory(app)
add_subdirectory(bench)

enable_testing()
add_subdirectory(tests)
add_subdirectory(examples/renderers)
