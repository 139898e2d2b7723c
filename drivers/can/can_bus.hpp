// CanBus: what a platform needs from a CAN transport. Non-blocking send and receive of classic and
// FD frames; error frames come back decoded; counters for everything that was dropped. SocketCanBus
// (Linux) and LoopbackCanBus (in-process, for tests) implement it.
#pragma once

#include <span>
#include <string>

#include "core/status.hpp"
#include "core/time.hpp"
#include "drivers/can/can_frame.hpp"

namespace robostral::can {

enum class CanRx {
  kNothing,  // no frame pending
  kFrame,    // `frame` holds a data frame that passed the filters
  kError,    // `error` holds a decoded error frame; state() was updated
};

class CanBus {
 public:
  virtual ~CanBus() = default;

  // Queues one frame; never blocks. kUnavailable when the transmit queue stayed full (the frame is
  // dropped and counted) or the bus is off; kIoError when the interface failed.
  virtual Status send(const CanFrame& frame) = 0;
  // Takes the next pending frame or error frame; never blocks.
  virtual Result<CanRx> receive(CanFrame& frame, CanErrorFrame& error) = 0;
  // Replaces the acceptance filters (an empty list accepts every frame).
  virtual Status set_filters(std::span<const CanFilter> filters) = 0;
  // Housekeeping that must not happen inside send/receive (bus-off recovery); never blocks.
  virtual Status step(Timestamp now) = 0;

  virtual CanBusState state() const = 0;
  virtual const CanBusStats& stats() const = 0;
  virtual const std::string& name() const = 0;
};

// One control tick's reception, as every CAN platform does it: steps the bus, then hands each data
// frame to on_frame(const CanFrame&), at most max_frames so a babbling bus cannot stall the tick.
// Error frames are skipped here: the bus state they updated carries their consequence.
template <typename OnFrame>
Status drain(CanBus& bus, Timestamp now, OnFrame&& on_frame, int max_frames = 64) {
  if (Status status = bus.step(now); !status) return status;
  CanFrame frame;
  CanErrorFrame error;
  for (int i = 0; i < max_frames; ++i) {
    Result<CanRx> rx = bus.receive(frame, error);
    if (!rx.is_ok()) return rx.status();
    if (*rx == CanRx::kNothing) break;
    if (*rx == CanRx::kFrame) on_frame(frame);
  }
  return Status::ok();
}

}  // namespace robostral::can
