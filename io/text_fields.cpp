#include "text_fields.h"

#include <charconv>
#include <cstring>

namespace waymark {

namespace {

bool isSpace(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

} // namespace

bool TextLine::isBlankOrComment() const {
    for (char c : text) {
        if (isSpace(c))
            continue;
        return c == '#';
    }
    return true;
}

std::vector<TextLine> splitTextLines(const QByteArray& text) {
    std::vector<TextLine> lines;
    const char* p = text.constData();
    const char* end = p + text.size();
    int number = 0;
    while (p < end) {
        const char* eol = static_cast<const char*>(memchr(p, '\n', std::size_t(end - p)));
        const char* stop = eol ? eol : end;
        const char* last = stop;
        if (last > p && last[-1] == '\r')
            --last;
        lines.push_back(TextLine{++number, std::string_view(p, std::size_t(last - p))});
        p = eol ? eol + 1 : end;
    }
    return lines;
}

std::vector<std::string_view> splitFields(std::string_view line) {
    std::vector<std::string_view> fields;
    std::size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && isSpace(line[i]))
            ++i;
        const std::size_t start = i;
        while (i < line.size() && !isSpace(line[i]))
            ++i;
        if (i > start)
            fields.push_back(line.substr(start, i - start));
    }
    return fields;
}

int parseNumbers(std::string_view line, double* values, int max) {
    int count = 0;
    for (std::string_view field : splitFields(line)) {
        double d = 0.0;
        const auto [ptr, ec] = std::from_chars(field.data(), field.data() + field.size(), d);
        if (ec != std::errc() || ptr != field.data() + field.size())
            return -1;
        if (count < max)
            values[count] = d;
        ++count;
    }
    return count;
}

} // namespace waymark
