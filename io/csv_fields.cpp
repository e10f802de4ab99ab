#include "csv_fields.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace waymark::csv {

namespace {

int digits(std::string_view s, std::size_t at, std::size_t count, bool& ok) {
    int v = 0;
    if (at + count > s.size()) {
        ok = false;
        return 0;
    }
    for (std::size_t i = at; i < at + count; ++i) {
        if (s[i] < '0' || s[i] > '9') {
            ok = false;
            return 0;
        }
        v = v * 10 + (s[i] - '0');
    }
    return v;
}

/// Days since 1970-01-01 of a civil date (H. Hinnant's algorithm).
long long daysFromCivil(int y, int m, int d) {
    y -= m <= 2;
    const long long era = (y >= 0 ? y : y - 399) / 400;
    const unsigned yoe = unsigned(y - era * 400);
    const unsigned doy = unsigned((153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1);
    const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + (long long)doe - 719468;
}

constexpr std::uint64_t kOnes = 0x0101010101010101ULL;
constexpr std::uint64_t kHighBits = 0x8080808080808080ULL;

/// The high bit of each byte of `word` that equals `c` (exact up to the lowest one: a borrow can mark
/// bytes above a match, never below it).
inline std::uint64_t bytesEqual(std::uint64_t word, char c) {
    const std::uint64_t x = word ^ (kOnes * static_cast<unsigned char>(c));
    return (x - kOnes) & ~x & kHighBits;
}

/// The first delimiter, newline or quote at or after `p` (`end` when none): eight bytes at a time.
const char* nextSpecial(const char* p, const char* end, char delimiter) {
    while (end - p >= 8) {
        std::uint64_t word;
        std::memcpy(&word, p, 8);
        if constexpr (std::endian::native == std::endian::big)
            word = __builtin_bswap64(word); // so that the lowest bit is the first byte
        const std::uint64_t hits =
            bytesEqual(word, delimiter) | bytesEqual(word, '\n') | bytesEqual(word, '"');
        if (hits)
            return p + std::countr_zero(hits) / 8;
        p += 8;
    }
    while (p < end && *p != delimiter && *p != '\n' && *p != '"')
        ++p;
    return p;
}

} // namespace

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"')
        s = s.substr(1, s.size() - 2);
    return s;
}

void splitLine(std::string_view line, char delimiter, std::vector<std::string_view>& fields) {
    fields.clear();
    std::size_t start = 0;
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (c == '"')
            quoted = !quoted;
        else if (c == delimiter && !quoted) {
            fields.push_back(trim(line.substr(start, i - start)));
            start = i + 1;
        }
    }
    fields.push_back(trim(line.substr(start)));
}

std::size_t splitNextLine(std::string_view text, std::size_t pos, char delimiter,
                          std::vector<std::string_view>& fields, std::string_view& line) {
    fields.clear();
    const char* const begin = text.data() + pos;
    const char* const end = text.data() + text.size();
    const char* start = begin;
    const char* p = begin;
    bool quoted = false;
    for (;;) {
        p = nextSpecial(p, end, delimiter);
        if (p == end)
            break;
        const char c = *p;
        if (c == '\n')
            break;
        if (c == '"') {
            quoted = !quoted;
        } else if (!quoted) {
            fields.push_back(trim(std::string_view(start, std::size_t(p - start))));
            start = p + 1;
        }
        ++p;
    }
    fields.push_back(trim(std::string_view(start, std::size_t(p - start))));
    line = std::string_view(begin, std::size_t(p - begin));
    return p < end ? std::size_t(p - text.data()) + 1 : text.size();
}

NumberParse parseNumber(std::string_view s, bool decimalComma, double& out) {
    if (s.empty())
        return NumberParse::Missing;
    char buffer[64];
    if (decimalComma) {
        if (s.size() >= sizeof buffer)
            return NumberParse::Invalid;
        std::copy(s.begin(), s.end(), buffer);
        std::replace(buffer, buffer + s.size(), ',', '.');
        s = std::string_view(buffer, s.size());
    }
    if (s.front() == '+')
        s.remove_prefix(1);
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    if (ec != std::errc() || end != s.data() + s.size())
        return NumberParse::Invalid;
    return std::isfinite(out) ? NumberParse::Ok : NumberParse::Missing; // "nan", "inf": no reading
}

std::optional<double> parseIso8601(std::string_view s) {
    bool ok = true;
    const int year = digits(s, 0, 4, ok);
    if (!ok || s.size() < 16 || s[4] != '-' || s[7] != '-' || (s[10] != 'T' && s[10] != ' ') || s[13] != ':')
        return std::nullopt;
    const int month = digits(s, 5, 2, ok);
    const int day = digits(s, 8, 2, ok);
    const int hour = digits(s, 11, 2, ok);
    const int minute = digits(s, 14, 2, ok);
    if (!ok || month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59)
        return std::nullopt;
    double seconds = 0.0;
    std::size_t i = 16;
    if (i < s.size() && s[i] == ':') {
        const int sec = digits(s, i + 1, 2, ok);
        if (!ok || sec > 60)
            return std::nullopt;
        seconds = sec;
        i += 3;
        if (i < s.size() && (s[i] == '.' || s[i] == ',')) {
            double scale = 0.1;
            ++i;
            const std::size_t fracStart = i;
            for (; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i, scale /= 10)
                seconds += (s[i] - '0') * scale;
            if (i == fracStart)
                return std::nullopt;
        }
    }
    double offset = 0.0;
    if (i + 1 < s.size() && s[i] == ' ' && (s[i + 1] == '+' || s[i + 1] == '-'))
        ++i; // "2019-03-20 10:11:12.123 +0100" (iOS SensorLog)
    if (i < s.size()) {
        if (s[i] == 'Z' || s[i] == 'z') {
            ++i;
        } else if (s[i] == '+' || s[i] == '-') {
            const int sign = s[i] == '+' ? 1 : -1;
            const int oh = digits(s, i + 1, 2, ok);
            i += 3;
            int om = 0;
            if (i < s.size()) {
                if (s[i] == ':')
                    ++i;
                om = digits(s, i, 2, ok);
                i += 2;
            }
            if (!ok)
                return std::nullopt;
            offset = sign * (oh * 3600.0 + om * 60.0);
        }
    }
    if (i != s.size())
        return std::nullopt;
    return double(daysFromCivil(year, month, day)) * 86400.0 + hour * 3600.0 + minute * 60.0 + seconds -
           offset;
}

QString headerUnit(const QString& name) {
    const int open = std::max(name.lastIndexOf(QLatin1Char('(')), name.lastIndexOf(QLatin1Char('[')));
    if (open >= 0) {
        QString unit = name.mid(open + 1);
        unit.chop(unit.endsWith(QLatin1Char(')')) || unit.endsWith(QLatin1Char(']')) ? 1 : 0);
        return unit.trimmed();
    }
    const int sep = std::max(name.lastIndexOf(QLatin1Char('_')), name.lastIndexOf(QLatin1Char(' ')));
    return sep >= 0 ? name.mid(sep + 1) : QString();
}
} // namespace waymark::csv
