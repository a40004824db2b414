#pragma once
// Imports a mesh file for the GUI in a separate process: `stampforge-cli new`
// writes a project into a temporary file, which is then opened. Debian's assimp
// can abort, crash or hang on malformed files; here that costs the helper
// process only, and the user's open work stays as it was.

#include "project/Project.h"

#include <QObject>
#include <QProcess>
#include <QTemporaryDir>
#include <QTimer>

#include <memory>
#include <optional>

namespace sf::gui {

class MeshImportJob : public QObject {
    Q_OBJECT
public:
    explicit MeshImportJob(QObject* parent = nullptr);
    ~MeshImportJob() override;

    // The CLI executable used: $STAMPFORGE_CLI, else stampforge-cli next to this program.
    static QString cliPath();

    // `up`: the user's override of the up axis the file declares (nullopt: keep it).
    void start(const QString& meshPath, int timeoutMs, std::optional<UpAxis> up = std::nullopt);
    void cancel();
    bool isRunning() const;

signals:
    void finished(const sf::Project& project);
    // `message` is "FILE: reason", ready for a dialog.
    void failed(const QString& message);

private:
    void onProcessFinished(int exitCode, QProcess::ExitStatus status);
    void fail(const QString& reason);

    QProcess process_;
    QTimer watchdog_;
    std::unique_ptr<QTemporaryDir> scratch_;
    QString meshPath_;
    bool active_ = false;
};

} // namespace sf::gui
