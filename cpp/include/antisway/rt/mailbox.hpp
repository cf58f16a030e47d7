// SpscMailbox: a bounded, lock-free and wait-free single-producer / single-consumer queue for
// handing small trivially copyable messages to the real-time control thread, typically goals
// (target positions, rope lengths, mode changes) sent from an operator / HMI thread:
//
//   rt::SpscMailbox<Goal, 16> goals;                  // shared by the two threads
//   // HMI thread (the one producer):
//   if (!goals.push(g)) report_full();                // never blocks; goals.dropped() counts it
//   // control thread (the one consumer), once per cycle:
//   Goal g;
//   if (goals.pop_latest(g)) use(g);                  // only the newest goal matters
//
// Contract: at any time at most ONE thread calls push() (the producer) and at most ONE thread
// calls pop() / pop_latest() (the consumer); they may be two different threads, or the same one.
// size_approx(), dropped(), superseded() and capacity() may be called from any thread.
// Violating the one-producer / one-consumer rule is a data race (undefined behaviour).
//
// Real-time properties: every operation is noexcept and finishes in a bounded number of steps
// whatever the other thread does (wait-free); no lock, no allocation (the storage is a
// std::array inside the object), no system call. A full mailbox refuses the new item: push()
// returns false and counts it in dropped(), so nothing is ever lost silently and the owner can
// report it. Items are copied in and out by assignment, hence the trivially-copyable T.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <type_traits>

namespace antisway::rt {

// The cache-line size used to keep the producer's and the consumer's data apart (no false
// sharing). std::hardware_destructive_interference_size would be the standard spelling, but g++
// 12 warns about it (-Winterference-size: its value may differ between compiler versions and
// -mtune settings, so it is unsafe in an ABI). 64 bytes is the line size of every x86-64 and of
// common ARMv8 cores; on a CPU with 128-byte lines the cost is some false sharing, never a bug.
inline constexpr std::size_t kCacheLine = 64;

template <class T, std::size_t Capacity>
class SpscMailbox {
  static_assert(std::is_trivially_copyable_v<T>,
                "SpscMailbox<T>: T must be trivially copyable (copied in and out by plain assignment)");
  static_assert(std::is_default_constructible_v<T> && std::is_copy_assignable_v<T>,
                "SpscMailbox<T>: T must be default-constructible and copy-assignable");
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0,
                "SpscMailbox: Capacity must be a power of two >= 2");
  static_assert(std::atomic<std::size_t>::is_always_lock_free,
                "SpscMailbox: std::atomic<std::size_t> must be lock-free on this platform");

 public:
  using value_type = T;

  SpscMailbox() = default;  // noexcept whenever T's default constructor is
  SpscMailbox(const SpscMailbox&) = delete;
  SpscMailbox& operator=(const SpscMailbox&) = delete;

  static constexpr std::size_t capacity() noexcept { return Capacity; }

  // Producer only. Copies `item` in and returns true, or returns false when the mailbox is full:
  // then `item` is not stored and dropped() grows by one.
  bool push(const T& item) noexcept {
    // relaxed: tail_ is written by this thread only, so it reads its own last store.
    const std::size_t tail = tail_.load(std::memory_order_relaxed);
    // acquire: pairs with the consumer's release store of head_; the consumer has finished
    // reading every slot below `head` before we may overwrite one of them.
    const std::size_t head = head_.load(std::memory_order_acquire);
    if (tail - head >= Capacity) {  // never > Capacity; >= for robustness
      // relaxed: only this thread writes dropped_; readers want the count, not an ordering.
      dropped_.store(dropped_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
      return false;
    }
    slots_[tail & kMask] = item;
    // release: publishes the slot just written; pairs with the consumer's acquire load of tail_.
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Consumer only. Moves the oldest item into `out` and returns true, or returns false (and
  // leaves `out` untouched) when the mailbox is empty.
  bool pop(T& out) noexcept {
    // relaxed: head_ is written by this thread only.
    const std::size_t head = head_.load(std::memory_order_relaxed);
    // acquire: pairs with the producer's release store of tail_; the slots below `tail` are
    // completely written and visible.
    const std::size_t tail = tail_.load(std::memory_order_acquire);
    if (head == tail) return false;
    out = slots_[head & kMask];
    // release: our read of the slot happens-before the producer reuses it (its acquire of head_).
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer only. Empties the mailbox and gives only the newest item: returns true with it in
  // `out`, every older item that was waiting is discarded and counted in superseded(); returns
  // false (and leaves `out` untouched) when the mailbox was empty. One copy, whatever the fill.
  bool pop_latest(T& out) noexcept {
    // relaxed: head_ is written by this thread only.
    const std::size_t head = head_.load(std::memory_order_relaxed);
    // acquire: pairs with the producer's release store of tail_ (as in pop()). Items the
    // producer adds after this load stay for the next call.
    const std::size_t tail = tail_.load(std::memory_order_acquire);
    if (head == tail) return false;
    // Slot tail - 1 cannot be overwritten before our store below: the producer reuses it only
    // as index tail - 1 + Capacity, which needs head_ > tail - 1 >= head.
    out = slots_[(tail - 1) & kMask];
    // relaxed: only this thread writes superseded_; readers want the count, not an ordering.
    superseded_.store(superseded_.load(std::memory_order_relaxed) + (tail - 1 - head),
                      std::memory_order_relaxed);
    // release: our read of the slot happens-before the producer reuses any slot below `tail`.
    head_.store(tail, std::memory_order_release);
    return true;
  }

  // Any thread. The number of items waiting, in [0, Capacity]: exact when called by the producer
  // or the consumer while the other is idle, otherwise a value the count had recently.
  std::size_t size_approx() const noexcept {
    // acquire on head_ first: the consumer stored `head` only after it had seen tail_ >= head,
    // so the tail_ load below (ordered after it) reads a value >= head.
    const std::size_t head = head_.load(std::memory_order_acquire);
    // acquire: an ordinary snapshot of the producer's index.
    const std::size_t tail = tail_.load(std::memory_order_acquire);
    const std::size_t n = tail - head;  // both only grow, so the difference is >= 0
    // Between the two loads the consumer may have popped and the producer refilled: clamp.
    return n > Capacity ? Capacity : n;
  }

  // Any thread. Items refused by push() because the mailbox was full, since construction.
  std::size_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }
  // Any thread. Items discarded by pop_latest() because a newer one was waiting, since
  // construction.
  std::size_t superseded() const noexcept { return superseded_.load(std::memory_order_relaxed); }

 private:
  static constexpr std::size_t kMask = Capacity - 1;

  // Indices grow without bound (wrapping at 2^64, harmless: Capacity divides 2^64); the slot of
  // index i is i & kMask, the fill is tail_ - head_. Full is tail_ - head_ == Capacity, so all
  // Capacity slots are used (no sacrificed slot).

  // Consumer's line: written by the consumer, read by the producer.
  alignas(kCacheLine) std::atomic<std::size_t> head_{0};  // next index to read
  std::atomic<std::size_t> superseded_{0};
  // Producer's line: written by the producer, read by the consumer.
  alignas(kCacheLine) std::atomic<std::size_t> tail_{0};  // next index to write
  std::atomic<std::size_t> dropped_{0};
  // The slots start on a line of their own, away from both indices.
  alignas(kCacheLine) std::array<T, Capacity> slots_{};
};

}  // namespace antisway::rt
