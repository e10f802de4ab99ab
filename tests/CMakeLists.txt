find_package(GTest REQUIRED)
include(GoogleTest)

set(WAYMARK_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# waymark_test(<name> SOURCES ... LIBS ...): one GoogleTest executable, each test registered with ctest.
function(waymark_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} waymark_test_support GTest::gtest GTest::gmock)
    waymark_defaults(${name})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

# A main() that creates a QGuiApplication on the offscreen platform (fonts and painting, no display).
add_library(waymark_test_support STATIC support/gui_test_main.cpp support/test_files.cpp)
target_include_directories(waymark_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(waymark_test_support PUBLIC Qt6::Core Qt6::Gui Qt6::Test GTest::gtest)
target_compile_definitions(waymark_test_support PUBLIC WAYMARK_TEST_DATA_DIR="${WAYMARK_TEST_DATA_DIR}"
                                                       WAYMARK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
waymark_defaults(waymark_test_support)

# waymark_widget_test(<name> SOURCES ... LIBS ...): like waymark_test, with a QApplication main.
add_library(waymark_widget_test_support STATIC support/widget_test_main.cpp support/test_files.cpp)
target_include_directories(waymark_widget_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(waymark_widget_test_support PUBLIC Qt6::Widgets Qt6::Test GTest::gtest)
target_compile_definitions(waymark_widget_test_support PUBLIC WAYMARK_TEST_DATA_DIR="${WAYMARK_TEST_DATA_DIR}"
                                                              WAYMARK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
waymark_defaults(waymark_widget_test_support)
function(waymark_widget_test name)
    cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES})
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} waymark_widget_test_support GTest::gtest GTest::gmock)
    waymark_defaults(${name})
    # Under -DWAYMARK_SANITIZE=ON: the display's D-Bus connection leaks inside libdbus, not in our code.
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT
                         "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/support/lsan.supp")
endfunction()

waymark_test(waymark_model_tests
    SOURCES model/geometry_test.cpp model/occupancy_grid_test.cpp model/document_test.cpp
            model/object_property_test.cpp model/project_validator_test.cpp
    LIBS waymark_model)

waymark_test(waymark_io_tests
    SOURCES io/pgm_image_test.cpp io/ros_map_test.cpp io/ros_map_yaml_test.cpp io/real_maps_test.cpp
            io/project_file_test.cpp io/map_image_renderer_test.cpp
    LIBS waymark_io opencv_core opencv_imgcodecs)

waymark_test(waymark_topology_tests
    SOURCES topology/grid_planner_test.cpp topology/edge_cost_schedule_test.cpp topology/router_test.cpp
            topology/topology_builder_test.cpp topology/map_alignment_test.cpp topology/demo_topology_test.cpp
    LIBS waymark_demo waymark_io)

waymark_widget_test(waymark_route_panel_tests
    SOURCES widgets/route_panel_test.cpp
    LIBS waymark_route_panel waymark_io)

waymark_test(waymark_cli_tests
    SOURCES cli/cli_test.cpp cli/demo_hospital_test.cpp cli/topology_cli_test.cpp
    LIBS waymark_demo waymark_io)
add_dependencies(waymark_cli_tests waymark)
target_compile_definitions(waymark_cli_tests PRIVATE WAYMARK_CLI="$<TARGET_FILE:waymark>")

# map-info checked against an independent reading of the maps (pure Python, no shared code).
add_test(NAME map_info_independent_counts
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_map_info.py $<TARGET_FILE:waymark>
                 ${WAYMARK_TEST_DATA_DIR}/maps/nav2 ${PROJECT_SOURCE_DIR}/resources/demo/maps)
