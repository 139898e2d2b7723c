// The QoS profiles of ROS 2, set explicitly because Cyclone's own defaults differ
// (docs/platforms.md): every reader and writer of this layer uses one of them. All use XCDR1, the
// data representation rmw_cyclonedds speaks.
#pragma once

#include <dds/dds.h>

#include <memory>

namespace robostral::dds {

enum class QosProfile {
  kRosDefault,  // reliable, volatile, keep-last 10 (rclcpp's default)
  kSensorData,  // best-effort, volatile, keep-last 5 (rclcpp's SensorDataQoS); matches any writer
  // reliable, transient-local, keep-last 1 (tf2_ros's static broadcaster): a reader that joins
  // later still gets the last sample, if it asks for transient-local too.
  kLatched,
};

struct QosDeleter {
  void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
};
using QosPtr = std::unique_ptr<dds_qos_t, QosDeleter>;

QosPtr make_qos(QosProfile profile);

}  // namespace robostral::dds
