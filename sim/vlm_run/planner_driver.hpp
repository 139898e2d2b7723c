// PlannerDriver: the daemon's own planner (planner/planner.hpp) driven one call at a time, for the
// teleport protocol with a served VLM. A frame goes into its frame store, one step starts the call
// (the planner's FrameHistory, RequestBuilder and the transport it was given: planner/vlm_client
// with the planner's time-outs), further steps wait in real time for the call to end, and the call
// comes back as the planner's own exchange record: its outcome (waypoint, rejected, timeout, error)
// with the reject reason, the reply and the waypoint. The planner counts it as in the daemon.
#pragma once

#include <memory>
#include <opencv2/core/mat.hpp>
#include <string>

#include "core/frame_store.hpp"
#include "core/status.hpp"
#include "core/waypoint.hpp"
#include "planner/chat_transport.hpp"
#include "planner/planner.hpp"
#include "planner/planner_config.hpp"
#include "planner/vlm_exchange.hpp"
#include "rt/triple_buffer.hpp"

namespace robostral::sim {

class PlannerDriver {
 public:
  // `transport` outlives the driver. The camera is "cam0": image ids are cam0/<capture ns>.
  PlannerDriver(const PlannerConfig& config, planner::ChatTransport& transport);

  // A new episode: the history cleared, the instruction rendered into the prompt.
  void start_episode(const std::string& instruction);
  // One call on `image`, captured planner.min_period_s after the previous one (frame ids 1, 2, ...,
  // capture times min_period_s, 2·min_period_s, ... in ns): blocks until the planner has its outcome.
  Result<planner::VlmExchange> call(cv::Mat image);

  planner::PlannerCounters counters() const { return planner_.counters(); }
  const planner::FrameHistory& history() const { return planner_.history(); }

 private:
  PlannerConfig config_;
  FrameStore frames_;
  rt::TripleBuffer<Waypoint> waypoints_;
  planner::Planner planner_;
  Timestamp now_ = 0;
  std::uint64_t next_id_ = 1;
};

}  // namespace robostral::sim
