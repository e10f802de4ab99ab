// A project's doorplate templates (io/doorplate_template_json) on their own: a JSON object with
// "doorplate_templates"; what is accepted is written out again.
#include "fuzz_input.h"

#include "io/doorplate_template_json.h"
#include "io/json_fields.h"

#include <QJsonDocument>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace waymark;
    const QJsonDocument doc = QJsonDocument::fromJson(fuzz::bytesOf(data, size));
    if (!doc.isObject())
        return 0;
    QString error;
    JsonFields root(doc.object(), QString(), &error);
    std::vector<DoorplateTemplate> templates;
    readDoorplateTemplates(root, templates);
    if (error.isEmpty())
        (void)doorplateTemplatesToJson(templates);
    return 0;
}
