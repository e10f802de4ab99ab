find_package(GTest REQUIRED)
include(GoogleTest)

set(WAYMARK_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# waymark_test(<name> SOURCES ... LIBS ... [WIDGETS] [OPENGL] [MAIN main.cpp]): one GoogleTest executable,
# each test registered with ctest. The default main is a QGuiApplication on the offscreen platform;
# WIDGETS tests get a real QApplication (they need the X server ctest runs under); MAIN brings its own.
# OPENGL tests render with Mesa's software driver, whose allocations LeakSanitizer reports from a module
# unloaded by then, which no suppression can name: under -DWAYMARK_SANITIZE=ON they run without leak
# checking (memory errors are still caught).
function(waymark_test name)
    cmake_parse_arguments(ARG "WIDGETS;OPENGL" "MAIN" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${ARG_SOURCES} ${ARG_MAIN})
    if(ARG_MAIN)
    elseif(ARG_WIDGETS)
        target_link_libraries(${name} PRIVATE waymark_test_main_widgets Qt6::Widgets)
    else()
        target_link_libraries(${name} PRIVATE waymark_test_main_offscreen)
    endif()
    target_link_libraries(${name} PRIVATE ${ARG_LIBS} waymark_test_support GTest::gtest GTest::gmock)
    waymark_defaults(${name})
    # Discovered when ctest runs (under Xvfb), not at build time: widget tests need a display to list.
    # Under -DWAYMARK_SANITIZE=ON the display's D-Bus connection leaks inside libdbus, not in our code.
    if(ARG_OPENGL)
        set(environment "ASAN_OPTIONS=detect_leaks=0")
    else()
        set(environment "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/support/lsan.supp")
    endif()
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT
                         "${environment}")
endfunction()

# Test mains: a QGuiApplication on the offscreen platform (fonts and painting, no display), or a
# QApplication for widget tests.
add_library(waymark_test_main_offscreen OBJECT support/gui_test_main.cpp)
target_link_libraries(waymark_test_main_offscreen PRIVATE Qt6::Gui GTest::gtest)
add_library(waymark_test_main_widgets OBJECT support/widget_test_main.cpp)
target_link_libraries(waymark_test_main_widgets PRIVATE waymark_floor_stack Qt6::Widgets GTest::gtest)

add_library(waymark_test_support STATIC support/test_files.cpp support/mosquitto_broker.cpp)
target_include_directories(waymark_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(waymark_test_support PUBLIC Qt6::Core Qt6::Gui Qt6::Network Qt6::Test GTest::gtest)
target_compile_definitions(waymark_test_support PUBLIC WAYMARK_TEST_DATA_DIR="${WAYMARK_TEST_DATA_DIR}"
                                                       WAYMARK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
waymark_defaults(waymark_test_support)


waymark_test(waymark_model_tests
    SOURCES model/geometry_test.cpp model/occupancy_grid_test.cpp model/document_test.cpp
            model/object_property_test.cpp model/project_validator_test.cpp
            model/vcard_test.cpp model/doorplate_payload_test.cpp model/doorplate_template_test.cpp
            model/field_rules_test.cpp model/project_search_test.cpp
            model/schedule_edit_test.cpp model/floor_order_test.cpp
    LIBS waymark_model)

waymark_test(waymark_io_tests
    SOURCES io/pgm_image_test.cpp io/ros_map_test.cpp io/nav2_semantics_test.cpp io/ros_map_yaml_test.cpp
            io/real_maps_test.cpp
            io/project_file_test.cpp io/map_image_renderer_test.cpp io/device_files_test.cpp
            io/yaml_document_test.cpp
    LIBS waymark_io opencv_core opencv_imgcodecs)

waymark_test(waymark_live_tests
    SOURCES live/vda5050_codec_test.cpp live/fleet_model_test.cpp live/link_server_test.cpp live/mqtt_test.cpp
            live/json_schema_suite_test.cpp live/link_hardening_test.cpp
    LIBS waymark_io Qt6::WebSockets)

waymark_test(waymark_topology_tests
    SOURCES topology/grid_planner_test.cpp topology/edge_cost_schedule_test.cpp topology/router_test.cpp
            topology/topology_builder_test.cpp topology/map_alignment_test.cpp topology/demo_topology_test.cpp
    LIBS waymark_demo waymark_io)

waymark_test(waymark_route_panel_tests WIDGETS
    SOURCES widgets/route_panel_test.cpp
    LIBS waymark_map_editor waymark_io)

waymark_test(waymark_map_view_tests WIDGETS
    SOURCES widgets/map_labels_test.cpp widgets/scale_bar_test.cpp
    LIBS waymark_map_editor waymark_io)

waymark_test(waymark_quantity_layer_tests WIDGETS
    SOURCES widgets/quantity_layer_test.cpp widgets/pressure_layer_dialog_test.cpp
    LIBS waymark_map_editor waymark_sim waymark_io)

waymark_test(waymark_cli_tests
    SOURCES cli/cli_test.cpp cli/demo_hospital_test.cpp cli/topology_cli_test.cpp
    LIBS waymark_demo waymark_io)
add_dependencies(waymark_cli_tests waymark)
target_compile_definitions(waymark_cli_tests PRIVATE WAYMARK_CLI="$<TARGET_FILE:waymark>")

waymark_test(waymark_gui_tests WIDGETS
    SOURCES gui/main_window_test.cpp gui/editing_test.cpp gui/large_map_test.cpp gui/live_gui_test.cpp
            gui/simulated_fleet_test.cpp gui/editor_faults_test.cpp gui/find_and_schedules_test.cpp
            gui/annotate_run_dialog_test.cpp gui/editor_finish_test.cpp gui/gui_test_helpers.cpp
    LIBS waymark_gui)
add_dependencies(waymark_gui_tests waymark-sim waymark-explore-sim)
target_compile_definitions(waymark_gui_tests PRIVATE WAYMARK_SIM_PROGRAM="$<TARGET_FILE:waymark-sim>"
                                                     WAYMARK_EXPLORE_SIM="$<TARGET_FILE:waymark-explore-sim>")

# map-info checked against an independent reading of the maps (pure Python, no shared code).
add_test(NAME map_info_independent_counts
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_map_info.py $<TARGET_FILE:waymark>
                 ${WAYMARK_TEST_DATA_DIR}/maps/nav2 ${PROJECT_SOURCE_DIR}/resources/demo/maps)

# Doorplates (issue 5): payload symbols, layout, renderer outputs, verification, templates in the project.
# The PDF tests rasterise with poppler's pdftoppm and read with the independent ZXingReader and dmtxread.
waymark_test(waymark_doorplate_tests
    SOURCES doorplates/doorplate_test_support.cpp doorplates/code_symbol_test.cpp
            doorplates/doorplate_layout_test.cpp doorplates/doorplate_output_test.cpp
            doorplates/doorplate_verifier_test.cpp doorplates/doorplate_template_json_test.cpp
    LIBS waymark_io Qt6::Svg)

waymark_test(waymark_doorplates_cli_tests
    SOURCES cli/doorplates_cli_test.cpp doorplates/doorplate_test_support.cpp
    LIBS waymark_io)
add_dependencies(waymark_doorplates_cli_tests waymark)
target_compile_definitions(waymark_doorplates_cli_tests PRIVATE WAYMARK_CLI="$<TARGET_FILE:waymark>")

# The doorplate designer's widget tests (a QApplication; ctest runs them under xvfb-run).
waymark_test(waymark_tag_designer_tests
    SOURCES tag_designer/tag_designer_test.cpp doorplates/doorplate_test_support.cpp
    MAIN tag_designer/widget_test_main.cpp
    LIBS waymark_tag_designer Qt6::Widgets)

waymark_test(waymark_floors_tests
    SOURCES floors/pressure_log_test.cpp floors/floor_segmentation_test.cpp floors/vertical_localization_test.cpp
            floors/floor_import_test.cpp floors/segmentation_matrix_test.cpp floors/pressure_map_test.cpp
            floors/elevator_plan_test.cpp
    LIBS waymark_sim waymark_io waymark_model)

# The floor stack widgets and VTK rendering: a QApplication on the real (Xvfb) display with VTK's
# OpenGL format, so ctest runs under xvfb-run.
waymark_test(waymark_floor_stack_tests
    SOURCES floor_stack/stack_layout_test.cpp floor_stack/floor_stack_view_test.cpp
            floor_stack/pressure_plot_test.cpp floor_stack/floor_import_dialog_test.cpp
            floor_stack/stack_image_test.cpp
    OPENGL
    MAIN floor_stack/widget_test_main.cpp
    LIBS waymark_floor_stack waymark_sim waymark_io waymark_model Qt6::Widgets)

waymark_test(waymark_floors_cli_tests OPENGL # render-stack
    SOURCES cli/floors_cli_test.cpp
    LIBS waymark_sim waymark_io)
add_dependencies(waymark_floors_cli_tests waymark waymark-pressure-sim)
target_compile_definitions(waymark_floors_cli_tests PRIVATE WAYMARK_CLI="$<TARGET_FILE:waymark>"
                                                            WAYMARK_PRESSURE_SIM="$<TARGET_FILE:waymark-pressure-sim>")

# The fleet simulator (issue 7): in process on the demo hospital, and waymark-sim end to end through a
# real Mosquitto broker and the embedded socket link into the fleet model.
waymark_test(waymark_fleet_sim_tests
    SOURCES sim/sim_test_support.cpp sim/vda5050_writer_test.cpp sim/fleet_simulator_test.cpp
            sim/sim_schema_test.cpp
    LIBS waymark_fleet_sim)
waymark_test(waymark_fleet_sim_cli_tests
    SOURCES sim/sim_test_support.cpp sim/fleet_sim_cli_test.cpp
    LIBS waymark_fleet_sim)
add_dependencies(waymark_fleet_sim_cli_tests waymark waymark-sim)
target_compile_definitions(waymark_fleet_sim_cli_tests PRIVATE WAYMARK_CLI="$<TARGET_FILE:waymark>"
                                                               WAYMARK_SIM="$<TARGET_FILE:waymark-sim>")

# Only Qt 6 in the process (VTK's and OpenCV's Debian packages pull the older Qt in as dependencies).
foreach(target waymark waymark_floor_stack_tests)
    add_test(NAME only_qt6_in_${target}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_single_qt.sh $<TARGET_FILE:${target}>)
endforeach()

waymark_test(waymark_exploration_tests
    SOURCES exploration/run_files_test.cpp exploration/code_detector_test.cpp exploration/code_pose_test.cpp
            exploration/annotation_plan_test.cpp
    LIBS waymark_io opencv_core opencv_imgproc)

# The exploration-run simulator (issue 11): in process (its camera against OpenCV, its edges against exact
# areas, its codes against zxing-cpp, the ICU run), and waymark-explore-sim end to end, its files read back
# with yaml-cpp, cv::FileStorage and plain parsing.
waymark_test(waymark_explore_sim_tests
    SOURCES sim/exploration_sim_test.cpp
    LIBS waymark_explore_sim opencv_calib3d opencv_imgcodecs ZXing::ZXing)
target_compile_definitions(waymark_explore_sim_tests PRIVATE ZX_USE_UTF8)
waymark_test(waymark_explore_sim_cli_tests
    SOURCES sim/exploration_sim_cli_test.cpp
    LIBS opencv_core opencv_calib3d opencv_imgcodecs yaml-cpp Eigen3::Eigen)
add_dependencies(waymark_explore_sim_cli_tests waymark-explore-sim)
target_compile_definitions(waymark_explore_sim_cli_tests PRIVATE WAYMARK_EXPLORE_SIM="$<TARGET_FILE:waymark-explore-sim>")

# Maps that annotate themselves, end to end: waymark-explore-sim renders a run of the demo's ICU, waymark
# annotate places its codes again, the simulator's ground truth judges; waymark decode against ZXingReader.
waymark_test(waymark_annotate_cli_tests
    SOURCES exploration/annotate_cli_test.cpp
    LIBS Qt6::Core)
add_dependencies(waymark_annotate_cli_tests waymark waymark-explore-sim)
target_compile_definitions(waymark_annotate_cli_tests PRIVATE WAYMARK_CLI="$<TARGET_FILE:waymark>"
                                                              WAYMARK_EXPLORE_SIM="$<TARGET_FILE:waymark-explore-sim>")

# Fuzz targets; in this build their corpus and regression replays (tests/fuzz/CMakeLists.txt).
add_subdirectory(fuzz)
