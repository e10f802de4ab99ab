# The 2.1D floor stack (VTK) and the floors-from-pressure user interface.
#   waymark_floor_scene: the VTK scene and headless rendering (no Qt Widgets): used by the command line.
#   waymark_floor_stack: the widgets — the VTK view hosted in a QOpenGLWindow, the pressure plot, the
#                        import dialog.
# VTK's own Qt support module is built for Qt 5: never link it; the bridge is vtk_gl_window.
find_package(VTK 9.1 REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel CommonMath
             CommonTransforms FiltersCore FiltersSources RenderingCore RenderingOpenGL2 RenderingFreeType
             RenderingAnnotation InteractionStyle)
find_package(glm REQUIRED)
find_package(X11 REQUIRED)

set(WAYMARK_VTK_TARGETS
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::CommonMath VTK::CommonTransforms
    VTK::FiltersCore VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType
    VTK::RenderingAnnotation VTK::InteractionStyle)

add_library(waymark_floor_scene STATIC
    floor_stack_scene.cpp
    label_declutter.cpp
    map_texture.cpp
    stack_image.cpp
    stack_layout.cpp
    stack_quantity_layer.cpp
)
target_link_libraries(waymark_floor_scene PUBLIC waymark_io waymark_model Qt6::Gui glm::glm ${WAYMARK_VTK_TARGETS}
                                          PRIVATE X11::X11)
waymark_defaults(waymark_floor_scene)
vtk_module_autoinit(TARGETS waymark_floor_scene
                    MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)

add_library(waymark_floor_stack STATIC
    floor_import_dialog.cpp
    floor_stack_view.cpp
    pressure_plot.cpp
    vtk_gl_widget.cpp
    vtk_gl_window.cpp
)
target_link_libraries(waymark_floor_stack PUBLIC waymark_floor_scene Qt6::Widgets Qt6::OpenGLWidgets Qt6::Charts)
waymark_defaults(waymark_floor_stack)
vtk_module_autoinit(TARGETS waymark_floor_stack
                    MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
