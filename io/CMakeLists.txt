# File formats and rendering to images. No Qt Widgets: QtGui for QImage/QPainter only, so the command
# line runs on a machine without a display.
add_library(waymark_io STATIC
    aruco_marker.cpp
    code_reader.cpp
    code_symbol.cpp
    doorplate_layout.cpp
    doorplate_renderer.cpp
    doorplate_sheet.cpp
    doorplate_template_json.cpp
    doorplate_verifier.cpp
    grid_image.cpp
    json_fields.cpp
    map_image_renderer.cpp
    pgm_image.cpp
    plate_logo.cpp
    project_file.cpp
    project_summary.cpp
    ros_map.cpp
    ros_map_yaml.cpp
)
# Codes: libdmtx and libqrencode encode, zxing-cpp (and libdmtx) decode, OpenCV's aruco draws and finds
# ceiling markers (only core, imgproc and aruco: highgui would load Qt5). Qt6::Svg for SVG output and
# logos, Qt6::Concurrent to verify plates on all cores.
target_link_libraries(waymark_io PUBLIC waymark_model Qt6::Core Qt6::Gui
                      PRIVATE yaml-cpp Qt6::Svg Qt6::Concurrent PkgConfig::libdmtx PkgConfig::libqrencode
                              ZXing::ZXing opencv_core opencv_imgproc opencv_aruco)
target_compile_definitions(waymark_io PRIVATE ZX_USE_UTF8)
waymark_defaults(waymark_io)
