// SPDX-License-Identifier: GPL-3.0-or-later
// The one harness of the CLI tests: run rehabctl and collect its exit code and output, a devsim, a run in the background.
#pragma once

#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QProcessEnvironment>
#include <QString>
#include <QStringList>
#include <QTest>

namespace rehab::test {

inline QString rehabctlPath()
{
    return QStringLiteral(REHAB_BIN_DIR "/rehabctl");
}

/// One finished rehabctl run; exitCode -1 when it crashed or did not finish in time.
struct CliRun {
    int exitCode = -1;
    QByteArray out;
    QByteArray err;
    QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
};

/// Runs rehabctl with args; env replaces the environment when given (start from QProcessEnvironment::systemEnvironment()).
inline CliRun runRehabctl(const QStringList &args, int timeoutMs = 60000, const QProcessEnvironment &env = {})
{
    QProcess p;
    if (!env.isEmpty())
        p.setProcessEnvironment(env);
    p.start(rehabctlPath(), args);
    CliRun r;
    if (!p.waitForFinished(timeoutMs)) {
        p.kill();
        p.waitForFinished();
        r.err = "timeout";
        return r;
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = p.readAllStandardOutput();
    r.err = p.readAllStandardError();
    return r;
}

/// `rehabctl devsim DEVICE ARGS...` (ARGS include --link LINK); start() returns once the link exists.
struct Devsim {
    explicit Devsim(QString device = QStringLiteral("pic18f4520"))
        : m_device(std::move(device))
    {
    }
    QProcess p;
    bool start(const QStringList &args, const QString &link)
    {
        if (QFileInfo(link).isSymLink())
            QFile::remove(link); // a stale link of an earlier run
        p.start(rehabctlPath(), QStringList{QStringLiteral("devsim"), m_device} + args);
        if (!p.waitForStarted(5000))
            return false;
        for (int i = 0; i < 150 && !QFileInfo(link).isSymLink(); ++i)
            QTest::qWait(20);
        return QFileInfo(link).isSymLink();
    }
    /// Terminates it; true when it ended cleanly with exit code 0.
    bool stop()
    {
        if (p.state() == QProcess::NotRunning)
            return p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
        p.terminate();
        if (!p.waitForFinished(5000)) {
            p.kill();
            p.waitForFinished();
            return false;
        }
        return p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
    }
    ~Devsim()
    {
        if (p.state() != QProcess::NotRunning) {
            p.kill();
            p.waitForFinished();
        }
    }
    Devsim(const Devsim &) = delete;
    Devsim &operator=(const Devsim &) = delete;

private:
    QString m_device;
};

/// A rehabctl run in the background, its output collected while the test drives the virtual boards.
struct Background {
    QProcess p;
    QByteArray out, err;
    explicit Background(const QStringList &args) { p.start(rehabctlPath(), args); }
    bool errContains(const char *s)
    {
        err += p.readAllStandardError();
        out += p.readAllStandardOutput();
        return err.contains(s);
    }
    int finish(int timeoutMs = 30000)
    {
        if (!p.waitForFinished(timeoutMs))
            p.kill();
        p.waitForFinished();
        out += p.readAllStandardOutput();
        err += p.readAllStandardError();
        return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    }
    QJsonObject json() const { return QJsonDocument::fromJson(out).object(); }
    ~Background() { finish(1000); }
    Background(const Background &) = delete;
    Background &operator=(const Background &) = delete;
};

} // namespace rehab::test
