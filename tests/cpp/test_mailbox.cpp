// SpscMailbox (antisway/rt/mailbox.hpp): single-threaded semantics (FIFO, full, empty,
// wrap-around, pop_latest), no heap allocation in push / pop / pop_latest, and two-thread stress
// tests (one producer, one consumer) that check every value arrives exactly once and in order, or,
// with pop_latest, as a strictly increasing subsequence ending with the last value. Every loop is
// bounded: a stress test gives up with a failure after kTimeLimit of wall time. `make test-tsan`
// runs these tests under ThreadSanitizer.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <thread>
#include <type_traits>

#include "alloc_counter.hpp"
#include "antisway/rt/mailbox.hpp"

namespace antisway {
namespace {

using rt::SpscMailbox;
using Clock = std::chrono::steady_clock;

// What an HMI thread would send to the control thread.
struct Goal {
  double x = 0.0, y = 0.0, rope = 0.0;
  std::uint32_t seq = 0;
};

static_assert(std::is_trivially_copyable_v<Goal>);
static_assert(SpscMailbox<Goal, 8>::capacity() == 8);
static_assert(SpscMailbox<int, 2>::capacity() == 2);
static_assert(alignof(SpscMailbox<char, 2>) >= 64, "indices on their own cache lines");
static_assert(std::is_nothrow_default_constructible_v<SpscMailbox<Goal, 8>>);
static_assert(!std::is_copy_constructible_v<SpscMailbox<Goal, 8>>);
static_assert(noexcept(std::declval<SpscMailbox<Goal, 8>&>().push(std::declval<const Goal&>())));
static_assert(noexcept(std::declval<SpscMailbox<Goal, 8>&>().pop(std::declval<Goal&>())));
static_assert(noexcept(std::declval<SpscMailbox<Goal, 8>&>().pop_latest(std::declval<Goal&>())));
static_assert(noexcept(std::declval<const SpscMailbox<Goal, 8>&>().size_approx()));
static_assert(noexcept(std::declval<const SpscMailbox<Goal, 8>&>().dropped()));
static_assert(noexcept(std::declval<const SpscMailbox<Goal, 8>&>().superseded()));

Goal goal(std::uint32_t seq) { return Goal{0.5 * seq, -0.25 * seq, 1.0 + seq, seq}; }

// ---------------------------------------------------------------- single thread

TEST(Mailbox, StartsEmpty) {
  SpscMailbox<Goal, 4> box;
  EXPECT_EQ(box.size_approx(), 0u);
  EXPECT_EQ(box.dropped(), 0u);
  EXPECT_EQ(box.superseded(), 0u);
  Goal g = goal(77);
  EXPECT_FALSE(box.pop(g));
  EXPECT_EQ(g.seq, 77u);  // untouched
  EXPECT_FALSE(box.pop_latest(g));
  EXPECT_EQ(g.seq, 77u);
  EXPECT_EQ(box.superseded(), 0u);
}

TEST(Mailbox, FifoOrder) {
  SpscMailbox<Goal, 8> box;
  for (std::uint32_t i = 1; i <= 5; ++i) ASSERT_TRUE(box.push(goal(i)));
  EXPECT_EQ(box.size_approx(), 5u);
  for (std::uint32_t i = 1; i <= 5; ++i) {
    Goal g;
    ASSERT_TRUE(box.pop(g));
    EXPECT_EQ(g.seq, i);
    EXPECT_DOUBLE_EQ(g.x, 0.5 * i);
    EXPECT_DOUBLE_EQ(g.y, -0.25 * i);
    EXPECT_DOUBLE_EQ(g.rope, 1.0 + i);
    EXPECT_EQ(box.size_approx(), 5u - i);
  }
  Goal g;
  EXPECT_FALSE(box.pop(g));
  EXPECT_EQ(box.dropped(), 0u);
}

TEST(Mailbox, FullRefusesAndCountsDropped) {
  SpscMailbox<int, 4> box;
  for (int i = 1; i <= 4; ++i) ASSERT_TRUE(box.push(i));  // all Capacity slots usable
  EXPECT_EQ(box.size_approx(), 4u);
  EXPECT_FALSE(box.push(5));
  EXPECT_FALSE(box.push(6));
  EXPECT_EQ(box.dropped(), 2u);
  EXPECT_EQ(box.size_approx(), 4u);
  int v = 0;
  ASSERT_TRUE(box.pop(v));
  EXPECT_EQ(v, 1);
  EXPECT_TRUE(box.push(7));  // room again
  EXPECT_FALSE(box.push(8));
  EXPECT_EQ(box.dropped(), 3u);
  for (int expected : {2, 3, 4, 7}) {  // the refused items were not stored
    ASSERT_TRUE(box.pop(v));
    EXPECT_EQ(v, expected);
  }
  EXPECT_FALSE(box.pop(v));
  EXPECT_EQ(box.dropped(), 3u);
}

TEST(Mailbox, WrapsAroundManyTimes) {
  SpscMailbox<std::uint32_t, 4> box;
  std::uint32_t next_in = 0, next_out = 0;
  for (int round = 0; round < 20000; ++round) {
    const int fill = round % 5;  // 0..4 items: empty, partial and full passes, every phase
    for (int k = 0; k < fill; ++k) ASSERT_TRUE(box.push(next_in++));
    if (fill == 4) {
      ASSERT_FALSE(box.push(0xdeadbeef));
    }
    ASSERT_EQ(box.size_approx(), static_cast<std::size_t>(fill));
    for (int k = 0; k < fill; ++k) {
      std::uint32_t v = 0;
      ASSERT_TRUE(box.pop(v));
      ASSERT_EQ(v, next_out++);
    }
    std::uint32_t v = 0;
    ASSERT_FALSE(box.pop(v));
  }
  EXPECT_EQ(next_in, next_out);
  EXPECT_EQ(next_in, 40000u);  // the indices went 10^4 times round the 4 slots
  EXPECT_EQ(box.dropped(), 4000u);
}

TEST(Mailbox, WrapsAroundWithStaggeredIndices) {
  SpscMailbox<std::uint32_t, 8> box;
  std::uint32_t next_in = 0, next_out = 0;
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(box.push(next_in++));  // keep 3..7 items in flight
  for (int round = 0; round < 50000; ++round) {
    const int in = 1 + round % 3;
    for (int k = 0; k < in && box.size_approx() < box.capacity(); ++k) ASSERT_TRUE(box.push(next_in++));
    while (box.size_approx() > 3) {
      std::uint32_t v = 0;
      ASSERT_TRUE(box.pop(v));
      ASSERT_EQ(v, next_out++);
    }
  }
  std::uint32_t v = 0;
  while (box.pop(v)) ASSERT_EQ(v, next_out++);
  EXPECT_EQ(next_in, next_out);
  EXPECT_EQ(box.dropped(), 0u);
}

TEST(Mailbox, PopLatestReturnsNewestAndCountsSuperseded) {
  SpscMailbox<Goal, 8> box;
  for (std::uint32_t i = 1; i <= 3; ++i) ASSERT_TRUE(box.push(goal(i)));
  Goal g;
  ASSERT_TRUE(box.pop_latest(g));
  EXPECT_EQ(g.seq, 3u);
  EXPECT_DOUBLE_EQ(g.rope, 4.0);
  EXPECT_EQ(box.superseded(), 2u);
  EXPECT_EQ(box.size_approx(), 0u);
  EXPECT_FALSE(box.pop_latest(g));
  EXPECT_EQ(g.seq, 3u);

  ASSERT_TRUE(box.push(goal(4)));  // a single waiting item supersedes nothing
  ASSERT_TRUE(box.pop_latest(g));
  EXPECT_EQ(g.seq, 4u);
  EXPECT_EQ(box.superseded(), 2u);

  for (std::uint32_t i = 5; i <= 12; ++i) ASSERT_TRUE(box.push(goal(i)));  // full
  EXPECT_FALSE(box.push(goal(13)));
  EXPECT_EQ(box.dropped(), 1u);
  ASSERT_TRUE(box.pop_latest(g));
  EXPECT_EQ(g.seq, 12u);  // the newest stored one; 13 was refused, not stored
  EXPECT_EQ(box.superseded(), 2u + 7u);

  // Mixed with pop(): pop_latest takes what is left after the FIFO reads.
  for (std::uint32_t i = 20; i <= 25; ++i) ASSERT_TRUE(box.push(goal(i)));
  ASSERT_TRUE(box.pop(g));
  EXPECT_EQ(g.seq, 20u);
  ASSERT_TRUE(box.pop_latest(g));
  EXPECT_EQ(g.seq, 25u);
  EXPECT_EQ(box.superseded(), 9u + 4u);
  EXPECT_FALSE(box.pop(g));
}

TEST(Mailbox, PopLatestAcrossTheWrap) {
  SpscMailbox<std::uint32_t, 4> box;
  std::uint32_t next = 0;
  std::size_t superseded = 0;
  for (int round = 0; round < 10000; ++round) {
    const std::uint32_t fill = 1 + round % 4;
    for (std::uint32_t k = 0; k < fill; ++k) ASSERT_TRUE(box.push(next++));
    std::uint32_t v = 0;
    ASSERT_TRUE(box.pop_latest(v));
    ASSERT_EQ(v, next - 1);
    superseded += fill - 1;
    ASSERT_EQ(box.superseded(), superseded);
  }
}

// Allocation-free: counted by the operator new / malloc replacements of test_no_alloc.cpp
// (through alloc_counter.hpp); under a sanitizer only operator new is counted.
TEST(Mailbox, PushAndPopDoNotAllocate) {
  SpscMailbox<Goal, 16> box;
  std::uint64_t sum = 0;
  const test_support::AllocationCounter count;
  for (std::uint32_t i = 0; i < 100000; ++i) {
    Goal g;
    switch (i % 4) {
      case 0:  // fill past full, drain with pop
        for (std::uint32_t k = 0; k < 20; ++k) box.push(goal(i + k));
        while (box.pop(g)) sum += g.seq;
        break;
      case 1:  // a few, then pop_latest
        for (std::uint32_t k = 0; k < 5; ++k) box.push(goal(i + k));
        if (box.pop_latest(g)) sum += g.seq;
        break;
      default:  // one in, one out, and pops from the empty mailbox
        box.push(goal(i));
        if (box.pop(g)) sum += g.seq;
        box.pop(g);
        box.pop_latest(g);
        sum += box.size_approx();
    }
  }
  const std::uint64_t allocations = count.count();
  std::printf("[ alloc ] SpscMailbox 10^5 rounds of push / pop / pop_latest (dropped %zu, superseded %zu): "
              "%llu allocations\n",
              box.dropped(), box.superseded(), static_cast<unsigned long long>(allocations));
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(box.dropped(), 25000u * 4u);
  EXPECT_EQ(box.superseded(), 25000u * 4u);
  EXPECT_GT(sum, 0u);
}

// ---------------------------------------------------------------- two threads

constexpr std::uint64_t kStressN = 200000;
// A hang guard, not a speed target: unloaded the stress tests take well under a second, but on a
// shared 2-core machine at load 17 one had passed only a third of its values after 10 s, and
// TSan is slower still.
constexpr auto kTimeLimit = std::chrono::seconds(180);

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The producer of both stress tests: pushes 1..n in order, retrying while the mailbox is full
// (yielding now and then), until done or `give_up` or the deadline. Counts its refused pushes.
template <class Box>
struct Producer {
  Box& box;
  std::uint64_t n;
  Clock::time_point deadline;
  std::atomic<bool>& give_up;
  std::uint64_t refused = 0;
  std::uint64_t pushed = 0;
  bool timed_out = false;

  void operator()() {
    std::uint64_t v = 1;
    while (v <= n) {
      if (box.push(v)) {
        pushed = v++;
        continue;
      }
      ++refused;
      if (give_up.load(std::memory_order_relaxed)) return;
      if (Clock::now() > deadline) {
        timed_out = true;
        give_up.store(true, std::memory_order_relaxed);
        return;
      }
      if (refused % 16 == 0) std::this_thread::yield();  // mostly spin: more real contention
    }
  }
};

TEST(MailboxStress, FifoSeesEveryValueOnceInOrder) {
  SpscMailbox<std::uint64_t, 64> box;
  std::atomic<bool> give_up{false};
  const Clock::time_point t0 = Clock::now();
  const Clock::time_point deadline = t0 + kTimeLimit;
  Producer<decltype(box)> producer{box, kStressN, deadline, give_up};
  std::thread producer_thread(std::ref(producer));

  // Consumer (this thread): must receive 1, 2, ..., N.
  std::uint64_t expected = 1, empty_polls = 0, wrong_value = 0;
  bool timed_out = false;
  while (expected <= kStressN) {
    std::uint64_t v = 0;
    if (box.pop(v)) {
      if (v != expected) {
        wrong_value = v;
        give_up.store(true, std::memory_order_relaxed);
        break;
      }
      ++expected;
      continue;
    }
    ++empty_polls;
    if (give_up.load(std::memory_order_relaxed)) break;
    if (Clock::now() > deadline) {
      timed_out = true;
      give_up.store(true, std::memory_order_relaxed);
      break;
    }
    if (empty_polls % 16 == 0) std::this_thread::yield();
  }
  producer_thread.join();
  const double wall = seconds_since(t0);
  std::printf("[ stress ] SpscMailbox<uint64, 64> FIFO, N = %llu: %.3f s wall, %llu pushes refused (full), "
              "%llu empty polls\n",
              static_cast<unsigned long long>(kStressN), wall, static_cast<unsigned long long>(producer.refused),
              static_cast<unsigned long long>(empty_polls));

  EXPECT_FALSE(timed_out || producer.timed_out) << "gave up after " << wall << " s at value " << expected;
  EXPECT_EQ(wrong_value, 0u) << "expected " << expected << ", got " << wrong_value;
  EXPECT_EQ(expected, kStressN + 1);
  EXPECT_EQ(producer.pushed, kStressN);
  EXPECT_EQ(box.dropped(), producer.refused);  // every refused push was counted
  EXPECT_EQ(box.superseded(), 0u);
  std::uint64_t v = 0;
  EXPECT_FALSE(box.pop(v)) << "extra value " << v;
  EXPECT_EQ(box.size_approx(), 0u);
}

TEST(MailboxStress, PopLatestSeesIncreasingValuesEndingWithN) {
  SpscMailbox<std::uint64_t, 16> box;
  std::atomic<bool> give_up{false};
  const Clock::time_point t0 = Clock::now();
  const Clock::time_point deadline = t0 + kTimeLimit;
  Producer<decltype(box)> producer{box, kStressN, deadline, give_up};
  std::thread producer_thread(std::ref(producer));

  // Consumer (this thread), like a control loop doing a little work per cycle: every value it
  // gets must exceed the previous one, and the last one must be N.
  std::uint64_t last = 0, received = 0, empty_polls = 0, wrong_value = 0;
  bool timed_out = false;
  volatile std::uint64_t work = 0;
  while (last < kStressN) {
    std::uint64_t v = 0;
    if (box.pop_latest(v)) {
      if (v <= last || v > kStressN) {
        wrong_value = v;
        give_up.store(true, std::memory_order_relaxed);
        break;
      }
      last = v;
      ++received;
      for (int k = 0; k < 64; ++k) work = work + 1;  // lets items pile up now and then
      continue;
    }
    ++empty_polls;
    if (give_up.load(std::memory_order_relaxed)) break;
    if (Clock::now() > deadline) {
      timed_out = true;
      give_up.store(true, std::memory_order_relaxed);
      break;
    }
    if (empty_polls % 16 == 0) std::this_thread::yield();
  }
  producer_thread.join();
  const double wall = seconds_since(t0);
  std::printf("[ stress ] SpscMailbox<uint64, 16> pop_latest, N = %llu: %.3f s wall, %llu received, "
              "%zu superseded, %llu pushes refused (full), %llu empty polls\n",
              static_cast<unsigned long long>(kStressN), wall, static_cast<unsigned long long>(received),
              box.superseded(), static_cast<unsigned long long>(producer.refused),
              static_cast<unsigned long long>(empty_polls));

  EXPECT_FALSE(timed_out || producer.timed_out) << "gave up after " << wall << " s at value " << last;
  EXPECT_EQ(wrong_value, 0u) << "after " << last << ", got " << wrong_value;
  EXPECT_EQ(last, kStressN);
  EXPECT_EQ(producer.pushed, kStressN);
  // Every pushed item was either returned or superseded, exactly once.
  EXPECT_EQ(received + box.superseded(), kStressN);
  EXPECT_EQ(box.dropped(), producer.refused);
  std::uint64_t v = 0;
  EXPECT_FALSE(box.pop(v)) << "extra value " << v;
}

}  // namespace
}  // namespace antisway
