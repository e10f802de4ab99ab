#include "model/commands/doorplate_template_commands.h"
#include "model/document.h"
#include "model/doorplate_template.h"

#include <QSignalSpy>

#include <gtest/gtest.h>

using namespace waymark;

namespace {

bool mentions(const QStringList& problems, const char* text) {
    for (const QString& p : problems)
        if (p.contains(QLatin1String(text)))
            return true;
    return false;
}

} // namespace

TEST(DoorplateTemplate, DefaultsCanBePrinted) {
    EXPECT_TRUE(templateProblems(defaultDoorplateTemplate()).isEmpty())
        << templateProblems(defaultDoorplateTemplate()).join(QLatin1Char('\n')).toStdString();
    EXPECT_TRUE(templateProblems(defaultCeilingMarkerTemplate()).isEmpty())
        << templateProblems(defaultCeilingMarkerTemplate()).join(QLatin1Char('\n')).toStdString();
    EXPECT_EQ(defaultDoorplateTemplate().symbology, Symbology::DataMatrix);
    EXPECT_TRUE(defaultDoorplateTemplate().shows(PlateField::CodeCaption));
}

TEST(DoorplateTemplate, RefusesWhatDoesNotFitWithTheReason) {
    struct Case {
        const char* expect;
        void (*change)(DoorplateTemplate&);
    };
    const Case cases[] = {
        {"must be 20 to 1000 mm", [](DoorplateTemplate& t) { t.widthMm = 10; }},
        {"leave nothing", [](DoorplateTemplate& t) { t.marginLeftMm = t.marginRightMm = 70; }},
        {"a margin is negative", [](DoorplateTemplate& t) { t.marginTopMm = -1; }},
        {"header band", [](DoorplateTemplate& t) { t.headerHeightMm = 60; }},
        {"does not fit inside the margins", [](DoorplateTemplate& t) { t.codeXMm = 100; }},
        {"does not fit inside the margins", [](DoorplateTemplate& t) { t.codeWidthMm = 90; }},
        {"at least 5 mm", [](DoorplateTemplate& t) { t.codeWidthMm = 3; }},
        {"quiet zone is 1 module", [](DoorplateTemplate& t) { t.quietZoneModules = 1; }},
        {"reaches past the plate's edge",
         [](DoorplateTemplate& t) {
             t.dataMatrixSize = *DataMatrixSize::fromString(QStringLiteral("10x10"));
             t.marginRightMm = 0;
             t.codeXMm = t.widthMm - t.codeWidthMm - 1.0; // 1 mm from the edge, quiet zone 8 mm
         }},
        {"overlaps the 21.0 mm header band",
         [](DoorplateTemplate& t) {
             t.dataMatrixSize = *DataMatrixSize::fromString(QStringLiteral("12x12")); // 3.3 mm modules
             t.codeXMm = 70;
             t.codeYMm = 25;
         }},
        {"beside it for the text",
         [](DoorplateTemplate& t) {
             t.codeWidthMm = 100;
             t.codeXMm = 12;
             t.heightMm = 150;
             t.codeYMm = 30;
             t.marginBottomMm = 20;
         }},
        {"not #rrggbb", [](DoorplateTemplate& t) { t.accentColor = QStringLiteral("blue"); }},
        {"font sizes must be 4 to 200 pt", [](DoorplateTemplate& t) { t.bodyPt = 2; }},
        {"does not fit the 21.0 mm header band", [](DoorplateTemplate& t) { t.roomPt = 72; }},
        {"unknown ArUco dictionary",
         [](DoorplateTemplate& t) {
             t = defaultCeilingMarkerTemplate();
             t.arucoDictionary = QStringLiteral("9x9_7");
         }},
        {"not a number", [](DoorplateTemplate& t) { t.codeXMm = std::nan(""); }},
    };
    for (const Case& c : cases) {
        DoorplateTemplate t = defaultDoorplateTemplate();
        c.change(t);
        const QStringList problems = templateProblems(t);
        EXPECT_TRUE(mentions(problems, c.expect))
            << c.expect << " <- " << problems.join(QLatin1Char('|')).toStdString();
    }
}

TEST(DoorplateTemplate, DataMatrixSizesAndNames) {
    const auto& all = DataMatrixSize::all();
    ASSERT_EQ(all.size(), 30u);
    EXPECT_EQ(all.front().toString(), QStringLiteral("10x10"));
    EXPECT_EQ(all[23].toString(), QStringLiteral("144x144"));
    EXPECT_EQ(all.back().toString(), QStringLiteral("16x48"));
    for (const DataMatrixSize& s : all)
        EXPECT_EQ(DataMatrixSize::fromString(s.toString()), s);
    EXPECT_EQ(DataMatrixSize::fromString(QStringLiteral("square"))->mode,
              DataMatrixSize::Mode::SmallestSquare);
    EXPECT_EQ(DataMatrixSize::fromString(QStringLiteral("rectangle"))->mode,
              DataMatrixSize::Mode::SmallestRectangle);
    EXPECT_FALSE(DataMatrixSize::fromString(QStringLiteral("11x11")));
    EXPECT_FALSE(DataMatrixSize::fromString(QStringLiteral("18x8")));
    EXPECT_EQ(findArucoDictionary(QStringLiteral("4X4_50"))->markers, 50);
    EXPECT_EQ(arucoDictionaries().size(), 21u);
    for (PlateField f : allPlateFields())
        EXPECT_EQ(plateFieldFromString(toString(f)), f);
    for (Symbology s : {Symbology::DataMatrix, Symbology::Qr, Symbology::Aruco})
        EXPECT_EQ(symbologyFromString(toString(s)), s);
}

TEST(DoorplateTemplateDocument, EditsAreUndoableAndMerge) {
    Document doc;
    QSignalSpy changed(&doc, &Document::doorplateTemplatesChanged);
    const QString id = doc.addDoorplateTemplate(defaultDoorplateTemplate());
    const QString second = doc.addDoorplateTemplate(defaultDoorplateTemplate());
    EXPECT_EQ(id, QStringLiteral("doorplate"));
    EXPECT_EQ(second, QStringLiteral("doorplate-2"));
    ASSERT_EQ(doc.project().doorplateTemplates.size(), 2u);
    EXPECT_EQ(changed.count(), 2);
    EXPECT_TRUE(doc.isModified());

    // A spin box dragged from 40 to 45 mm is one step; then another field is another step.
    DoorplateTemplate t = doc.project().doorplateTemplates[0];
    for (double w : {41.0, 42.0, 43.0, 45.0}) {
        t.codeWidthMm = w;
        ASSERT_TRUE(doc.setDoorplateTemplate(t, QStringLiteral("code width")));
    }
    t.titlePt = 24;
    ASSERT_TRUE(doc.setDoorplateTemplate(t, QStringLiteral("title size")));
    EXPECT_EQ(doc.undoStack()->count(), 4);
    EXPECT_EQ(doc.project().doorplateTemplates[0].codeWidthMm, 45.0);

    doc.undoStack()->undo();
    EXPECT_EQ(doc.project().doorplateTemplates[0].titlePt, defaultDoorplateTemplate().titlePt);
    EXPECT_EQ(doc.project().doorplateTemplates[0].codeWidthMm, 45.0);
    doc.undoStack()->undo();
    EXPECT_EQ(doc.project().doorplateTemplates[0], defaultDoorplateTemplate());
    doc.undoStack()->redo();
    doc.undoStack()->redo();
    EXPECT_EQ(doc.project().doorplateTemplates[0], t);

    // Setting what it already is pushes nothing; an unknown id is refused.
    EXPECT_TRUE(doc.setDoorplateTemplate(t, QStringLiteral("title size")));
    EXPECT_EQ(doc.undoStack()->count(), 4);
    DoorplateTemplate unknown = t;
    unknown.id = QStringLiteral("nope");
    EXPECT_FALSE(doc.setDoorplateTemplate(unknown));
    EXPECT_FALSE(doc.removeDoorplateTemplate(QStringLiteral("nope")));

    // Removing keeps the place for undo.
    ASSERT_TRUE(doc.removeDoorplateTemplate(id));
    ASSERT_EQ(doc.project().doorplateTemplates.size(), 1u);
    EXPECT_EQ(doc.project().doorplateTemplates[0].id, second);
    doc.undoStack()->undo();
    ASSERT_EQ(doc.project().doorplateTemplates.size(), 2u);
    EXPECT_EQ(doc.project().doorplateTemplates[0], t);

    // Back to the start: nothing left, and the stack is clean again.
    while (doc.undoStack()->canUndo())
        doc.undoStack()->undo();
    EXPECT_TRUE(doc.project().doorplateTemplates.empty());
    EXPECT_FALSE(doc.isModified());
}

TEST(DoorplateTemplateDocument, MergedEditBackToTheStartIsDropped) {
    Document doc;
    doc.addDoorplateTemplate(defaultDoorplateTemplate());
    DoorplateTemplate t = doc.project().doorplateTemplates[0];
    t.codeWidthMm = 50;
    doc.setDoorplateTemplate(t, QStringLiteral("code width"));
    t.codeWidthMm = defaultDoorplateTemplate().codeWidthMm;
    doc.setDoorplateTemplate(t, QStringLiteral("code width"));
    EXPECT_EQ(doc.undoStack()->count(), 1); // only the add is left
}
