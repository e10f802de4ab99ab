# Benchmarks (Google Benchmark): figures for the closing notes, never pass/fail.
find_package(benchmark REQUIRED)

add_executable(waymark_map_load_bench map_load_bench.cpp peak_memory.cpp)
target_link_libraries(waymark_map_load_bench PRIVATE waymark_io benchmark::benchmark opencv_core opencv_imgcodecs)
target_compile_definitions(waymark_map_load_bench PRIVATE WAYMARK_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
waymark_defaults(waymark_map_load_bench)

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
