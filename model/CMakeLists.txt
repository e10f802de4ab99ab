# Domain objects, the document and its undo commands, algorithms. No Qt Widgets: Qt6::Gui only for
# QUndoStack (which Qt 6 keeps in QtGui).
add_library(waymark_model STATIC
    annotation_plan.cpp
    elevator_plan.cpp
    code_fusion.cpp
    code_localization.cpp
    code_sighting.cpp
    connector.cpp
    document.cpp
    fleet_model.cpp
    doorplate_payload.cpp
    doorplate_template.cpp
    floor_import.cpp
    floor_order.cpp
    field_rules.cpp
    floor_segmentation.cpp
    huge_pages.cpp
    pressure_changepoints.cpp
    pressure_map.cpp
    edge_cost_schedule.cpp
    geometry.cpp
    free_regions.cpp
    grid_planner.cpp
    live_topology.cpp
    map_alignment.cpp
    object_property.cpp
    occupancy_grid.cpp
    poi.cpp
    pressure_drift.cpp
    project.cpp
    project_search.cpp
    project_validator.cpp
    result.cpp
    scan_range.cpp
    vcard.cpp
    commands/doorplate_template_commands.cpp
    vertical_localization.cpp
    router.cpp
    topology.cpp
    topology_builder.cpp
    trajectory.cpp
    traversability_mask.cpp
    commands/object_commands.cpp
    commands/set_placement_command.cpp
    commands/set_pressure_reference_command.cpp
    commands/set_property_command.cpp
    commands/set_schedule_command.cpp
)
target_include_directories(waymark_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(waymark_model PUBLIC Qt6::Core Qt6::Gui Eigen3::Eigen)
waymark_defaults(waymark_model)
