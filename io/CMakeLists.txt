# File formats and rendering to images. No Qt Widgets: QtGui for QImage/QPainter only, so the command
# line runs on a machine without a display.
add_library(waymark_io STATIC
    grid_image.cpp
    json_fields.cpp
    map_image_renderer.cpp
    pgm_image.cpp
    project_file.cpp
    project_summary.cpp
    ros_map.cpp
    ros_map_yaml.cpp
    route_image.cpp
    route_json.cpp
    schedule_json.cpp
    topology_export.cpp
)
target_link_libraries(waymark_io PUBLIC waymark_model Qt6::Core Qt6::Gui PRIVATE yaml-cpp)
waymark_defaults(waymark_io)
