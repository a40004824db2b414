#pragma once
// Runs the stampforge-cli built with the tests, as a user's shell would, and
// gives back its exit status, stdout (and its JSON, when it is JSON) and stderr.

#include <QCryptographicHash>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QStringList>

namespace sf::test {

struct CliResult {
    int exitCode; // -1: timed out, -2: crashed
    QByteArray out;
    QJsonObject json; // stdout parsed, empty unless --json
    QByteArray err;
};

inline CliResult runCli(const QStringList& args, int timeoutMs = 120000) {
    QProcess p;
    p.start(STAMPFORGE_BINARY_DIR "/bin/stampforge-cli", args);
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        return {-1, {}, {}, "timeout"};
    }
    const QByteArray out = p.readAllStandardOutput();
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -2, out,
            QJsonDocument::fromJson(out).object(), p.readAllStandardError()};
}

// A file's SHA-256: equal before and after means the command left it alone.
inline QByteArray fileDigest(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return {};
    return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256);
}

} // namespace sf::test
