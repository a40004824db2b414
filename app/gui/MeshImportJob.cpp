#include "MeshImportJob.h"

#include "common/Error.h"
#include "io/ProjectFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>

namespace sf::gui {

MeshImportJob::MeshImportJob(QObject* parent) : QObject(parent) {
    watchdog_.setSingleShot(true);
    connect(&watchdog_, &QTimer::timeout, this, [this] {
        process_.kill();
        fail(tr("the importer failed on this file (no answer in time, stopped)"));
    });
    connect(&process_, &QProcess::finished, this, &MeshImportJob::onProcessFinished);
    connect(&process_, &QProcess::errorOccurred, this, [this](QProcess::ProcessError error) {
        if (error == QProcess::FailedToStart)
            fail(tr("cannot start the importer %1 (%2)").arg(cliPath(), process_.errorString()));
    });
}

MeshImportJob::~MeshImportJob() {
    if (process_.state() != QProcess::NotRunning) {
        process_.kill();
        process_.waitForFinished(2000);
    }
}

QString MeshImportJob::cliPath() {
    // STAMPFORGE_CLI lets tests (whose executables live elsewhere) point at it.
    return qEnvironmentVariable(
        "STAMPFORGE_CLI", QDir(QCoreApplication::applicationDirPath()).filePath("stampforge-cli"));
}

bool MeshImportJob::isRunning() const { return active_; }

void MeshImportJob::start(const QString& meshPath, int timeoutMs, std::optional<UpAxis> up) {
    meshPath_ = meshPath;
    active_ = true;
    scratch_ = std::make_unique<QTemporaryDir>();
    const QString out = scratch_->filePath("import.sfproj");
    const QString seconds = QString::number(timeoutMs / 1000.0);
    QStringList args = {"new", out, "--mesh", meshPath, "--force", "--quiet",
                        "--import-timeout", seconds,
                        "--name", QFileInfo(meshPath).completeBaseName()};
    if (up)
        args << "--up" << QString::fromStdString(formatUpAxis(*up));
    process_.start(cliPath(), args);
    watchdog_.start(timeoutMs + 5000); // the CLI enforces the limit; this is the backstop
}

void MeshImportJob::cancel() {
    if (!active_)
        return;
    active_ = false;
    watchdog_.stop();
    process_.kill();
    process_.waitForFinished(2000);
    scratch_.reset();
}

void MeshImportJob::onProcessFinished(int exitCode, QProcess::ExitStatus status) {
    if (!active_)
        return; // already reported (timeout) or cancelled
    watchdog_.stop();
    if (status != QProcess::NormalExit || exitCode != 0) {
        QString reason = QString::fromUtf8(process_.readAllStandardError()).trimmed();
        const QString prefix = "error: " + meshPath_ + ": ";
        if (reason.startsWith(prefix))
            reason = reason.mid(prefix.size());
        else if (reason.startsWith("error: "))
            reason = reason.mid(7);
        if (reason.isEmpty())
            reason = tr("the importer failed on this file (exit status %1)").arg(exitCode);
        fail(reason);
        return;
    }
    try {
        const Project project = loadProject(scratch_->filePath("import.sfproj").toStdString());
        active_ = false;
        scratch_.reset();
        emit finished(project);
    } catch (const Error& e) {
        fail(tr("the importer's result could not be read (%1)").arg(e.what()));
    }
}

void MeshImportJob::fail(const QString& reason) {
    if (!active_)
        return;
    active_ = false;
    watchdog_.stop();
    scratch_.reset();
    emit failed(meshPath_ + ": " + reason);
}

} // namespace sf::gui
