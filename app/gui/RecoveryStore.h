#pragma once
// Crash recovery: the GUI autosaves unsaved work to a recovery file of its own
// session, and the next start offers what a crashed session left behind. A
// session's files are guarded by a lock file that dies with its process.

#include "project/Project.h"

#include <QLockFile>
#include <QString>
#include <QStringList>

#include <memory>

namespace sf::gui {

struct RecoveredProject {
    Project project;
    QString originalPath;  // the .sfproj it was opened from, empty if never saved
    QString recoveryPath;
};

class RecoveryStore {
public:
    // `folder` empty: the application's data location /recovery.
    explicit RecoveryStore(const QString& folder = {});
    ~RecoveryStore();

    const QString& folder() const { return folder_; }
    // Writes this session's recovery file (atomically). Throws sf::Error.
    void save(const Project& project, const QString& originalPath);
    // Removes this session's recovery file: the work was saved or discarded.
    void discard();
    bool hasOwnRecovery() const;

    // Recovery files of sessions that are no longer running.
    QStringList orphans() const;
    // Throws sf::Error if the file cannot be read.
    RecoveredProject load(const QString& recoveryPath) const;
    void remove(const QString& recoveryPath) const;

private:
    QString folder_;
    QString ownBase_;  // folder/session-<pid>
    std::unique_ptr<QLockFile> lock_;
};

} // namespace sf::gui
