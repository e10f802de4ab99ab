# The map editor: the view of one local map, its items and the editing tools.
add_library(waymark_map_editor STATIC
    annotation_item.cpp
    grid_layer_item.cpp
    label_placement.cpp
    map_scene.cpp
    exploration_overlay_item.cpp
    map_view.cpp
    pressure_layer_dialog.cpp
    quantity_layer_item.cpp
    route_panel.cpp
    scale_bar.cpp
    robot_layer_item.cpp
    selection_model.cpp
    topology_overlay_item.cpp
    tools/abstract_tool.cpp
    tools/add_poi_tool.cpp
    tools/add_switching_node_tool.cpp
    tools/annotation_editing.cpp
    tools/delete_tool.cpp
    tools/drag_operations.cpp
    tools/move_rotate_tools.cpp
    tools/select_tool.cpp
    tools/tag_id_dialog.cpp
    tools/tool_icons.cpp
    tools/tool_manager.cpp
)
target_link_libraries(waymark_map_editor PUBLIC waymark_io waymark_model Qt6::Widgets)
waymark_defaults(waymark_map_editor)
