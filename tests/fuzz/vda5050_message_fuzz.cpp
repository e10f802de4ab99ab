// A VDA 5050 message as a transport hands it over (io/live/message_ingest: size, JSON, schema, topic,
// decode, fleet model). The input's first line is the MQTT topic, the rest the payload. A fresh fleet
// each time, so that one input's robots do not change the next one's path.
#include "fuzz_input.h"

#include "io/live/message_ingest.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace waymark;
    fuzz::ensureApplication();
    const fuzz::SplitInput input = fuzz::splitFirstLine(data, size);
    FleetModel fleet;
    LinkStatus status(QStringLiteral("fuzz"));
    MessageIngest ingest(fleet, status);
    (void)ingest.ingest(QString::fromUtf8(input.head), input.body);
    return 0;
}
