#pragma once

#include "json_fields.h"

#include "model/doorplate_template.h"

#include <QJsonArray>
#include <QJsonObject>

#include <vector>

namespace waymark {

/// The project file's optional top-level "doorplate_templates": an array of templates, lengths in mm.
/// Every key but "id" and "name" is optional and defaults to the built-in doorplate's value (absent
/// "fields": the built-in doorplate's; an empty list: none):
///   {"id", "name", "width_mm", "height_mm", "margins_mm": [left, top, right, bottom], "header_height_mm",
///    "symbology": "datamatrix"|"qr"|"aruco", "code_width_mm", "code_x_mm", "code_y_mm",
///    "quiet_zone_modules", "datamatrix_size": "square"|"rectangle"|"24x24"..., "qr_error_correction":
///    "L"|"M"|"Q"|"H", "aruco_dictionary": "4x4_50"..., "fields": ["organization", "room", "name", ...],
///    "font_family", "title_pt", "room_pt", "body_pt", "logo_path", "logo_height_mm", "accent_color"}
void readDoorplateTemplates(JsonFields& root, std::vector<DoorplateTemplate>& out);

QJsonObject doorplateTemplateToJson(const DoorplateTemplate& t);
QJsonArray doorplateTemplatesToJson(const std::vector<DoorplateTemplate>& templates);

} // namespace waymark
