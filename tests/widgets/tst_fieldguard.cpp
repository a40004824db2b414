// The panels' field rules (FieldGuard.h): the wheel edits a field only when it
// has the focus, else it scrolls the dock; a number field lets a tool's letter
// shortcut through and still takes the digits typed next.
#include "panels/FieldGuard.h"
#include "panels/ParameterSpinBox.h"

#include <QAction>
#include <QComboBox>
#include <QScrollArea>
#include <QScrollBar>
#include <QSignalSpy>
#include <QVBoxLayout>
#include <QWheelEvent>
#include <QtTest>

#include <memory>

using namespace sf;

namespace {

constexpr ParameterInfo kDamping{"mass_damping", "Mass damping", "1/s", 0.0, 100.0, true, true,
                                 0.5, "Test field"};

// A panel much taller than its scroll area, a spin box and a combo box on top.
struct Dock {
    std::unique_ptr<QScrollArea> scroll = std::make_unique<QScrollArea>();
    widgets::ParameterSpinBox* number = nullptr;
    QComboBox* choice = nullptr;
    QAction* probe = nullptr;
    Dock() {
        auto* panel = new QWidget;
        auto* layout = new QVBoxLayout(panel);
        number = new widgets::ParameterSpinBox(kDamping, panel);
        choice = new QComboBox(panel);
        choice->addItems({"one", "two", "three"});
        layout->addWidget(number);
        layout->addWidget(choice);
        layout->addSpacing(3000);
        widgets::guardFields(panel);
        scroll->setWidget(panel);
        scroll->setWidgetResizable(true);
        scroll->resize(300, 200);
        probe = new QAction("Probe", scroll.get());
        probe->setShortcut(Qt::Key_P);
        scroll->addAction(probe);
        scroll->show();
    }
    int scrolled() const { return scroll->verticalScrollBar()->value(); }
};

void wheelOver(QWidget* w, int notches) {
    const QPointF at(w->width() / 2.0, w->height() / 2.0);
    QWheelEvent event(at, w->mapToGlobal(at), QPoint(), QPoint(0, -120 * notches), Qt::NoButton,
                      Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(w, &event);
}

} // namespace

class TestFieldGuard : public QObject {
    Q_OBJECT

private slots:
    void wheelScrollsTheDockOverAnUnfocusedField();
    void wheelEditsAFocusedField();
    void letterShortcutsWorkWhileANumberFieldHasFocus();
};

void TestFieldGuard::wheelScrollsTheDockOverAnUnfocusedField() {
    Dock dock;
    QVERIFY(QTest::qWaitForWindowExposed(dock.scroll.get()));
    const double value = dock.number->value();
    const int index = dock.choice->currentIndex();
    QVERIFY(!dock.number->hasFocus() && !dock.choice->hasFocus());
    wheelOver(dock.number, 10);
    wheelOver(dock.choice, 3);
    QCOMPARE(dock.number->value(), value);
    QCOMPARE(dock.choice->currentIndex(), index);
    QVERIFY2(dock.scrolled() > 0, "the dock did not scroll");
}

void TestFieldGuard::wheelEditsAFocusedField() {
    Dock dock;
    QVERIFY(QTest::qWaitForWindowExposed(dock.scroll.get()));
    QApplication::setActiveWindow(dock.scroll.get());
    dock.number->setFocus();
    QTRY_VERIFY(dock.number->hasFocus());
    const double value = dock.number->value();
    wheelOver(dock.number, 2);
    QVERIFY2(dock.number->value() != value, "a focused field ignored the wheel");
    QCOMPARE(dock.scrolled(), 0);
}

void TestFieldGuard::letterShortcutsWorkWhileANumberFieldHasFocus() {
    Dock dock;
    QVERIFY(QTest::qWaitForWindowExposed(dock.scroll.get()));
    QApplication::setActiveWindow(dock.scroll.get());
    dock.number->setFocus();
    QTRY_VERIFY(dock.number->hasFocus());
    QSignalSpy triggered(dock.probe, &QAction::triggered);
    QTest::keyClick(dock.number, Qt::Key_P);
    QCOMPARE(triggered.count(), 1);
    QVERIFY(dock.number->hasFocus());
    // Digits still go to the field.
    dock.number->selectAll();
    QTest::keyClicks(dock.number, "0.25");
    QTest::keyClick(dock.number, Qt::Key_Return);
    QCOMPARE(dock.number->value(), 0.25);
    QCOMPARE(triggered.count(), 1);
}

QTEST_MAIN(TestFieldGuard)
#include "tst_fieldguard.moc"
