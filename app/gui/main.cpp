// stampforge: the authoring window.
//   stampforge [PROJECT.sfproj | MESH]
//   stampforge --screenshot OUT.png [PROJECT | MESH]   render the window, save, exit
#include "MainWindow.h"

#include "viewport/Viewport.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QTimer>

#include <cstdio>
#include <exception>

namespace {

// Waits until the import (if any) is done and a few frames were drawn.
int takeScreenshot(sf::gui::MainWindow& window, const QString& out, bool importing) {
    window.resize(1280, 800);
    window.show();
    if (importing) {
        QEventLoop loop;
        QObject::connect(&window, &sf::gui::MainWindow::importFinished, &loop, &QEventLoop::quit);
        loop.exec();
    }
    QElapsedTimer settle;
    settle.start();
    while (settle.elapsed() < 500)
        QApplication::processEvents(QEventLoop::AllEvents, 50);
    if (!window.grab().save(out)) {
        std::fprintf(stderr, "error: %s: cannot write the screenshot\n", qPrintable(out));
        return 2;
    }
    if (!window.lastError().isEmpty()) {
        std::fprintf(stderr, "error: %s\n", qPrintable(window.lastError()));
        return 2;
    }
    return 0;
}

} // namespace

int main(int argc, char** argv) {
    sf::widgets::Viewport::prepareSurfaceFormat(); // before the QApplication exists
    QApplication app(argc, argv);
    QApplication::setApplicationName("StampForge");
    QApplication::setOrganizationName("StampForge");
    QApplication::setApplicationVersion(STAMPFORGE_VERSION);
    try {
        QCommandLineParser parser;
        parser.setApplicationDescription("StampForge: data-driven deformation detail authoring");
        parser.addHelpOption();
        parser.addVersionOption();
        const QCommandLineOption screenshot(
            "screenshot", "Render the window after loading, save it to FILE and exit.", "FILE");
        parser.addOption(screenshot);
        parser.addPositionalArgument("file", "A project (.sfproj) or a mesh file to open.");
        parser.process(app);

        sf::gui::MainWindow window;
        const bool shot = parser.isSet(screenshot);
        window.setInteractive(!shot);
        const QStringList files = parser.positionalArguments();
        bool importing = false;
        if (!files.isEmpty()) {
            importing = !files.first().endsWith(".sfproj", Qt::CaseInsensitive);
            window.openPath(files.first());
        }
        if (shot)
            return takeScreenshot(window, parser.value(screenshot), importing);
        window.show();
        QTimer::singleShot(0, &window, &sf::gui::MainWindow::offerRecovery);
        return app.exec();
    } catch (const std::exception& e) {
        std::fprintf(stderr, "error: internal: %s\n", e.what());
        return 1;
    }
}
