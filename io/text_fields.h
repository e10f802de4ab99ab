#pragma once

#include <QByteArray>

#include <string_view>
#include <vector>

namespace waymark {

/// One line of a text file, without its line break, numbered from 1.
struct TextLine {
    int number = 0;
    std::string_view text;

    /// Empty, only white space, or a `#` comment.
    bool isBlankOrComment() const;
};

/// The lines of a text (LF or CRLF), pointing into `text`, which must outlive them.
std::vector<TextLine> splitTextLines(const QByteArray& text);

/// Parses up to `max` white-space separated numbers; returns how many there were (more than `max`
/// counts on), or -1 when a field is not a number.
int parseNumbers(std::string_view line, double* values, int max);

/// The white-space separated fields of a line.
std::vector<std::string_view> splitFields(std::string_view line);

} // namespace waymark
