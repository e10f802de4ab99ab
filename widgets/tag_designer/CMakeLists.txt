#The doorplate designer : a self - contained widget(TagDesigner) the main window hosts.Draws with the io
#renderer; prints through Qt PrintSupport(the system dialog, CUPS on Linux).
add_library(
    waymark_tag_designer STATIC plate_picker.cpp plate_preview.cpp tag_designer.cpp template_editor.cpp)
    target_link_libraries(waymark_tag_designer PUBLIC waymark_io waymark_model
                              Qt6::Widgets Qt6::PrintSupport PRIVATE Qt6::Concurrent)
        waymark_defaults(waymark_tag_designer)
