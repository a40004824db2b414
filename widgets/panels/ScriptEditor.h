#pragma once
// The trajectory script editor: a JavaScript source (TrajectoryScript.h,
// docs/scripting.md) with syntax colouring, opened from and saved to .js
// files, run on request with a time limit. The window runs the script; a
// script error comes back here with its line and column, and that line is
// marked and the cursor put there.

#include <QDialog>

class QDoubleSpinBox;
class QLabel;
class QPlainTextEdit;
class QPushButton;

namespace sf::widgets {

class ScriptHighlighter;

class ScriptEditor : public QDialog {
    Q_OBJECT
public:
    explicit ScriptEditor(QWidget* parent = nullptr);

    // An example the first time the editor opens.
    static QString exampleScript();

    void setSource(const QString& text, const QString& fileName);
    QString source() const;
    // The file the source came from or was saved to ("" until then); errors name it.
    QString fileName() const { return fileName_; }
    double timeLimitSeconds() const;
    void setRunning(bool running);

    // A script error: marks `line` (1-based; 0: the engine gave none) and puts the
    // cursor at `column` there.
    void showError(int line, int column, const QString& message);
    // A run that worked: what it logged and what it added.
    void showResult(const QStringList& log, const QString& summary);
    // The line marked as the error's (1-based), or 0.
    int markedLine() const { return markedLine_; }
    QString message() const;
    QPlainTextEdit* editor() const { return editor_; }

    bool openFile(const QString& path);
    bool saveFile(const QString& path);

signals:
    void runRequested(const QString& source, const QString& fileName, double timeLimitSeconds);

private:
    void clearMark();
    void updateCursorText();

    QPlainTextEdit* editor_;
    ScriptHighlighter* highlighter_;
    QDoubleSpinBox* timeLimit_;
    QPushButton* run_;
    QLabel* file_;
    QLabel* cursor_;
    QLabel* message_;
    QPlainTextEdit* output_;
    QString fileName_;
    int markedLine_ = 0;
    bool running_ = false;
};

} // namespace sf::widgets
