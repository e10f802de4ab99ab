// A PGM image (P2/P5, 8/16-bit; io/pgm_image) read through a file.
#include "fuzz_input.h"

#include "io/pgm_image.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    (void)waymark::readPgmImage(waymark::fuzz::writeInput(QStringLiteral("image.pgm"), data, size));
    return 0;
}
