# The map editor's widgets. The route panel: start, goal, departure time, the legs of the route.
add_library(waymark_route_panel STATIC
    route_panel.cpp
)
target_link_libraries(waymark_route_panel PUBLIC waymark_model Qt6::Widgets)
waymark_defaults(waymark_route_panel)
