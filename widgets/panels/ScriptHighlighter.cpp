#include "ScriptHighlighter.h"

#include <QTextBlock>
#include <QTextDocument>
#include <QTextLayout>

#include <algorithm>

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
    rules_.push_back({QRegularExpression("\\b(" + keywords + ")\\b"), charFormat("#c678dd", "keyword", true)});
    rules_.push_back({QRegularExpression("\\b(" + api + ")\\b"), charFormat("#2f8fd8", "api", true)});
    rules_.push_back({QRegularExpression("\\b(\\d+\\.?\\d*([eE][-+]?\\d+)?|\\.\\d+([eE][-+]?\\d+)?)\\b"),
                      charFormat("#d19a66", "number")});
    string_ = charFormat("#50a14f", "string");
    comment_ = charFormat("#8a8f98", "comment", false, true);
}

void ScriptHighlighter::highlightBlock(const QString& text) {
    for (const Rule& rule : rules_)
        for (auto it = rule.pattern.globalMatch(text); it.hasNext();) {
            const QRegularExpressionMatch m = it.next();
            setFormat(int(m.capturedStart()), int(m.capturedLength()), rule.format);
        }
    // Strings and comments in one pass from the left, over the words above: a quote
    // inside a comment, or a comment mark inside a string, is only text.
    const int n = int(text.length());
    int i = 0;
    if (previousBlockState() == InBlockComment) {
        const int end = int(text.indexOf("*/"));
        if (end < 0) {
            setFormat(0, n, comment_);
            setCurrentBlockState(InBlockComment);
            return;
        }
        setFormat(0, end + 2, comment_);
        i = end + 2;
    }
    setCurrentBlockState(Plain);
    while (i < n) {
        const QChar c = text[i];
        if (c == '/' && i + 1 < n && text[i + 1] == '/') {
            setFormat(i, n - i, comment_);
            return;
        }
        if (c == '/' && i + 1 < n && text[i + 1] == '*') {
            const int end = int(text.indexOf("*/", i + 2));
            if (end < 0) {
                setFormat(i, n - i, comment_);
                setCurrentBlockState(InBlockComment);
                return;
            }
            setFormat(i, end + 2 - i, comment_);
            i = end + 2;
            continue;
        }
        if (c == '"' || c == '\'' || c == '`') {
            int j = i + 1;
            while (j < n && text[j] != c)
                j += text[j] == '\\' ? 2 : 1;
            const int end = std::min(j + 1, n); // an unclosed string ends with the line
            setFormat(i, end - i, string_);
            i = end;
            continue;
        }
        ++i;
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
