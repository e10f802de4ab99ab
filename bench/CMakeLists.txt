# Benchmarks (Google Benchmark): figures for the closing notes, never pass/fail.
find_package(benchmark REQUIRED)

add_executable(waymark_map_load_bench map_load_bench.cpp peak_memory.cpp)
target_link_libraries(waymark_map_load_bench PRIVATE waymark_io benchmark::benchmark opencv_core opencv_imgcodecs)
target_compile_definitions(waymark_map_load_bench PRIVATE WAYMARK_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
waymark_defaults(waymark_map_load_bench)

add_executable(waymark_editor_bench editor_bench.cpp)
target_link_libraries(waymark_editor_bench PRIVATE waymark_gui benchmark::benchmark Qt6::Test)
target_compile_definitions(waymark_editor_bench PRIVATE WAYMARK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
waymark_defaults(waymark_editor_bench)
add_executable(waymark_doorplate_bench doorplate_bench.cpp)
target_link_libraries(waymark_doorplate_bench PRIVATE waymark_io benchmark::benchmark)
waymark_defaults(waymark_doorplate_bench)
# Issue #6: a week of 10 Hz pressure samples parsed and segmented; the floor stack's frame times.
add_executable(waymark_floor_segmentation_bench floor_segmentation_bench.cpp)
target_link_libraries(waymark_floor_segmentation_bench PRIVATE waymark_sim waymark_io benchmark::benchmark)
waymark_defaults(waymark_floor_segmentation_bench)

# Issue #12: the pressure map of a 4000² map from a one-hour 10 Hz log.
add_executable(waymark_pressure_map_bench pressure_map_bench.cpp)
target_link_libraries(waymark_pressure_map_bench PRIVATE waymark_io benchmark::benchmark)
waymark_defaults(waymark_pressure_map_bench)

add_executable(waymark_floor_stack_bench floor_stack_bench.cpp)
target_link_libraries(waymark_floor_stack_bench PRIVATE waymark_floor_stack Qt6::Test benchmark::benchmark)
waymark_defaults(waymark_floor_stack_bench)
add_executable(waymark_route_bench route_bench.cpp)
target_link_libraries(waymark_route_bench PRIVATE waymark_model benchmark::benchmark)
waymark_defaults(waymark_route_bench)

# Compared in the same run with boost::astar_search (Debian libboost-graph-dev, header-only).
find_package(Boost 1.74 REQUIRED)
add_executable(waymark_grid_astar_bench grid_astar_bench.cpp)
target_link_libraries(waymark_grid_astar_bench PRIVATE waymark_model benchmark::benchmark Boost::headers)
waymark_defaults(waymark_grid_astar_bench)

add_executable(waymark_topology_update_bench topology_update_bench.cpp)
target_link_libraries(waymark_topology_update_bench PRIVATE waymark_io benchmark::benchmark)
target_compile_definitions(waymark_topology_update_bench PRIVATE WAYMARK_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
waymark_defaults(waymark_topology_update_bench)

# Issue #7: 1000 simulated robots through a real Mosquitto broker into the fleet model, next to
# mosquitto_sub (the broker helper comes from the test support library).
if(TARGET waymark_test_support)
    add_executable(waymark_live_link_bench live_link_bench.cpp)
    target_link_libraries(waymark_live_link_bench PRIVATE waymark_fleet_sim waymark_test_support benchmark::benchmark)
    waymark_defaults(waymark_live_link_bench)
endif()

# Issue #11: codes and their poses in exploration frames, beside zxing-cpp as ZXingReader calls it, and a
# whole run annotated (frames from waymark-explore-sim; scripts/bench-exploration).
add_executable(waymark_exploration_bench exploration_bench.cpp)
target_link_libraries(waymark_exploration_bench PRIVATE waymark_io benchmark::benchmark ZXing::ZXing opencv_core
                                                        opencv_imgcodecs)
target_compile_definitions(waymark_exploration_bench PRIVATE ZX_USE_UTF8)
waymark_defaults(waymark_exploration_bench)

# Issue 11: the exploration-run simulator per frame (rendering, sensor effects, JPEG apart).
add_executable(waymark_explore_sim_bench explore_sim_bench.cpp)
target_link_libraries(waymark_explore_sim_bench PRIVATE waymark_explore_sim benchmark::benchmark opencv_imgcodecs)
target_compile_definitions(waymark_explore_sim_bench PRIVATE WAYMARK_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
waymark_defaults(waymark_explore_sim_bench)
