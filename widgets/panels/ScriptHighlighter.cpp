#include "ScriptHighlighter.h"

#include <QTextBlock>
#include <QTextDocument>
#include <QTextLayout>

namespace sf::widgets {
namespace {

// Stored in each format, so that a test can ask what a character was coloured as.
constexpr int kKindProperty = QTextFormat::UserProperty + 1;

enum BlockState { Plain = 0, InBlockComment = 1 };

QTextCharFormat charFormat(const char* colour, const char* kind, bool bold = false, bool italic = false) {
    QTextCharFormat f;
    f.setForeground(QColor(colour));
    f.setFontWeight(bold ? QFont::Bold : QFont::Normal);
    f.setFontItalic(italic);
    f.setProperty(kKindProperty, QString::fromLatin1(kind));
    return f;
}

} // namespace

ScriptHighlighter::ScriptHighlighter(QTextDocument* document) : QSyntaxHighlighter(document) {
    const QString keywords = "break|case|catch|const|continue|default|do|else|false|finally|for|function|if|in|"
                             "instanceof|let|new|null|of|return|switch|this|throw|true|try|typeof|undefined|var|"
                             "while";
    const QString api = "top|sample|press|slide|moveTo|wait|emit|log|radius|frameTime|up|Math";
    // Later rules win where they overlap: a keyword inside a string is a string.
    rules_.push_back({QRegularExpression("\\b(" + keywords + ")\\b"), charFormat("#c678dd", "keyword", true)});
    rules_.push_back({QRegularExpression("\\b(" + api + ")\\b"), charFormat("#2f8fd8", "api", true)});
    rules_.push_back({QRegularExpression("\\b(\\d+\\.?\\d*([eE][-+]?\\d+)?|\\.\\d+([eE][-+]?\\d+)?)\\b"),
                      charFormat("#d19a66", "number")});
    rules_.push_back({QRegularExpression(R"("(\\.|[^"\\])*"|'(\\.|[^'\\])*'|`(\\.|[^`\\])*`)"),
                      charFormat("#50a14f", "string")});
    rules_.push_back({QRegularExpression("//[^\n]*"), charFormat("#8a8f98", "comment", false, true)});
    comment_ = charFormat("#8a8f98", "comment", false, true);
}

void ScriptHighlighter::highlightBlock(const QString& text) {
    for (const Rule& rule : rules_)
        for (auto it = rule.pattern.globalMatch(text); it.hasNext();) {
            const QRegularExpressionMatch m = it.next();
            setFormat(int(m.capturedStart()), int(m.capturedLength()), rule.format);
        }
    // Block comments last: they hide everything inside them, across lines.
    setCurrentBlockState(Plain);
    bool continued = previousBlockState() == InBlockComment; // this line starts inside one
    int start = continued ? 0 : int(text.indexOf("/*"));
    while (start >= 0) {
        const int end = int(text.indexOf("*/", continued ? 0 : start + 2));
        continued = false;
        if (end < 0) {
            setCurrentBlockState(InBlockComment);
            setFormat(start, int(text.length()) - start, comment_);
            break;
        }
        setFormat(start, end + 2 - start, comment_);
        start = int(text.indexOf("/*", end + 2));
    }
}

QString ScriptHighlighter::kindAt(const QTextDocument* document, int line, int position) {
    const QTextBlock block = document->findBlockByNumber(line);
    if (!block.isValid())
        return {};
    for (const QTextLayout::FormatRange& range : block.layout()->formats())
        if (position >= range.start && position < range.start + range.length)
            return range.format.property(kKindProperty).toString();
    return {};
}

} // namespace sf::widgets
