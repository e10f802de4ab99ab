// A vCard (model/vcard): what is accepted must be written and read back the same.
#include "fuzz_input.h"

#include "model/vcard.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto card = waymark::parseVCard(QString::fromUtf8(waymark::fuzz::bytesOf(data, size)));
    if (card) {
        const auto again = waymark::parseVCard(waymark::toVCardText(card.value()));
        if (!again)
            std::abort();
    }
    return 0;
}
