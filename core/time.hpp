// Time inside the process: int64 nanoseconds of CLOCK_MONOTONIC (docs/architecture.md).
// Wall-clock time appears only at the edges (ROS headers, recordings).
#pragma once

#include <cstdint>
#include <ctime>

namespace robostral {

// A point on CLOCK_MONOTONIC, in nanoseconds.
using Timestamp = std::int64_t;
// A difference of two Timestamps, in nanoseconds.
using Duration = std::int64_t;

inline constexpr Duration kNanosPerSecond = 1'000'000'000;
inline constexpr Duration kNanosPerMilli = 1'000'000;
inline constexpr Duration kNanosPerMicro = 1'000;

constexpr Duration seconds(double s) {
  return static_cast<Duration>(s * 1e9);
}
constexpr Duration millis(std::int64_t ms) {
  return ms * kNanosPerMilli;
}
constexpr double to_seconds(Duration d) {
  return static_cast<double>(d) * 1e-9;
}

inline Timestamp monotonic_now() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<Timestamp>(ts.tv_sec) * kNanosPerSecond + ts.tv_nsec;
}

// Wall-clock time (CLOCK_REALTIME), nanoseconds since the Unix epoch: for ROS header stamps and
// MCAP log times only, never for the process's own timing (it jumps when the clock is set).
inline std::int64_t wall_clock_now() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * kNanosPerSecond + ts.tv_nsec;
}

inline timespec to_timespec(Timestamp t) {
  return timespec{static_cast<time_t>(t / kNanosPerSecond), static_cast<long>(t % kNanosPerSecond)};
}

// Something that tells the time: the daemon uses the monotonic clock, tests and the evaluator a
// simulated one, so that the same step functions run in both (docs/architecture.md).
class Clock {
 public:
  virtual ~Clock() = default;
  virtual Timestamp now() const = 0;
};

class MonotonicClock final : public Clock {
 public:
  Timestamp now() const override { return monotonic_now(); }
};

// Simulated time that only moves when told to.
class ManualClock final : public Clock {
 public:
  explicit ManualClock(Timestamp start = 0) : now_(start) {}
  Timestamp now() const override { return now_; }
  void set(Timestamp t) { now_ = t; }
  void advance(Duration d) { now_ += d; }

 private:
  Timestamp now_;
};

}  // namespace robostral
