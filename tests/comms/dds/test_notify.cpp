// Reader::on_data: samples announced by Cyclone as they arrive, taken in the callback; a throwing
// callback; stop_notifications; and a publisher in another process (the receive-thread path).

#include <condition_variable>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <gtest/gtest.h>

#include "dds_test_environment.hpp"
#include "peer_publisher_process.hpp"
#include "sample_reports.hpp"
#include "sfc/dds/endpoint.hpp"

using namespace sfc;
using namespace std::chrono_literals;
using Report = idl::SuperquadricReport;

namespace {

const dds::QosOptions kKeepAll{.transient_local = false, .history_depth = 0};

// What the callback saw, shared with the test's thread.
struct Seen {
  std::mutex mutex;
  std::condition_variable changed;
  std::vector<std::uint64_t> sequences;
  int calls = 0;
  std::thread::id thread;

  void take_from(dds::Reader<Report>& reader, std::vector<dds::TakenSample<Report>>& out) {
    reader.take(out);
    const std::lock_guard lock(mutex);
    ++calls;
    thread = std::this_thread::get_id();
    for (const auto& s : out)
      if (s.value) sequences.push_back(s.value->sequence_number);
    changed.notify_all();
  }
  // Waits up to 5 s for `done` (called under the lock).
  template <class Done>
  bool wait_for(Done&& done) {
    std::unique_lock lock(mutex);
    return changed.wait_for(lock, 5s, [&] { return done(); });
  }
};

// A writer and a reader of one participant, matched.
class DdsNotifyInProcess : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(writer.wait_for_readers(1, 5s)); }

  dds::Participant participant{test::loopback_participant()};
  dds::Topic<Report> topic{participant};
  dds::Writer<Report> writer{participant, topic, {"operator"}, kKeepAll};
  dds::Reader<Report> reader{participant, topic, {"operator"}, kKeepAll};
};

}  // namespace

TEST_F(DdsNotifyInProcess, EverySampleIsAnnouncedAndTakenInTheCallback) {
  Seen seen;
  std::vector<dds::TakenSample<Report>> out;
  reader.on_data([&] { seen.take_from(reader, out); });
  for (std::uint64_t i = 1; i <= 5; ++i) writer.write(test::sample_report(i));
  ASSERT_TRUE(seen.wait_for([&] { return seen.sequences.size() == 5; }));
  EXPECT_EQ(seen.sequences, (std::vector<std::uint64_t>{1, 2, 3, 4, 5}));
  EXPECT_GE(seen.calls, 1);
  EXPECT_EQ(reader.notify_failures(), 0U);
  EXPECT_TRUE(reader.take().empty());   // the callback took everything
}

TEST_F(DdsNotifyInProcess, AThrowingCallbackIsCountedAndTheNextSampleStillArrives) {
  Seen seen;
  std::vector<dds::TakenSample<Report>> out;
  reader.on_data([&] {
    seen.take_from(reader, out);
    if (!out.empty() && out[0].value && out[0].value->sequence_number == 1) throw std::runtime_error("first");
  });
  writer.write(test::sample_report(1));
  ASSERT_TRUE(seen.wait_for([&] { return seen.sequences.size() == 1; }));
  writer.write(test::sample_report(2));
  ASSERT_TRUE(seen.wait_for([&] { return seen.sequences.size() == 2; }));
  EXPECT_EQ(seen.sequences, (std::vector<std::uint64_t>{1, 2}));
  EXPECT_EQ(reader.notify_failures(), 1U);
}

TEST_F(DdsNotifyInProcess, StopNotificationsEndsTheCallsAndSamplesStayTakeable) {
  Seen seen;
  std::vector<dds::TakenSample<Report>> out;
  int replaced_calls = 0;
  reader.on_data([&] { ++replaced_calls; });
  reader.on_data([&] { seen.take_from(reader, out); });   // replaces the first
  writer.write(test::sample_report(1));
  ASSERT_TRUE(seen.wait_for([&] { return seen.sequences.size() == 1; }));
  EXPECT_EQ(replaced_calls, 0);

  reader.stop_notifications();
  writer.write(test::sample_report(2));
  ASSERT_TRUE(reader.wait(5s));
  std::this_thread::sleep_for(100ms);
  {
    const std::lock_guard lock(seen.mutex);
    EXPECT_EQ(seen.calls, 1);
  }
  const auto taken = reader.take();
  ASSERT_EQ(taken.size(), 1U);
  ASSERT_TRUE(taken[0].value);
  EXPECT_EQ(taken[0].value->sequence_number, 2U);
}

TEST(DdsNotify, SamplesFromAnotherProcessAreAnnouncedOnCycloneThread) {
  dds::Participant participant(test::loopback_participant());
  dds::Topic<Report> topic(participant);
  dds::Reader<Report> reader(participant, topic, {"peer-notify"}, {.history_depth = 8});
  Seen seen;
  std::vector<dds::TakenSample<Report>> out;
  reader.on_data([&] { seen.take_from(reader, out); });

  bool all = false;
  {
    // The peer writes 1..3 (and serves them to a late match from its transient-local history).
    test::PeerPublisher peer({.partition = "peer-notify", .count = 3, .history_depth = 8});
    all = seen.wait_for([&] { return seen.sequences.size() >= 3; });
  }
  ASSERT_TRUE(all);
  EXPECT_EQ(seen.sequences, (std::vector<std::uint64_t>{1, 2, 3}));
  const std::lock_guard lock(seen.mutex);
  EXPECT_NE(seen.thread, std::this_thread::get_id());   // no thread of ours waited for them
}
