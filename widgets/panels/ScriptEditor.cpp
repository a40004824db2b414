#include "ScriptEditor.h"

#include "ScriptHighlighter.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QHBoxLayout>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSaveFile>
#include <QShortcut>
#include <QTextBlock>
#include <QVBoxLayout>

#include <algorithm>

namespace sf::widgets {

QString ScriptEditor::exampleScript() {
    return QStringLiteral("// Trajectories in JavaScript: see Help > Getting Started and docs/scripting.md.\n"
                          "// Three presses spread over the top, and a slide there held out for testing.\n"
                          "var points = sample(\"up\", 3, 7);\n"
                          "for (var i = 0; i < points.length; ++i) {\n"
                          "    press(points[i], 0.15, 3);\n"
                          "    emit(\"scripted-\" + (i + 1));\n"
                          "}\n"
                          "slide(top(), 0.1, 2, 4);\n"
                          "emit(\"top-slide\", {test: true});\n");
}

ScriptEditor::ScriptEditor(QWidget* parent) : QDialog(parent) {
    setObjectName("scriptEditor");
    setWindowTitle(tr("Trajectory Script"));
    auto* column = new QVBoxLayout(this);
    auto* top = new QHBoxLayout;
    auto* open = new QPushButton(tr("Open…"), this);
    open->setObjectName("openScript");
    open->setToolTip(tr("Load a .js file into the editor"));
    auto* saveAs = new QPushButton(tr("Save As…"), this);
    saveAs->setObjectName("saveScript");
    saveAs->setToolTip(tr("Save the script to a .js file (stampforge-cli trajectory --script runs it)"));
    file_ = new QLabel(this);
    file_->setObjectName("scriptFile");
    top->addWidget(open);
    top->addWidget(saveAs);
    top->addWidget(file_, 1);
    column->addLayout(top);

    editor_ = new QPlainTextEdit(this);
    editor_->setObjectName("scriptText");
    editor_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
    editor_->setLineWrapMode(QPlainTextEdit::NoWrap);
    editor_->setTabStopDistance(4 * editor_->fontMetrics().horizontalAdvance(' '));
    editor_->setMinimumSize(620, 320);
    highlighter_ = new ScriptHighlighter(editor_->document());
    column->addWidget(editor_, 3);

    auto* runRow = new QHBoxLayout;
    cursor_ = new QLabel(this);
    cursor_->setObjectName("scriptCursor");
    runRow->addWidget(cursor_);
    runRow->addStretch();
    runRow->addWidget(new QLabel(tr("Time limit"), this));
    timeLimit_ = new QDoubleSpinBox(this);
    timeLimit_->setObjectName("scriptTimeLimit");
    timeLimit_->setRange(0.1, 600.0);
    timeLimit_->setValue(10.0);
    timeLimit_->setSuffix(tr(" s"));
    timeLimit_->setToolTip(tr("A script still running after this long is interrupted and adds nothing"));
    runRow->addWidget(timeLimit_);
    run_ = new QPushButton(tr("Run"), this);
    run_->setObjectName("runScript");
    run_->setToolTip(tr("Run the script and add the trajectories it emits (undoable; Ctrl+Return)"));
    run_->setDefault(false);
    run_->setAutoDefault(false);
    runRow->addWidget(run_);
    column->addLayout(runRow);

    message_ = new QLabel(this);
    message_->setObjectName("scriptMessage");
    message_->setWordWrap(true);
    message_->setTextInteractionFlags(Qt::TextSelectableByMouse);
    column->addWidget(message_);
    output_ = new QPlainTextEdit(this);
    output_->setObjectName("scriptOutput");
    output_->setReadOnly(true);
    output_->setMaximumBlockCount(500);
    output_->setPlaceholderText(tr("What the script logs (log(...)) shows here"));
    column->addWidget(output_, 1);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    column->addWidget(buttons);

    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(run_, &QPushButton::clicked, this, [this] {
        if (!running_)
            emit runRequested(source(), fileName_.isEmpty() ? QStringLiteral("script.js") : fileName_,
                              timeLimitSeconds());
    });
    auto* runKey = new QShortcut(QKeySequence(Qt::CTRL | Qt::Key_Return), this);
    connect(runKey, &QShortcut::activated, run_, &QPushButton::click);
    connect(open, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getOpenFileName(this, tr("Open Script"), QFileInfo(fileName_).path(),
                                                          tr("JavaScript (*.js);;All files (*)"));
        if (!path.isEmpty())
            openFile(path);
    });
    connect(saveAs, &QPushButton::clicked, this, [this] {
        const QString path = QFileDialog::getSaveFileName(this, tr("Save Script"), fileName_,
                                                          tr("JavaScript (*.js)"));
        if (!path.isEmpty())
            saveFile(path);
    });
    // An edit makes the old error mark meaningless.
    connect(editor_, &QPlainTextEdit::textChanged, this, [this] {
        if (markedLine_ > 0)
            clearMark();
    });
    connect(editor_, &QPlainTextEdit::cursorPositionChanged, this, &ScriptEditor::updateCursorText);
    setSource(exampleScript(), QString());
}

void ScriptEditor::setSource(const QString& text, const QString& fileName) {
    editor_->setPlainText(text);
    fileName_ = fileName;
    file_->setText(fileName.isEmpty() ? tr("(not saved)") : QFileInfo(fileName).fileName());
    file_->setToolTip(fileName);
    clearMark();
    message_->clear();
    updateCursorText();
}

QString ScriptEditor::source() const { return editor_->toPlainText(); }

double ScriptEditor::timeLimitSeconds() const { return timeLimit_->value(); }

void ScriptEditor::setRunning(bool running) {
    running_ = running;
    run_->setEnabled(!running);
    run_->setText(running ? tr("Running…") : tr("Run"));
    if (running)
        message_->setText(tr("Running…"));
}

void ScriptEditor::showError(int line, int column, const QString& message) {
    clearMark();
    message_->setStyleSheet("color: #d04040;");
    message_->setText(message);
    const QTextBlock block = editor_->document()->findBlockByNumber(line - 1);
    if (line <= 0 || !block.isValid())
        return;
    markedLine_ = line;
    QTextEdit::ExtraSelection mark;
    mark.format.setBackground(QColor(255, 90, 90, 70));
    mark.format.setProperty(QTextFormat::FullWidthSelection, true);
    mark.cursor = QTextCursor(block);
    editor_->setExtraSelections({mark});
    QTextCursor at(block);
    at.movePosition(QTextCursor::Right, QTextCursor::MoveAnchor,
                    std::clamp(column - 1, 0, std::max(0, block.length() - 1)));
    editor_->setTextCursor(at);
    editor_->setFocus();
}

void ScriptEditor::showResult(const QStringList& log, const QString& summary) {
    clearMark();
    message_->setStyleSheet({});
    message_->setText(summary);
    for (const QString& line : log)
        output_->appendPlainText(line);
}

QString ScriptEditor::message() const { return message_->text(); }

void ScriptEditor::clearMark() {
    markedLine_ = 0;
    editor_->setExtraSelections({});
}

void ScriptEditor::updateCursorText() {
    const QTextCursor c = editor_->textCursor();
    cursor_->setText(tr("Line %1, column %2").arg(c.blockNumber() + 1).arg(c.positionInBlock() + 1));
}

bool ScriptEditor::openFile(const QString& path) {
    QFile in(path);
    if (!in.open(QIODevice::ReadOnly | QIODevice::Text)) {
        showError(0, 0, tr("%1: cannot be read: %2").arg(path, in.errorString()));
        return false;
    }
    setSource(QString::fromUtf8(in.readAll()), path);
    return true;
}

bool ScriptEditor::saveFile(const QString& path) {
    QSaveFile out(path);
    if (!out.open(QIODevice::WriteOnly | QIODevice::Text) || out.write(source().toUtf8()) < 0 || !out.commit()) {
        showError(0, 0, tr("%1: cannot be written: %2").arg(path, out.errorString()));
        return false;
    }
    fileName_ = path;
    file_->setText(QFileInfo(path).fileName());
    file_->setToolTip(path);
    message_->setStyleSheet({});
    message_->setText(tr("Saved %1").arg(path));
    return true;
}

} // namespace sf::widgets
