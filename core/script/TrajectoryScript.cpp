#include "script/TrajectoryScript.h"

#include "mesh/SurfaceRegion.h"
#include "mesh/SurfaceSamples.h"
#include "train/PressPoint.h"
#include "train/TrajectoryGenerator.h"

#include <QJSEngine>
#include <QJSValue>
#include <QObject>
#include <QStringList>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <thread>

namespace sf {
namespace {

// A press or slide after other moves first goes to its approach point in a
// straight line in this time.
constexpr double kTransitSeconds = 0.2;
constexpr long long kMaxScriptFrames = 10'000'000;

// The global functions, each calling the API object; kept in a file of their
// own so that an error's line is the user's.
const char* const kPrelude = R"(
function top() { return __api.top(); }
function sample(region, count, seed) { return __api.sample(region, count, seed === undefined ? 1 : seed); }
function press(point, depth, seconds) { __api.press(point, depth, seconds); }
function slide(point, depth, length, seconds, direction) { __api.slide(point, depth, length, seconds, direction === undefined ? null : direction); }
function moveTo(position, seconds) { __api.moveTo(position, seconds); }
function wait(seconds) { __api.wait(seconds); }
function emit(name, options) { __api.emitPath(name, options === undefined ? {} : options); }
function log(text) { __api.log(String(text)); }
)";

class ScriptApi : public QObject {
    Q_OBJECT
public:
    ScriptApi(QJSEngine& engine, const ScriptSetting& setting) : engine_(engine), setting_(setting) {}

    Q_INVOKABLE QJSValue top() {
        const PressPoint p = topPressPoint(*setting_.skin, setting_.up);
        return point(p.position, -p.inwardNormal);
    }
    Q_INVOKABLE QJSValue sample(const QJSValue& region, const QJSValue& count, const QJSValue& seed) {
        std::string why;
        const std::optional<SurfaceRegion> r = parseSurfaceRegion(region.toString().toStdString(), why);
        if (!r)
            return fail("sample: region '" + region.toString().toStdString() + "': " + why);
        const int n = whole(count, "sample: count", 1, int(kGridCount.maximum));
        const int s = whole(seed, "sample: seed", 0, 1 << 30);
        if (n < 0 || s < 0)
            return {};
        const std::vector<SurfacePoint> points =
            spreadPoints(*setting_.skin, regionTriangles(*setting_.skin, setting_.up, *r), n, std::uint64_t(s));
        if (points.empty())
            return fail("sample: region '" + region.toString().toStdString() + "' holds no skin");
        QJSValue list = engine_.newArray(uint(points.size()));
        for (std::size_t i = 0; i < points.size(); ++i)
            list.setProperty(quint32(i), point(points[i].position, points[i].normal));
        return list;
    }
    Q_INVOKABLE void press(const QJSValue& at, const QJSValue& depth, const QJSValue& seconds) {
        generated(GeneratedMove::Press, "press", at, depth, seconds, 0.0, QJSValue());
    }
    Q_INVOKABLE void slide(const QJSValue& at, const QJSValue& depth, const QJSValue& length, const QJSValue& seconds,
                           const QJSValue& direction) {
        const double l = number(length, "slide: length");
        if (std::isnan(l))
            return;
        generated(GeneratedMove::Slide, "slide", at, depth, seconds, l, direction);
    }
    Q_INVOKABLE void moveTo(const QJSValue& position, const QJSValue& seconds) {
        Eigen::Vector3d p;
        if (!vector(position, "moveTo: position", p))
            return;
        const int frames = framesOf(seconds, "moveTo: seconds");
        if (frames < 0)
            return;
        line(p, frames);
    }
    Q_INVOKABLE void wait(const QJSValue& seconds) {
        const int frames = framesOf(seconds, "wait: seconds");
        if (frames < 0)
            return;
        if (path_.empty()) {
            fail("wait: the tool is nowhere yet (start with moveTo, press or slide)");
            return;
        }
        if (room(frames))
            path_.insert(path_.end(), std::size_t(frames), path_.back());
    }
    Q_INVOKABLE void emitPath(const QJSValue& name, const QJSValue& options) {
        const std::string n = name.toString().toStdString();
        if (!name.isString() || n.empty() || n == "press" || n == "slide") {
            fail("emit: '" + n + "' cannot name a trajectory (a text other than press and slide)");
            return;
        }
        if (path_.size() < 2) {
            fail("emit: the path of '" + n + "' has " + std::to_string(path_.size()) + " poses; it needs two");
            return;
        }
        Trajectory t;
        t.name = n;
        t.frameSeconds = setting_.frameSeconds;
        t.toolRadius = setting_.toolRadius;
        t.poses = std::move(path_);
        t.role = options.property("test").toBool() ? TrajectoryRole::Test : TrajectoryRole::Training;
        t.source = TrajectorySource::Script;
        run.trajectories.push_back(std::move(t));
        path_.clear();
    }
    Q_INVOKABLE void log(const QString& text) { run.log.push_back(text.toStdString()); }

    ScriptRun run;

private:
    QJSValue fail(const std::string& message) {
        engine_.throwError(QJSValue::RangeError, QString::fromStdString(message));
        return {};
    }
    QJSValue point(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
        QJSValue o = engine_.newObject();
        o.setProperty("position", array(p));
        o.setProperty("normal", array(n));
        return o;
    }
    QJSValue array(const Eigen::Vector3d& v) {
        QJSValue a = engine_.newArray(3);
        for (quint32 i = 0; i < 3; ++i)
            a.setProperty(i, v[int(i)]);
        return a;
    }
    // NaN (and a thrown error) unless `v` is a finite number.
    double number(const QJSValue& v, const std::string& what) {
        const double x = v.isNumber() ? v.toNumber() : std::nan("");
        if (!std::isfinite(x)) {
            fail(what + " must be a number");
            return std::nan("");
        }
        return x;
    }
    int whole(const QJSValue& v, const std::string& what, int lo, int hi) {
        const double x = v.isNumber() ? v.toNumber() : std::nan("");
        if (!(x >= lo && x <= hi) || x != std::floor(x)) {
            fail(what + " must be a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
            return -1;
        }
        return int(x);
    }
    bool vector(const QJSValue& v, const std::string& what, Eigen::Vector3d& out) {
        const QJSValue a = v.isObject() && v.hasProperty("position") ? v.property("position") : v;
        if (!a.isArray() || a.property("length").toInt() != 3) {
            fail(what + " must be [x, y, z] or a point");
            return false;
        }
        for (quint32 i = 0; i < 3; ++i) {
            out[int(i)] = a.property(i).isNumber() ? a.property(i).toNumber() : std::nan("");
            if (!std::isfinite(out[int(i)])) {
                fail(what + " must hold three numbers");
                return false;
            }
        }
        return true;
    }
    int framesOf(const QJSValue& seconds, const std::string& what) {
        const double s = number(seconds, what);
        if (std::isnan(s))
            return -1;
        if (!(s >= 0.0) || s / setting_.frameSeconds > double(kMaxScriptFrames)) {
            fail(what + " must be at least 0 and at most " + std::to_string(kMaxScriptFrames) + " frames");
            return -1;
        }
        return int(std::lround(s / setting_.frameSeconds));
    }
    bool room(long long frames) {
        if (static_cast<long long>(path_.size()) + frames > kMaxScriptFrames) {
            fail("the path would be longer than " + std::to_string(kMaxScriptFrames) + " frames");
            return false;
        }
        return true;
    }
    void line(const Eigen::Vector3d& to, int frames) {
        if (!room(std::max(frames, 1)))
            return;
        if (path_.empty() || frames == 0) {
            ToolPose pose;
            pose.position = to;
            path_.push_back(pose);
            return;
        }
        const ToolPose from = path_.back();
        for (int k = 1; k <= frames; ++k) {
            ToolPose pose = from;
            pose.position = from.position + (to - from.position) * (double(k) / frames);
            path_.push_back(pose);
        }
    }
    void generated(GeneratedMove move, const std::string& what, const QJSValue& at, const QJSValue& depth,
                   const QJSValue& seconds, double length, const QJSValue& direction) {
        SurfacePoint point;
        if (!vector(at, what + ": point", point.position))
            return;
        if (!at.isObject() || !at.hasProperty("normal") || !vector(at.property("normal"), what + ": point's normal", point.normal) ||
            !(point.normal.norm() > 0.0)) {
            fail(what + ": the point must come from top() or sample(), with its normal");
            return;
        }
        point.normal.normalize();
        GeneratorSettings s;
        s.move = move;
        s.depthFraction = number(depth, what + ": depth");
        s.toolRadius = setting_.toolRadius;
        s.frameSeconds = setting_.frameSeconds;
        s.slideLength = move == GeneratedMove::Slide ? length : kSlideLength.defaultValue;
        const int frames = framesOf(seconds, what + ": seconds");
        if (std::isnan(s.depthFraction) || frames < 0)
            return;
        s.frames = frames;
        Eigen::Vector3d along = Eigen::Vector3d::Zero();
        if (!direction.isNull() && !direction.isUndefined() && !vector(direction, what + ": direction", along))
            return;
        Trajectory t;
        try {
            t = moveAt(*setting_.skin, point, s, along, what);
        } catch (const Error& e) {
            fail(what + ": " + e.what());
            return;
        }
        if (!path_.empty())
            line(t.poses.front().position, int(std::lround(kTransitSeconds / setting_.frameSeconds)));
        if (room(t.frameCount()))
            path_.insert(path_.end(), t.poses.begin(), t.poses.end());
    }

    QJSEngine& engine_;
    const ScriptSetting& setting_;
    std::vector<ToolPose> path_;
};

// Interrupts the engine unless stopped within the limit, or as soon as
// `cancel` is set (looked at every 50 ms).
class Watchdog {
public:
    Watchdog(QJSEngine& engine, double seconds, const std::atomic<bool>* cancel)
        : thread_([this, &engine, seconds, cancel] {
              const auto deadline =
                  std::chrono::steady_clock::now() +
                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
              std::unique_lock<std::mutex> lock(mutex_);
              while (!done_) {
                  const auto now = std::chrono::steady_clock::now();
                  if (cancel && cancel->load()) {
                      cancelled_ = true;
                      engine.setInterrupted(true);
                      return;
                  }
                  if (now >= deadline) {
                      fired_ = true;
                      engine.setInterrupted(true);
                      return;
                  }
                  stop_.wait_for(lock, std::min<std::chrono::steady_clock::duration>(
                                           deadline - now, std::chrono::milliseconds(50)));
              }
          }) {}
    ~Watchdog() {
        {
            std::lock_guard<std::mutex> lock(mutex_);
            done_ = true;
        }
        stop_.notify_all();
        thread_.join();
    }
    bool fired() {
        std::lock_guard<std::mutex> lock(mutex_);
        return fired_;
    }
    bool cancelled() {
        std::lock_guard<std::mutex> lock(mutex_);
        return cancelled_;
    }

private:
    std::mutex mutex_;
    std::condition_variable stop_;
    bool done_ = false, fired_ = false, cancelled_ = false;
    std::thread thread_;
};

// The user's line and column of an error: the first frame of the stack in
// the script's own file ("function:line:column:file").
void locate(const QStringList& trace, const QJSValue& error, const QString& file, int& line, int& column) {
    line = error.property("lineNumber").toInt();
    column = -1;
    for (const QString& frame : trace) {
        const QStringList parts = frame.split(':');
        if (parts.size() >= 4 && parts.mid(3).join(':').endsWith(file)) {
            line = parts[1].toInt();
            column = parts[2].toInt();
            return;
        }
    }
}

} // namespace

ScriptError::ScriptError(const std::string& file, int line, int column, const std::string& what)
    : Error(line > 0 ? file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what
                     : file + ": " + what),
      line_(line), column_(column) {}

ScriptRun runTrajectoryScript(const std::string& source, const std::string& fileName, const ScriptSetting& setting) {
    if (!setting.skin || setting.skin->empty())
        throw InvalidParameter("script", "there is no skin to run it on");
    if (!(setting.toolRadius > 0.0) || !(setting.frameSeconds > 0.0) || !(setting.timeLimitSeconds > 0.0))
        throw InvalidParameter("script", "the tool radius, frame time and time limit must be positive");
    QJSEngine engine;
    engine.installExtensions(QJSEngine::ConsoleExtension);
    ScriptApi api(engine, setting);
    engine.globalObject().setProperty("__api", engine.newQObject(&api));
    QJSEngine::setObjectOwnership(&api, QJSEngine::CppOwnership);
    engine.globalObject().setProperty("radius", setting.toolRadius);
    engine.globalObject().setProperty("frameTime", setting.frameSeconds);
    QJSValue up = engine.newArray(3);
    const Eigen::Vector3d u = upVector(setting.up);
    for (quint32 i = 0; i < 3; ++i)
        up.setProperty(i, u[int(i)]);
    engine.globalObject().setProperty("up", up);
    engine.evaluate(QString::fromLatin1(kPrelude), "stampforge-prelude.js");
    const QString file = QString::fromStdString(fileName);
    QStringList trace;
    QJSValue result;
    bool timedOut = false, cancelled = false;
    {
        Watchdog watchdog(engine, setting.timeLimitSeconds, setting.cancel);
        result = engine.evaluate(QString::fromStdString(source), file, 1, &trace);
        timedOut = watchdog.fired();
        cancelled = watchdog.cancelled();
    }
    if (cancelled)
        throw ScriptError(fileName, 0, 0, "cancelled");
    if (timedOut || engine.isInterrupted()) {
        // The engine does not say where it was stopped.
        char limit[32];
        std::snprintf(limit, sizeof limit, "%g", setting.timeLimitSeconds);
        throw ScriptError(fileName, 0, 0, std::string("interrupted: it ran longer than the time limit of ") + limit + " s");
    }
    if (result.isError()) {
        int line = 0, column = -1;
        locate(trace, result, file, line, column);
        // Runtime errors come without a column: the statement's first character then.
        if (column < 0) {
            const QStringList lines = QString::fromStdString(source).split('\n');
            column = 1;
            if (line >= 1 && line <= lines.size()) {
                const QString& text = lines[line - 1];
                while (column <= text.size() && text[column - 1].isSpace())
                    ++column;
            }
        }
        throw ScriptError(fileName, std::max(line, 1), column, result.toString().toStdString());
    }
    if (api.run.trajectories.empty())
        throw ScriptError(fileName, 0, 0, "it emitted no trajectory (call emit(name) after the moves)");
    return std::move(api.run);
}

} // namespace sf

#include "TrajectoryScript.moc"
