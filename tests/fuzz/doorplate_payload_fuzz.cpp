// A doorplate's code payload as read off a plate (model/doorplate_payload: a vCard with X-WAYMARK fields).
#include "fuzz_input.h"

#include "model/doorplate_payload.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto payload =
        waymark::parseDoorplatePayload(QString::fromUtf8(waymark::fuzz::bytesOf(data, size)));
    if (payload)
        (void)waymark::doorplatePayloadText(payload.value());
    return 0;
}
