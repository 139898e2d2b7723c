// RecordingPart: the io thread's recorder (recording.enabled). It writes, through Recorder (MCAP,
// ROS 2 CDR, rotation by size and count):
//   /robostral/config          std_msgs/String JSON   the settings replay needs (latched: every file)
//   /robostral/state           std_msgs/String JSON   lifecycle state and reason, on change (latched)
//   /odom                      nav_msgs/Odometry      every control tick (pose, measured twist)
//   /tf                        tf2_msgs/TFMessage     every control tick: odom → base_link
//   /tf_static                 tf2_msgs/TFMessage     base_link → camera_link → optical frame (latched)
//   /cmd_vel                   geometry_msgs/TwistStamped  every control tick (the command sent)
//   /robostral/plan            nav_msgs/Path          every chunk, in the odometry frame
//   /robostral/chunk           std_msgs/String JSON   every chunk's seq, waypoint, t0, dt and origin
//   /robostral/waypoint        geometry_msgs/PoseStamped  every accepted waypoint's target in odom
//   /robostral/vlm             std_msgs/String JSON   every VLM exchange (images as frame ids)
//   /camera/image/compressed   sensor_msgs/CompressedImage  JPEG at recording.camera_rate_hz, and
//                                                     every frame a VLM call was made on
//   /diagnostics               diagnostic_msgs/DiagnosticArray  at 1 Hz
// Frame ids are the api section's (api.odom_frame, ...), the camera's frames stamped on its images, so
// that Foxglove's 3D panel places robot, plan and camera from the recording alone; /tf and /tf_static
// are recorded whether or not the DDS API publishes them.
// Log time and header stamps are wall-clock time (what ROS and Foxglove show): the data's time on the
// runtime's clock (capture, tick, chunk t0, answer) plus one offset, wall minus runtime clock,
// measured when the part is made and carried in /robostral/config (clock.wall_minus_monotonic_ns), so
// that replay takes the runtime's times back exactly. The JSON channels keep the runtime's times.
// The io thread only encodes the records; the part's writer thread (RecordWriter) writes them, so a
// disk that stalls never delays the e-stop or a DDS robot's stream: a full queue drops records and
// counts them. A write error (disk full, unwritable directory) is counted, logged rate-limited, and
// pauses recording for a second; it never reaches the robot's threads.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "core/pose_history.hpp"
#include "daemon/io/io_part.hpp"
#include "daemon/recording/record_sink.hpp"
#include "daemon/recording/record_writer.hpp"
#include "daemon/recording/ros2_cdr_messages.hpp"
#include "daemon/runtime/runtime.hpp"

namespace robostral::recording {

struct RecordingCounters {
  std::uint64_t messages = 0;            // written
  std::uint64_t write_errors = 0;        // failed writes (each pauses recording for a second)
  std::uint64_t dropped = 0;             // not written because recording was paused by an error
  std::uint64_t dropped_queue_full = 0;  // not written because the writer thread was behind
  std::uint64_t frames = 0;              // camera frames handed to the writer
  std::uint64_t exchanges = 0;           // VLM exchanges handed to the writer
};

// "robostral-<UTC date>-<time>": a name per daemon start, so a restart never overwrites a recording.
std::string default_recording_name();

class RecordingPart final : public IoPart {
 public:
  // Registers a telemetry observer and turns the planner's exchange log on: construct before the
  // io thread starts, and keep the part alive as long as the runtime's io_step runs.
  // `name` starts each file's name: <recording.directory>/<name>-<index>.mcap.
  RecordingPart(Runtime& runtime, const RecordingConfig& config, std::string name);
  // The same, writing into `sink` instead of MCAP files (a test's slow or failing sink).
  RecordingPart(Runtime& runtime, const RecordingConfig& config, std::unique_ptr<RecordSink> sink,
                RecordWriterLimits limits = {});
  ~RecordingPart() override;
  RecordingPart(const RecordingPart&) = delete;
  RecordingPart& operator=(const RecordingPart&) = delete;

  void step(Timestamp now) override;
  // Flushes the writer thread (bounded: RecordWriterLimits::stop_limit) and closes the file.
  void stop(Timestamp now) override;
  // For simulated time (the episode runner): waits until the writer has written what was handed over.
  bool wait_until_written(Duration limit) { return writer_->wait_until_written(limit); }

  RecordingCounters counters() const;
  // The channel a topic was registered on (0 for none). After stop(): the files written and the
  // messages written per topic.
  std::uint16_t channel(const std::string& topic) const;
  std::vector<std::string> files() const { return writer_->files(); }
  std::map<std::string, std::uint64_t> written_per_topic() const;

 private:
  void register_topics(RecordSink& sink);
  void on_telemetry(const ControlTelemetry& record);
  // t on the runtime's clock; written at t + wall_offset_.
  void write(std::uint16_t channel, Timestamp t, std::vector<std::uint8_t> data, bool latched = false);
  RosTime stamp_of(Timestamp t) const { return RosTime::from_nanos(t + wall_offset_); }
  void record_frame(const Frame& frame);
  void record_exchanges();
  void record_plan(const PlannedChunk& plan);
  void record_waypoint(const Waypoint& waypoint);
  void record_state(Timestamp now);
  void record_diagnostics(Timestamp now);

  Runtime& runtime_;
  RecordingConfig config_;
  std::unique_ptr<RecordWriter> writer_;
  std::int64_t wall_offset_ = 0;  // wall clock minus the runtime's clock, at construction
  std::uint64_t frames_ = 0;
  std::uint64_t exchanges_written_ = 0;
  std::vector<std::pair<std::string, std::uint16_t>> topics_;
  // The channels' ids, which the constructor assigns.
  std::uint16_t config_ch_ = 0, state_ch_ = 0, odom_ch_ = 0, cmd_ch_ = 0, plan_ch_ = 0, chunk_ch_ = 0,
                waypoint_ch_ = 0, vlm_ch_ = 0, image_ch_ = 0, diag_ch_ = 0, tf_ch_ = 0, tf_static_ch_ = 0;

  bool started_ = false;
  bool stopped_ = false;
  PoseHistory<2048> poses_;  // 20 s of ticks: anchors waypoints inferred on older frames
  Duration camera_period_ = 0;
  Timestamp next_frame_ = 0;
  std::uint64_t last_frame_id_ = 0;
  std::unordered_set<std::uint64_t> recorded_frames_;  // recent ids, so a frame is written once
  std::vector<std::uint64_t> recorded_order_;
  std::uint64_t last_plan_seq_ = 0;
  std::uint64_t last_waypoint_seq_ = 0;
  std::optional<LifecycleState> last_state_;
  std::string last_reason_;
  Timestamp next_diagnostics_ = 0;
  std::vector<planner::VlmExchange> exchanges_;
  std::vector<Pose2> path_scratch_;
};

}  // namespace robostral::recording
