# resources/demo/ is the bundled demo hospital; demo_generator/ is the program that writes it
# (run `waymark-demo-gen resources/demo` to refresh it; a test checks the committed files match).
add_library(waymark_demo STATIC
    demo_generator/bispebjerg_plan.cpp
    demo_generator/demo_hospital.cpp
    demo_generator/floor_plan.cpp
)
target_link_libraries(waymark_demo PUBLIC waymark_io waymark_model)
waymark_defaults(waymark_demo)

add_executable(waymark-demo-gen demo_generator/main.cpp)
target_link_libraries(waymark-demo-gen PRIVATE waymark_demo)
waymark_defaults(waymark-demo-gen)
