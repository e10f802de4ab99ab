#include "model/vcard.h"

#include <gtest/gtest.h>

using namespace waymark;

TEST(VCard, EscapesTextPerRfc2426) {
    EXPECT_EQ(escapeVCardText(QStringLiteral("a,b;c\\d")), QStringLiteral("a\\,b\\;c\\\\d"));
    EXPECT_EQ(escapeVCardText(QStringLiteral("line 1\nline 2\r\nline 3\rline 4")),
              QStringLiteral("line 1\\nline 2\\nline 3\\nline 4"));
    EXPECT_EQ(escapeVCardText(QStringLiteral("Røntgen 60.1.14")), QStringLiteral("Røntgen 60.1.14"));
    EXPECT_EQ(unescapeVCardText(QStringLiteral("a\\,b\\;c\\\\d\\ne\\Nf")), QStringLiteral("a,b;c\\d\ne\nf"));
    for (const QString& s :
         {QStringLiteral("\\,;\n\\\\n"), QStringLiteral("trailing\\"), QStringLiteral(",,;;")})
        EXPECT_EQ(unescapeVCardText(escapeVCardText(s)), s) << s.toStdString();
}

TEST(VCard, WritesCrLfLinesWithEscapedValuesAndVerbatimUrls) {
    VCard card;
    card.add(QStringLiteral("FN"), {QStringLiteral("Ward 3, east; \"B\"")});
    card.add(QStringLiteral("ORG"), {QStringLiteral("Hospital; main"), QStringLiteral("Lab, 2")});
    card.add(QStringLiteral("TEL"), {QStringLiteral("+45 1234")},
             {{QStringLiteral("TYPE"), {QStringLiteral("WORK"), QStringLiteral("VOICE")}}});
    card.add(QStringLiteral("URL"), {QStringLiteral("https://x.example/a,b;c?q=1")});
    EXPECT_EQ(toVCardText(card), QStringLiteral("BEGIN:VCARD\r\n"
                                                "VERSION:3.0\r\n"
                                                "FN:Ward 3\\, east\\; \"B\"\r\n"
                                                "ORG:Hospital\\; main;Lab\\, 2\r\n"
                                                "TEL;TYPE=WORK,VOICE:+45 1234\r\n"
                                                "URL:https://x.example/a,b;c?q=1\r\n"
                                                "END:VCARD\r\n"));
}

TEST(VCard, ParsesWhatItWrites) {
    VCard card;
    card.add(QStringLiteral("N"), {QStringLiteral("Røntgen; A"), {}, {}, {}, {}});
    card.add(QStringLiteral("FN"), {QStringLiteral("Røntgen, lab\nsecond line\\")});
    card.add(QStringLiteral("ADR"), {{}, QStringLiteral("60.1.14"), {}, {}, {}, {}, {}},
             {{QStringLiteral("TYPE"), {QStringLiteral("WORK")}}});
    card.add(QStringLiteral("NOTE"), {QStringLiteral("Hours: 24/7\nRing twice; then wait")});
    card.add(QStringLiteral("X-WAYMARK-POI"), {QStringLiteral("poi-1")});
    const auto parsed = parseVCard(toVCardText(card));
    ASSERT_TRUE(parsed.ok()) << parsed.error().toString().toStdString();
    EXPECT_EQ(parsed.value(), card);
}

TEST(VCard, UnfoldsAndAcceptsLfGroupsAndQuotedParameters) {
    const auto parsed = parseVCard(QStringLiteral("begin:vcard\n"
                                                  "VERSION:3.0\n"
                                                  "item1.TEL;TYPE=\"work,cell\":+45\n"
                                                  " 1234\r\n"
                                                  "NOTE;X-P=\"a:b;c\":folded \r\n"
                                                  "\tline\\, here\n"
                                                  "END:VCARD\n\n"));
    ASSERT_TRUE(parsed.ok()) << parsed.error().toString().toStdString();
    const VCard& card = parsed.value();
    ASSERT_EQ(card.properties.size(), 2u);
    EXPECT_EQ(card.properties[0].name, QStringLiteral("TEL"));
    EXPECT_EQ(card.properties[0].value(), QStringLiteral("+451234"));
    EXPECT_EQ(card.properties[0].params.front().second, QStringList{QStringLiteral("work,cell")});
    EXPECT_EQ(card.find(QStringLiteral("note"))->value(), QStringLiteral("folded line, here"));
    EXPECT_EQ(card.properties[1].params.front().second, QStringList{QStringLiteral("a:b;c")});
}

// Found by the vcard fuzz target: a quote in a parameter's name was read, then written back as a line
// that could not be read again.
TEST(VCard, RefusesAParameterNameItCouldNotWriteBack) {
    const auto card =
        parseVCard(QStringLiteral("BEGIN:VCARD\r\nVERSION:3.0\r\nADR;\"X=1\":;;Street\r\nEND:VCARD\r\n"));
    ASSERT_FALSE(card) << toVCardText(card.value()).toStdString();
    EXPECT_TRUE(card.error().toString().contains(QLatin1String("parameter name")))
        << card.error().toString().toStdString();
    const auto plain =
        parseVCard(QStringLiteral("BEGIN:VCARD\r\nVERSION:3.0\r\nADR;X-ROOM-1=a:;;Street\r\nEND:VCARD\r\n"));
    ASSERT_TRUE(plain);
    EXPECT_TRUE(parseVCard(toVCardText(plain.value())));
}

TEST(VCard, ErrorsNameTheLine) {
    struct Case {
        QString text;
        QString location;
        QString message;
    };
    const Case cases[] = {
        {QStringLiteral("FN:x\r\n"), QStringLiteral("line 1"), QStringLiteral("BEGIN:VCARD")},
        {QStringLiteral("BEGIN:VCARD\r\nVERSION:2.1\r\nEND:VCARD\r\n"), QStringLiteral("line 2"),
         QStringLiteral("version 2.1")},
        {QStringLiteral("BEGIN:VCARD\r\nVERSION:3.0\r\nFN x\r\nEND:VCARD\r\n"), QStringLiteral("line 3"),
         QStringLiteral("NAME:value")},
        {QStringLiteral("BEGIN:VCARD\r\nVERSION:3.0\r\nFN:x\r\n"), QStringLiteral("line 3"),
         QStringLiteral("missing END:VCARD")},
        {QStringLiteral("BEGIN:VCARD\r\nFN:x\r\nEND:VCARD\r\n"), QStringLiteral("line 3"),
         QStringLiteral("missing VERSION")},
        {QStringLiteral("BEGIN:VCARD\r\nVERSION:3.0\r\nEND:VCARD\r\nFN:y\r\n"), QStringLiteral("line 4"),
         QStringLiteral("after END:VCARD")},
        {QStringLiteral("BEGIN:VCARD\r\nVERSION:3.0\r\nFN;X=\"open:x\r\nEND:VCARD\r\n"),
         QStringLiteral("line 3"), QStringLiteral("NAME:value")},
        {QStringLiteral("BEGIN:VCARD\r\nVERSION:3.0\r\n:nameless\r\nEND:VCARD\r\n"), QStringLiteral("line 3"),
         QStringLiteral("property name")},
    };
    for (const Case& c : cases) {
        const auto parsed = parseVCard(c.text);
        ASSERT_FALSE(parsed.ok()) << c.text.toStdString();
        EXPECT_EQ(parsed.error().location, c.location) << c.text.toStdString();
        EXPECT_TRUE(parsed.error().message.contains(c.message))
            << c.text.toStdString() << " -> " << parsed.error().message.toStdString();
    }
}

namespace {

/// The physical lines of a vCard's UTF-8 bytes (CRLF removed).
std::vector<QByteArray> physicalLines(const QString& text) {
    std::vector<QByteArray> lines;
    for (const QByteArray& l : text.toUtf8().split('\n'))
        if (!l.isEmpty())
            lines.push_back(l.endsWith('\r') ? l.chopped(1) : l);
    return lines;
}

bool isWholeUtf8(const QByteArray& bytes) {
    const QString decoded = QString::fromUtf8(bytes);
    return !decoded.contains(QChar::ReplacementCharacter) && decoded.toUtf8() == bytes;
}

} // namespace

TEST(VCard, FoldsLinesLongerThan75OctetsAsRfc2425Says) {
    // The audit's case: a 124-character NOTE is a 129-octet content line ("NOTE:" + 124).
    QString note;
    while (note.size() < 124)
        note += QStringLiteral("Opening hours 08-16 ");
    note.truncate(124);
    VCard card;
    card.add(QStringLiteral("NOTE"), {note});
    const QString text = toVCardText(card);
    ASSERT_TRUE(text.endsWith(QStringLiteral("END:VCARD\r\n")));
    const auto lines = physicalLines(text);
    for (const QByteArray& l : lines)
        EXPECT_LE(l.size(), 75) << l.toStdString();
    // BEGIN, VERSION, the note as 75 octets and a continuation of the remaining 54 after its space, END.
    ASSERT_EQ(lines.size(), 5u);
    EXPECT_EQ(lines[2].size(), 75);
    EXPECT_EQ(lines[3], " " + ("NOTE:" + note.toUtf8()).mid(75));
    // Unfolding (RFC 2425: remove every CRLF followed by one white space) gives the content line back.
    EXPECT_EQ(QString(text).remove(QStringLiteral("\r\n ")),
              QStringLiteral("BEGIN:VCARD\r\nVERSION:3.0\r\nNOTE:") + note +
                  QStringLiteral("\r\nEND:VCARD\r\n"));
    const auto parsed = parseVCard(text);
    ASSERT_TRUE(parsed.ok()) << parsed.error().toString().toStdString();
    EXPECT_EQ(parsed.value(), card);
}

TEST(VCard, NeverFoldsInsideAUtf8Sequence) {
    // Two-, three- and four-octet characters, shifted so that each meets the 75-octet boundary.
    for (const QString& wide :
         {QStringLiteral("ø"), QStringLiteral("€"), QString::fromUtf8("\xF0\x9F\x98\x80")})
        for (int shift = 0; shift < 4; ++shift) {
            const QString value = QString(shift, QLatin1Char('a')) + wide.repeated(90);
            VCard card;
            card.add(QStringLiteral("FN"), {value});
            const QString text = toVCardText(card);
            int longest = 0;
            for (const QByteArray& l : physicalLines(text)) {
                EXPECT_LE(l.size(), 75);
                EXPECT_TRUE(isWholeUtf8(l)) << "shift " << shift << ": " << l.toHex().toStdString();
                longest = std::max(longest, int(l.size()));
            }
            EXPECT_GE(longest, 72); // the lines are filled, not cut short
            const auto parsed = parseVCard(text);
            ASSERT_TRUE(parsed.ok());
            EXPECT_EQ(parsed.value().find(QStringLiteral("FN"))->value(), value);
        }
}
