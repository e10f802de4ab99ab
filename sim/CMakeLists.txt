# Simulators that produce data no licence lets us ship, or fleets nobody has at hand: barometric pressure
# logs of a robot riding between floors (waymark-pressure-sim), and a fleet of robots speaking VDA 5050
# over MQTT or the embedded socket link (waymark-sim).
add_library(waymark_sim STATIC pressure_simulator.cpp route_run.cpp segmentation_matrix.cpp)
target_link_libraries(waymark_sim PUBLIC waymark_model)
waymark_defaults(waymark_sim)

add_executable(waymark-pressure-sim pressure_sim_main.cpp)
target_link_libraries(waymark-pressure-sim PRIVATE waymark_sim waymark_io)
waymark_defaults(waymark-pressure-sim)

add_library(waymark_fleet_sim STATIC
    fleet_simulator.cpp
    sim_plan.cpp
    sim_robot.cpp
    sim_runner.cpp
    sim_transport.cpp
    sim_world.cpp
    vda5050_writer.cpp
)
target_link_libraries(waymark_fleet_sim PUBLIC waymark_io waymark_model Qt6::Core Qt6::WebSockets)
waymark_defaults(waymark_fleet_sim)

add_executable(waymark-sim fleet_sim_main.cpp)
target_link_libraries(waymark-sim PRIVATE waymark_fleet_sim)
waymark_defaults(waymark-sim)

# Simulated exploration runs (issue 11): a robot guided through one map of a project, rendering camera
# frames of its doorplates and ceiling markers (exact geometry, sensor effects), its path, calibration,
# mounting and the ground truth; and photo-like pictures of Data Matrix codes for decoder tests.
add_library(waymark_explore_sim STATIC
    explore/exploration_run.cpp
    explore/photo_sim.cpp
    explore/run_writer.cpp
    explore/sim_camera.cpp
    explore/sim_renderer.cpp
    explore/sim_route.cpp
    explore/sim_scene.cpp
    explore/sim_sensor.cpp
    explore/wall_caster.cpp
)
target_link_libraries(waymark_explore_sim PUBLIC waymark_io waymark_model Qt6::Gui opencv_core opencv_imgproc
                      PRIVATE opencv_imgcodecs)
waymark_defaults(waymark_explore_sim)

add_executable(waymark-explore-sim exploration_sim_main.cpp)
target_link_libraries(waymark-explore-sim PRIVATE waymark_explore_sim)
waymark_defaults(waymark-explore-sim)
