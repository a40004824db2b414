#pragma once
// JavaScript colouring for the trajectory script editor: keywords, the
// trajectory API (docs/scripting.md), numbers, strings and comments (block
// comments may span lines). Strings and comments are found in one scan from
// the left, so that each hides what the other would start.

#include <QRegularExpression>
#include <QSyntaxHighlighter>
#include <QTextCharFormat>

#include <vector>

namespace sf::widgets {

class ScriptHighlighter : public QSyntaxHighlighter {
    Q_OBJECT
public:
    explicit ScriptHighlighter(QTextDocument* document);

    // The kind of the text at `position` in `line` (for tests): "keyword", "api",
    // "number", "string", "comment" or "" for plain text.
    static QString kindAt(const QTextDocument* document, int line, int position);

protected:
    void highlightBlock(const QString& text) override;

private:
    struct Rule {
        QRegularExpression pattern;
        QTextCharFormat format;
    };
    std::vector<Rule> rules_; // words and numbers
    QTextCharFormat string_, comment_;
};

} // namespace sf::widgets
