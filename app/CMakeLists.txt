# The waymark executable: the command line (cli/) and, with a display, the editor window (gui/).
add_library(waymark_cli STATIC
    cli/annotate_command.cpp
    cli/cli.cpp
    cli/cli_support.cpp
    cli/decode_command.cpp
    cli/doorplates_command.cpp
    cli/export_command.cpp
    cli/floors_command.cpp
    cli/localize_command.cpp
    cli/pressure_map_command.cpp
    cli/map_info_command.cpp
    cli/monitor_command.cpp
    cli/markers_command.cpp
    cli/plate_report.cpp
    cli/tag_command.cpp
    cli/private_x_server.cpp
    cli/render_stack_command.cpp
    cli/validate_command.cpp
    cli/align_command.cpp
    cli/route_command.cpp
    cli/topology_command.cpp
    cli/topology_options.cpp
)
target_link_libraries(waymark_cli PUBLIC waymark_floor_scene waymark_io waymark_model Qt6::Core Qt6::Gui
                      PRIVATE opencv_core)
waymark_defaults(waymark_cli)

add_library(waymark_gui STATIC
    gui/annotate_run_dialog.cpp
    gui/annotations_dock.cpp
    gui/annotations_model.cpp
    gui/autosaver.cpp
    gui/connections_dock.cpp
    gui/dialog_title_width.cpp
    gui/fleet_dock.cpp
    gui/fleet_table_model.cpp
    gui/find_dialog.cpp
    gui/live_session.cpp
    gui/simulated_fleet.cpp
    gui/gui_main.cpp
    gui/main_window.cpp
    gui/main_window_live.cpp
    gui/main_window_project_tools.cpp
    gui/maps_floors_dock.cpp
    gui/pose_editor.cpp
    gui/project_session.cpp
    gui/properties_dock.cpp
    gui/recent_files.cpp
    gui/schedule_editor.cpp
    gui/topology_views.cpp
    gui/undo_shortcuts.cpp
    gui/user_prompts.cpp
)
target_link_libraries(waymark_gui PUBLIC waymark_map_editor waymark_floor_stack waymark_tag_designer waymark_io waymark_model
                                         Qt6::Widgets)
waymark_defaults(waymark_gui)

add_executable(waymark main.cpp)
target_link_libraries(waymark PRIVATE waymark_cli waymark_gui)
waymark_defaults(waymark)
