# The waymark executable: the command line (cli/) and, with a display, the editor window.
add_library(waymark_cli STATIC
    cli/cli.cpp
    cli/cli_support.cpp
    cli/export_command.cpp
    cli/map_info_command.cpp
    cli/validate_command.cpp
    cli/align_command.cpp
    cli/route_command.cpp
    cli/topology_command.cpp
    cli/topology_options.cpp
)
target_link_libraries(waymark_cli PUBLIC waymark_io waymark_model Qt6::Core Qt6::Gui)
waymark_defaults(waymark_cli)

add_executable(waymark main.cpp)
target_link_libraries(waymark PRIVATE waymark_cli)
waymark_defaults(waymark)
