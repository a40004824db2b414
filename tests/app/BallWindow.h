#pragma once
// The window of the training stages' GUI tests: a 5 cm ball held at its
// bottom, 4 coarse cells across, the accurate grid twice as fine and a 15 mm
// probe (as the trainer's own test), saved in a folder and opened in a fresh
// main window that asks nothing (setInteractive(false)).

#include "../core/ShapeFixtures.h"
#include "../core/TrainingFixtures.h"

#include "MainWindow.h"

#include "io/ProjectFile.h"

#include <QDir>
#include <QtTest>

#include <memory>

namespace sf::test {

inline Project heldBall() {
    Project p = heldProject(icosphere(2, 0.05), 4);
    p.name = "ball";
    p.probe.radius = 0.015;
    return p;
}

// Null if the window did not show or the project did not open.
inline std::unique_ptr<gui::MainWindow> ballWindow(const QString& folder) {
    auto window = std::make_unique<gui::MainWindow>();
    window->setInteractive(false);
    window->resize(1200, 800);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get()))
        return nullptr;
    const QString path = QDir(folder).filePath("ball.sfproj");
    saveProject(heldBall(), path.toStdString());
    if (!window->openProject(path))
        return nullptr;
    return window;
}

} // namespace sf::test
