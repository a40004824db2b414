#include "mesh/IsolatedImport.h"

#include "common/Error.h"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <new>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace sf {
namespace {

// The child's answer on the pipe: a tag byte, then either an error message or
// the imported mesh, all as length-prefixed little-endian blobs.
enum : char { kOk = 'M', kFailed = 'E' };

class Writer {
public:
    void bytes(const void* data, std::size_t n) {
        const char* p = static_cast<const char*>(data);
        buffer_.insert(buffer_.end(), p, p + n);
    }
    void u64(std::uint64_t v) { bytes(&v, sizeof v); }
    void text(const std::string& s) {
        u64(s.size());
        bytes(s.data(), s.size());
    }
    const std::vector<char>& buffer() const { return buffer_; }

private:
    std::vector<char> buffer_;
};

class Reader {
public:
    explicit Reader(const std::vector<char>& data) : data_(data) {}
    void bytes(void* out, std::size_t n) {
        if (n > data_.size() - pos_)
            throw std::runtime_error("short message");
        std::memcpy(out, data_.data() + pos_, n);
        pos_ += n;
    }
    std::uint64_t u64() {
        std::uint64_t v;
        bytes(&v, sizeof v);
        return v;
    }
    std::string text() {
        std::string s(checkedCount(u64(), 1), '\0');
        bytes(s.data(), s.size());
        return s;
    }
    // A count of items of `itemSize` bytes that must fit in what is left.
    std::size_t checkedCount(std::uint64_t n, std::size_t itemSize) const {
        if (n > (data_.size() - pos_) / itemSize)
            throw std::runtime_error("bad count");
        return static_cast<std::size_t>(n);
    }

private:
    const std::vector<char>& data_;
    std::size_t pos_ = 0;
};

constexpr std::size_t RepairReport::*kReportFields[] = {
    &RepairReport::inputVertices,       &RepairReport::inputTriangles,
    &RepairReport::weldedVertices,      &RepairReport::degenerateTriangles,
    &RepairReport::duplicateTriangles,  &RepairReport::nonManifoldEdges,
    &RepairReport::flippedEdges,        &RepairReport::nonManifoldVertices,
    &RepairReport::splitVertices};
static_assert(sizeof(RepairReport) == std::size(kReportFields) * sizeof(std::size_t),
              "a RepairReport field is missing from kReportFields");

std::vector<char> encode(const ImportedMesh& m) {
    Writer w;
    w.text(m.format);
    for (auto field : kReportFields)
        w.u64(m.repair.*field);
    w.u64(m.mesh.positions.size());
    w.bytes(m.mesh.positions.data(), m.mesh.positions.size() * sizeof(Eigen::Vector3d));
    w.u64(m.mesh.triangles.size());
    w.bytes(m.mesh.triangles.data(), m.mesh.triangles.size() * sizeof(std::array<int, 3>));
    return w.buffer();
}

ImportedMesh decode(Reader& r) {
    ImportedMesh m;
    m.format = r.text();
    for (auto field : kReportFields)
        m.repair.*field = r.u64();
    m.mesh.positions.resize(r.checkedCount(r.u64(), sizeof(Eigen::Vector3d)));
    r.bytes(m.mesh.positions.data(), m.mesh.positions.size() * sizeof(Eigen::Vector3d));
    m.mesh.triangles.resize(r.checkedCount(r.u64(), sizeof(std::array<int, 3>)));
    r.bytes(m.mesh.triangles.data(), m.mesh.triangles.size() * sizeof(std::array<int, 3>));
    for (const auto& t : m.mesh.triangles)
        for (int v : t)
            if (v < 0 || static_cast<std::size_t>(v) >= m.mesh.positions.size())
                throw std::runtime_error("bad index");
    return m;
}

void writeAll(int fd, const std::vector<char>& data) {
    std::size_t done = 0;
    while (done < data.size()) {
        const ssize_t n = ::write(fd, data.data() + done, data.size() - done);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return;
        done += static_cast<std::size_t>(n);
    }
}

[[noreturn]] void runChild(const std::string& path, const ImportLimits& limits, int fd) {
    // The parent's crash handlers (a test framework's, say) must not run here:
    // a crash of the importer is an answer, reported by the parent.
    for (int sig : {SIGABRT, SIGSEGV, SIGBUS, SIGFPE, SIGILL})
        std::signal(sig, SIG_DFL);
#if !defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer reserves terabytes of address space, so no limit there.
    const rlimit memory{limits.memoryBytes, limits.memoryBytes};
    ::setrlimit(RLIMIT_AS, &memory);
#endif
    std::vector<char> message;
    try {
        message = encode(importMesh(path));
        message.insert(message.begin(), kOk);
    } catch (const ImportError& e) {
        Writer w;
        w.text(e.reason());
        message = w.buffer();
        message.insert(message.begin(), kFailed);
    } catch (const std::bad_alloc&) {
        Writer w;
        w.text("the importer ran out of memory (limit " +
               std::to_string(limits.memoryBytes >> 20) + " MiB)");
        message = w.buffer();
        message.insert(message.begin(), kFailed);
    } catch (const std::exception& e) {
        Writer w;
        w.text(std::string("the importer failed on this file (") + e.what() + ")");
        message = w.buffer();
        message.insert(message.begin(), kFailed);
    }
    writeAll(fd, message);
    ::close(fd);
    ::_exit(0); // no atexit handlers, no flushing of the parent's stdio buffers
}

// Reads until EOF or the deadline; returns false on timeout.
bool readUntilEof(int fd, std::vector<char>& out, int timeoutMs) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    char chunk[65536];
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        if (left.count() <= 0)
            return false;
        pollfd p{fd, POLLIN, 0};
        const int ready = ::poll(&p, 1, static_cast<int>(left.count()));
        if (ready < 0 && errno == EINTR)
            continue;
        if (ready <= 0)
            return false;
        const ssize_t n = ::read(fd, chunk, sizeof chunk);
        if (n < 0 && errno == EINTR)
            continue;
        if (n <= 0)
            return true;
        out.insert(out.end(), chunk, chunk + n);
    }
}

std::string describeDeath(int status) {
    if (WIFSIGNALED(status)) {
        const int sig = WTERMSIG(status);
        const char* name = sigabbrev_np(sig);
        return "the importer failed on this file (it crashed with signal " + std::to_string(sig) +
               (name ? std::string(", SIG") + name : std::string()) + ")";
    }
    return "the importer failed on this file (it exited with status " +
           std::to_string(WEXITSTATUS(status)) + " without an answer)";
}

std::string secondsText(int ms) {
    char text[32];
    std::snprintf(text, sizeof text, "%.1f s", ms / 1000.0);
    return text;
}

} // namespace

ImportedMesh importMeshIsolated(const std::string& path, const ImportLimits& limits) {
    int fds[2];
    if (::pipe(fds) != 0)
        throw ImportError(path, std::string("cannot start the importer: ") + std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) {
        ::close(fds[0]);
        ::close(fds[1]);
        throw ImportError(path, std::string("cannot start the importer: ") + std::strerror(errno));
    }
    if (pid == 0) {
        ::close(fds[0]);
        runChild(path, limits, fds[1]);
    }
    ::close(fds[1]);
    std::vector<char> message;
    const bool finished = readUntilEof(fds[0], message, limits.timeoutMs);
    ::close(fds[0]);
    if (!finished)
        ::kill(pid, SIGKILL);
    int status = 0;
    while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    if (!finished)
        throw ImportError(path, "the importer failed on this file (no answer within " +
                                    secondsText(limits.timeoutMs) + ", stopped)");
    if (message.empty() || !(WIFEXITED(status) && WEXITSTATUS(status) == 0))
        throw ImportError(path, describeDeath(status));
    try {
        Reader reader(message);
        char tag;
        reader.bytes(&tag, 1);
        if (tag == kFailed)
            throw ImportError(path, reader.text());
        return decode(reader);
    } catch (const ImportError&) {
        throw;
    } catch (const std::runtime_error&) {
        throw ImportError(path, "the importer failed on this file (garbled answer)");
    }
}

} // namespace sf
