# Simulators that produce test data no licence lets us ship: barometric pressure logs of a robot riding
# between floors (waymark-pressure-sim). The fleet simulator will live here too.
add_library(waymark_sim STATIC pressure_simulator.cpp)
target_link_libraries(waymark_sim PUBLIC waymark_model)
waymark_defaults(waymark_sim)

add_executable(waymark-pressure-sim pressure_sim_main.cpp)
target_link_libraries(waymark-pressure-sim PRIVATE waymark_sim waymark_io)
waymark_defaults(waymark-pressure-sim)
