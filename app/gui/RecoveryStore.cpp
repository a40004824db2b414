#include "RecoveryStore.h"

#include "common/Error.h"
#include "io/ProjectFile.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>
#include <QStandardPaths>

namespace sf::gui {
namespace {

QString baseOf(const QString& recoveryPath) {
    return recoveryPath.left(recoveryPath.size() - int(qstrlen(".sfproj")));
}

} // namespace

RecoveryStore::RecoveryStore(const QString& folder)
    : folder_(folder.isEmpty()
                  ? QStandardPaths::writableLocation(QStandardPaths::AppDataLocation) + "/recovery"
                  : folder) {
    QDir().mkpath(folder_);
    ownBase_ = folder_ + "/session-" + QString::number(QCoreApplication::applicationPid());
    lock_ = std::make_unique<QLockFile>(ownBase_ + ".lock");
    lock_->setStaleLockTime(0); // only a dead owner makes a lock stale, never its age
    lock_->tryLock(0);
}

RecoveryStore::~RecoveryStore() = default;

void RecoveryStore::save(const Project& project, const QString& originalPath) {
    saveProject(project, (ownBase_ + ".sfproj").toStdString());
    QSaveFile origin(ownBase_ + ".origin");
    if (origin.open(QIODevice::WriteOnly)) {
        origin.write(originalPath.toUtf8());
        origin.commit();
    }
}

void RecoveryStore::discard() {
    QFile::remove(ownBase_ + ".sfproj");
    QFile::remove(ownBase_ + ".origin");
}

bool RecoveryStore::hasOwnRecovery() const { return QFile::exists(ownBase_ + ".sfproj"); }

QStringList RecoveryStore::orphans() const {
    QStringList found;
    const QDir dir(folder_);
    for (const QString& name : dir.entryList({"session-*.sfproj"}, QDir::Files, QDir::Time)) {
        const QString path = dir.filePath(name);
        if (baseOf(path) == ownBase_)
            continue;
        QLockFile owner(baseOf(path) + ".lock");
        owner.setStaleLockTime(0);
        if (owner.tryLock(0)) { // nobody holds it: that session is gone
            owner.unlock();
            found << path;
        }
    }
    return found;
}

RecoveredProject RecoveryStore::load(const QString& recoveryPath) const {
    RecoveredProject r;
    r.project = loadProject(recoveryPath.toStdString());
    r.recoveryPath = recoveryPath;
    QFile origin(baseOf(recoveryPath) + ".origin");
    if (origin.open(QIODevice::ReadOnly))
        r.originalPath = QString::fromUtf8(origin.readAll());
    return r;
}

void RecoveryStore::remove(const QString& recoveryPath) const {
    QFile::remove(recoveryPath);
    QFile::remove(baseOf(recoveryPath) + ".origin");
    QFile::remove(baseOf(recoveryPath) + ".lock");
}

} // namespace sf::gui
