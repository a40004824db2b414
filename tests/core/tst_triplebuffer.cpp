// The frame hand-over between the simulation worker and the GUI: every frame the
// reader sees is whole (never half old, half new), frames arrive in order, the
// newest one always gets through, and nothing is allocated once the slots are sized.
#include "common/TripleBuffer.h"

#include <QtTest>

#include <atomic>
#include <thread>
#include <vector>

using namespace sf;

namespace {

struct Frame {
    std::vector<long> values; // every entry equals the frame's number
};

constexpr std::size_t kFrameSize = 4096;

} // namespace

class TestTripleBuffer : public QObject {
    Q_OBJECT

private slots:
    void nothingToTakeAtFirst();
    void takeReturnsTheNewestFrame();
    void concurrentFramesAreWholeAndInOrder();
};

void TestTripleBuffer::nothingToTakeAtFirst() {
    TripleBuffer<Frame> buffer;
    QVERIFY(!buffer.take());
}

void TestTripleBuffer::takeReturnsTheNewestFrame() {
    TripleBuffer<Frame> buffer;
    for (long n : {1L, 2L, 3L}) {
        buffer.writeSlot().values = {n};
        buffer.publish();
    }
    QVERIFY(buffer.take());
    QCOMPARE(buffer.readSlot().values.front(), 3L);
    QVERIFY(!buffer.take()); // nothing new since
    QCOMPARE(buffer.readSlot().values.front(), 3L);
    buffer.writeSlot().values = {4};
    buffer.publish();
    QVERIFY(buffer.take());
    QCOMPARE(buffer.readSlot().values.front(), 4L);
}

void TestTripleBuffer::concurrentFramesAreWholeAndInOrder() {
    TripleBuffer<Frame> buffer;
    buffer.forEachSlot([](Frame& f) { f.values.assign(kFrameSize, -1); });
    const long frames = 20000;
    std::atomic<bool> done{false};
    std::thread producer([&] {
        for (long n = 0; n < frames; ++n) {
            Frame& f = buffer.writeSlot();
            const long* before = f.values.data();
            std::fill(f.values.begin(), f.values.end(), n);
            if (f.values.data() != before)
                std::abort(); // the slot was reallocated
            buffer.publish();
        }
        done = true;
    });
    long last = -1, taken = 0, torn = 0, backwards = 0;
    auto check = [&] {
        const std::vector<long>& v = buffer.readSlot().values;
        if (std::any_of(v.begin(), v.end(), [&](long x) { return x != v.front(); }))
            ++torn;
        if (v.front() <= last)
            ++backwards;
        last = v.front();
        ++taken;
    };
    while (!done)
        if (buffer.take())
            check();
    producer.join();
    if (buffer.take())
        check();
    QCOMPARE(torn, 0L);
    QCOMPARE(backwards, 0L);
    QVERIFY(taken > 0);
    QCOMPARE(last, frames - 1); // the newest frame is never lost
}

QTEST_APPLESS_MAIN(TestTripleBuffer)
#include "tst_triplebuffer.moc"
