cmake_minimum_required(VERSION 3.25)
# C is required: VTK's MPI module needs MPI::MPI_C.
project(Waymark VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_AUTOMOC ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(WAYMARK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(WAYMARK_BUILD_TESTS "Build the test suite" ON)
option(WAYMARK_BUILD_BENCHMARKS "Build the benchmarks" ON)

option(WAYMARK_FUZZ "Build the fuzz targets as libFuzzer programs (clang; build target waymark_fuzz_targets)" OFF)

if(WAYMARK_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
        message(FATAL_ERROR "WAYMARK_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
    endif()
    # Everything instrumented for coverage and checked by ASan and UBSan; -fsanitize=fuzzer (libFuzzer's
    # main) only on the fuzz programs.
    add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                        -fno-omit-frame-pointer)
    add_link_options(-fsanitize=address,undefined)
elseif(WAYMARK_SANITIZE)
    # -fno-sanitize-recover: an undefined behaviour aborts the test instead of printing and passing.
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets OpenGLWidgets PrintSupport Svg WebSockets Network
             Concurrent Charts Test)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(Mosquitto REQUIRED IMPORTED_TARGET libmosquitto)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# Only the modules we use: plain ${OpenCV_LIBS} pulls OpenCV's GUI module, which loads Qt 5 into the process.
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc imgcodecs calib3d aruco)
# Doorplate codes: libdmtx and libqrencode encode, zxing-cpp decodes.
find_package(PkgConfig REQUIRED)
pkg_check_modules(libdmtx REQUIRED IMPORTED_TARGET libdmtx)
pkg_check_modules(libqrencode REQUIRED IMPORTED_TARGET libqrencode)
find_package(ZXing 1.4 REQUIRED)

# Warnings for our own targets only; imported targets stay system headers.
function(waymark_defaults target)
    target_compile_options(${target} PRIVATE -Wall -Wextra)
    target_compile_definitions(${target} PRIVATE QT_NO_KEYWORDS
                                                 WAYMARK_VERSION="${PROJECT_VERSION}")
endfunction()

add_subdirectory(model)
add_subdirectory(io)
add_subdirectory(widgets/map_editor)
add_subdirectory(widgets/tag_designer)
add_subdirectory(sim)
add_subdirectory(widgets/floor_stack)
add_subdirectory(app)
add_subdirectory(resources)

if(WAYMARK_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(WAYMARK_BUILD_BENCHMARKS)
    add_subdirectory(bench)
endif()
