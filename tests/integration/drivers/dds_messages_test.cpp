// Every IDL type survives a round trip through Cyclone on loopback, and the bytes on the wire are
// what ROS 2 (rmw_cyclonedds), Unitree and PX4 peers expect: XCDR1 little-endian, final structs,
// ROS 2 type names, and the exact sizes of the fixed-size messages.
#include <dds/ddsi/ddsi_serdata.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "drivers/dds/dds_endpoint.hpp"
#include "tests/integration/drivers/dds_test_support.hpp"

namespace robostral::dds {
namespace {

using testing::eventually;
using testing::loopback_participant;

// The serialised bytes (encapsulation header included) of the next sample on `reader`.
std::vector<unsigned char> take_wire_bytes(dds_entity_t reader) {
  std::vector<unsigned char> bytes;
  eventually([&] {
    ddsi_serdata* data = nullptr;
    dds_sample_info_t info;
    if (dds_takecdr(reader, &data, 1, &info, DDS_ANY_STATE) != 1) return false;
    bytes.resize(ddsi_serdata_size(data));
    ddsi_serdata_to_ser(data, 0, bytes.size(), bytes.data());
    ddsi_serdata_unref(data);
    return true;
  });
  return bytes;
}

dds_entity_t raw_reader(Participant& participant, const dds_topic_descriptor_t* descriptor,
                        const char* name) {
  const QosPtr qos = make_qos(QosProfile::kRosDefault);
  const dds_entity_t topic = dds_create_topic(participant.handle(), descriptor, name, nullptr, nullptr);
  return dds_create_reader(participant.handle(), topic, qos.get(), nullptr);
}

// Writes `sample`, takes it back typed, re-writes what came back and compares both serialisations:
// equal bytes mean every field, string and sequence survived. Returns the wire bytes.
template <typename T>
std::vector<unsigned char> round_trip(Participant& participant, const T& sample, const std::string& name) {
  auto writer = Writer<T>::create(participant, "/rt_test/" + name);
  auto reader = Reader<T>::create(participant, "/rt_test/" + name, QosProfile::kRosDefault);
  auto echo = Writer<T>::create(participant, "/rt_test/" + name + "_echo");
  EXPECT_TRUE(writer && reader && echo);
  const dds_entity_t wire = raw_reader(participant, DdsType<T>::descriptor(), ("rt/rt_test/" + name).c_str());
  const dds_entity_t echo_wire =
      raw_reader(participant, DdsType<T>::descriptor(), ("rt/rt_test/" + name + "_echo").c_str());
  EXPECT_GT(wire, 0);
  EXPECT_TRUE(eventually([&] { return writer->matched_readers() == 2 && echo->matched_readers() == 1; }));

  EXPECT_TRUE(writer->write(sample).is_ok());
  int taken = 0;
  EXPECT_TRUE(eventually([&] {
    reader->take([&](const T& got, const dds_sample_info_t&) {
      ++taken;
      EXPECT_TRUE(echo->write(got).is_ok());
    });
    return taken == 1;
  }));
  std::vector<unsigned char> bytes = take_wire_bytes(wire);
  const std::vector<unsigned char> echoed = take_wire_bytes(echo_wire);
  EXPECT_FALSE(bytes.empty()) << name;
  EXPECT_EQ(bytes, echoed) << name << ": a field did not survive the round trip";
  if (bytes.size() >= 4) {
    // Encapsulation identifier CDR_LE (XCDR1, little-endian): what rmw_cyclonedds sends.
    EXPECT_EQ(bytes[0], 0x00) << name;
    EXPECT_EQ(bytes[1], 0x01) << name;
  }
  return bytes;
}

char* text(const char* s) {
  return const_cast<char*>(s);  // samples only borrow strings; Cyclone copies on write
}

constexpr std::size_t kHeader = 4;  // the encapsulation header before the payload

TEST(DdsMessages, TypeNamesAreRos2Names) {
  EXPECT_STREQ(DdsType<msg::Twist>::descriptor()->m_typename, "geometry_msgs::msg::dds_::Twist_");
  EXPECT_STREQ(DdsType<msg::Odometry>::descriptor()->m_typename, "nav_msgs::msg::dds_::Odometry_");
  EXPECT_STREQ(DdsType<msg::Empty>::descriptor()->m_typename, "std_msgs::msg::dds_::Empty_");
  EXPECT_STREQ(DdsType<msg::TFMessage>::descriptor()->m_typename, "tf2_msgs::msg::dds_::TFMessage_");
  EXPECT_STREQ(DdsType<msg::UnitreeRequest>::descriptor()->m_typename, "unitree_api::msg::dds_::Request_");
  EXPECT_STREQ(DdsType<msg::SportModeState>::descriptor()->m_typename,
               "unitree_go::msg::dds_::SportModeState_");
  EXPECT_STREQ(DdsType<msg::VehicleOdometry>::descriptor()->m_typename,
               "px4_msgs::msg::dds_::VehicleOdometry_");
  EXPECT_STREQ(DdsType<msg::CameraInfo>::descriptor()->m_typename, "sensor_msgs::msg::dds_::CameraInfo_");
  // No XTypes type information: rmw_cyclonedds peers match on the type name alone.
  EXPECT_EQ(DdsType<msg::Twist>::descriptor()->type_information.sz, 0u);
}

TEST(DdsMessages, StdAndBuiltinTypesRoundTrip) {
  auto participant = loopback_participant(110);
  ASSERT_NE(participant, nullptr);
  msg::Header header{};
  header.stamp = {1700000000, 123456789};
  header.frame_id = text("odom");
  round_trip(*participant, header, "header");
  msg::String string{};
  string.data = text(R"({"state":"idle"})");
  round_trip(*participant, string, "string");
  msg::Bool flag{};
  flag.data = true;
  EXPECT_EQ(round_trip(*participant, flag, "bool").size(), kHeader + 4);  // 1 byte, padded to 4
  msg::Empty empty{};
  round_trip(*participant, empty, "empty");
  msg::Time time{};
  time.sec = -3;
  time.nanosec = 999;
  EXPECT_EQ(round_trip(*participant, time, "time").size(), kHeader + 8);
}

TEST(DdsMessages, GeometryTypesRoundTrip) {
  auto participant = loopback_participant(111);
  ASSERT_NE(participant, nullptr);
  msg::Twist twist{};
  twist.linear = {0.5, -0.25, 0.0};
  twist.angular = {0.0, 0.0, 1.5};
  const auto twist_bytes = round_trip(*participant, twist, "twist");
  ASSERT_EQ(twist_bytes.size(), kHeader + 48);
  double vx = 0.0;
  std::memcpy(&vx, twist_bytes.data() + kHeader, sizeof vx);  // linear.x first, little-endian
  EXPECT_EQ(vx, 0.5);

  msg::TwistStamped stamped{};
  stamped.header.frame_id = text("base_link");
  stamped.twist = twist;
  round_trip(*participant, stamped, "twist_stamped");
  msg::Vector3 vector{1.0, 2.0, 3.0};
  round_trip(*participant, vector, "vector3");
  msg::PointStamped point{};
  point.header.frame_id = text("camera");
  point.point = {1.0, 2.0, 3.0};
  round_trip(*participant, point, "point_stamped");
  msg::Point bare_point{4.0, 5.0, 6.0};
  round_trip(*participant, bare_point, "point");
  msg::Quaternion q{0.0, 0.0, 0.5, 0.75};
  round_trip(*participant, q, "quaternion");
  msg::PoseStamped pose{};
  pose.header.frame_id = text("odom");
  pose.pose.position = {1.0, 2.0, 0.0};
  pose.pose.orientation = q;
  round_trip(*participant, pose, "pose_stamped");
  round_trip(*participant, pose.pose, "pose");
  msg::PoseWithCovariance pose_cov{};
  pose_cov.pose = pose.pose;
  for (int i = 0; i < 36; ++i) pose_cov.covariance[i] = i * 0.5;
  EXPECT_EQ(round_trip(*participant, pose_cov, "pose_with_covariance").size(),
            kHeader + std::size_t{7} * 8 + std::size_t{36} * 8);
  msg::TwistWithCovariance twist_cov{};
  twist_cov.twist = twist;
  twist_cov.covariance[35] = 9.0;
  round_trip(*participant, twist_cov, "twist_with_covariance");
}

TEST(DdsMessages, TfTypesRoundTrip) {
  auto participant = loopback_participant(63);
  ASSERT_NE(participant, nullptr);
  msg::TransformStamped transforms[2] = {};
  transforms[0].header.stamp = {1700000000, 5};
  transforms[0].header.frame_id = text("odom");
  transforms[0].child_frame_id = text("base_link");
  transforms[0].transform.translation = {1.0, -2.0, 0.0};
  transforms[0].transform.rotation = {0.0, 0.0, 0.6, 0.8};
  transforms[1].header.frame_id = text("base_link");
  transforms[1].child_frame_id = text("camera_link");
  transforms[1].transform.rotation.w = 1.0;
  round_trip(*participant, transforms[0], "transform_stamped");
  round_trip(*participant, transforms[0].transform, "transform");
  msg::TFMessage tf{};
  tf.transforms._length = 2;
  tf.transforms._maximum = 2;
  tf.transforms._buffer = transforms;
  tf.transforms._release = false;
  round_trip(*participant, tf, "tf");
}

TEST(DdsMessages, NavSensorAndDiagnosticTypesRoundTrip) {
  auto participant = loopback_participant(112);
  ASSERT_NE(participant, nullptr);
  msg::Odometry odom{};
  odom.header.frame_id = text("odom");
  odom.child_frame_id = text("base_link");
  odom.pose.pose.position = {1.0, -2.0, 0.0};
  odom.twist.twist.angular.z = 0.3;
  round_trip(*participant, odom, "odometry");

  msg::PoseStamped poses[2] = {};
  poses[0].header.frame_id = text("odom");
  poses[0].pose.position.x = 1.0;
  poses[1].header.frame_id = text("odom");
  poses[1].pose.position.x = 2.0;
  msg::Path path{};
  path.header.frame_id = text("odom");
  path.poses._length = path.poses._maximum = 2;
  path.poses._buffer = poses;
  round_trip(*participant, path, "path");

  std::vector<std::uint8_t> pixels(12, 0x7f);
  msg::Image image{};
  image.header.frame_id = text("camera");
  image.height = 2;
  image.width = 2;
  image.encoding = text("rgb8");
  image.step = 6;
  image.data._length = image.data._maximum = static_cast<std::uint32_t>(pixels.size());
  image.data._buffer = pixels.data();
  round_trip(*participant, image, "image");

  std::vector<std::uint8_t> jpeg = {0xff, 0xd8, 0xff, 0xe0, 0x00, 0x10};
  msg::CompressedImage compressed{};
  compressed.format = text("jpeg");
  compressed.data._length = compressed.data._maximum = static_cast<std::uint32_t>(jpeg.size());
  compressed.data._buffer = jpeg.data();
  round_trip(*participant, compressed, "compressed_image");

  char* names[3] = {text("steer_fl"), text("steer_fr"), text("steer_r")};
  double position[3] = {0.1, -0.2, 0.3};
  double velocity[3] = {1.0, 1.1, 1.2};
  msg::JointState joints{};
  joints.name._length = joints.name._maximum = 3;
  joints.name._buffer = names;
  joints.position._length = joints.position._maximum = 3;
  joints.position._buffer = position;
  joints.velocity._length = joints.velocity._maximum = 3;
  joints.velocity._buffer = velocity;
  round_trip(*participant, joints, "joint_state");

  msg::KeyValue values[1] = {{text("rate_hz"), text("100.0")}};
  msg::DiagnosticStatus status[1] = {};
  status[0].level = 1;
  status[0].name = text("control");
  status[0].message = text("ok");
  status[0].hardware_id = text("robot");
  status[0].values._length = status[0].values._maximum = 1;
  status[0].values._buffer = values;
  msg::DiagnosticArray diagnostics{};
  diagnostics.status._length = diagnostics.status._maximum = 1;
  diagnostics.status._buffer = status;
  round_trip(*participant, diagnostics, "diagnostics");
}

// sensor_msgs/CameraInfo in ROS 2's field order: header, height, width, distortion_model, d, then
// the fixed arrays k[9], r[9], p[12] (8-aligned), binning and the region of interest.
TEST(DdsMessages, CameraInfoRoundTripsWithTheRos2Layout) {
  auto participant = loopback_participant(115);
  ASSERT_NE(participant, nullptr);
  double d[5] = {-0.1, 0.02, 0.001, -0.002, 0.003};
  msg::CameraInfo info{};
  info.header.frame_id = text("cam");
  info.height = 480;
  info.width = 640;
  info.distortion_model = text("plumb_bob");
  info.d._length = info.d._maximum = 5;
  info.d._buffer = d;
  info.k[0] = 612.5;
  info.k[8] = 1.0;
  info.p[11] = 7.0;
  info.binning_x = 1;
  info.roi.width = 640;
  info.roi.do_rectify = true;
  const std::vector<unsigned char> bytes = round_trip(*participant, info, "camera_info");
  // stamp 8, "cam" 4+4, height and width 8, "plumb_bob" 4+10, pad 2, d 4+4 (pad) + 40, k 72, r 72,
  // p 96, binning 8, roi 16+1: 353 bytes, padded to 356.
  ASSERT_EQ(bytes.size(), kHeader + 356);
  double fx = 0.0;
  std::memcpy(&fx, bytes.data() + kHeader + 88, sizeof fx);
  EXPECT_DOUBLE_EQ(fx, 612.5);
  double p11 = 0.0;
  std::memcpy(&p11, bytes.data() + kHeader + 320, sizeof p11);
  EXPECT_DOUBLE_EQ(p11, 7.0);
  std::uint32_t roi_width = 0;
  std::memcpy(&roi_width, bytes.data() + kHeader + 348, sizeof roi_width);
  EXPECT_EQ(roi_width, 640U);
}

TEST(DdsMessages, UnitreeTypesRoundTripWithTheVendorLayout) {
  auto participant = loopback_participant(113);
  ASSERT_NE(participant, nullptr);
  msg::UnitreeRequest request{};
  request.header.identity.id = 123456789;
  request.header.identity.api_id = 1008;
  request.header.policy.noreply = true;
  request.parameter = text(R"({"x":0.5,"y":0,"z":0.1})");
  const auto bytes = round_trip(*participant, request, "unitree_request");
  std::int64_t api_id = 0;
  std::memcpy(&api_id, bytes.data() + kHeader + 8, sizeof api_id);  // identity{id, api_id} first
  EXPECT_EQ(api_id, 1008);

  msg::UnitreeResponse response{};
  response.header.identity.api_id = 1003;
  response.header.status.code = 3102;
  response.data = text("");
  round_trip(*participant, response, "unitree_response");

  msg::SportModeState state{};
  state.position[0] = 1.5f;
  state.velocity[1] = -0.5f;
  state.yaw_speed = 0.25f;
  state.imu_state.rpy[2] = 1.0f;
  state.foot_force[3] = 42;
  state.path_point[9].vyaw = 2.0f;
  // Offsets: stamp 0, error_code 8, imu 12 (13 floats + int8 = 53 bytes), mode 65, progress 68,
  // gait_type 72, foot_raise_height 76, position 80, body_height 92, velocity 96, yaw_speed 108,
  // range_obstacle 112, foot_force 128, foot_position_body 136, foot_speed_body 184, path_point 232
  // (10 x 28 bytes): 512 bytes.
  const auto state_bytes = round_trip(*participant, state, "sport_mode_state");
  ASSERT_EQ(state_bytes.size(), kHeader + 512);
  float x = 0.0f;
  std::memcpy(&x, state_bytes.data() + kHeader + 80, sizeof x);
  EXPECT_EQ(x, 1.5f);
}

TEST(DdsMessages, Px4TypesRoundTripWithTheRelease115Layout) {
  auto participant = loopback_participant(114);
  ASSERT_NE(participant, nullptr);
  msg::OffboardControlMode mode{};
  mode.position = true;
  mode.velocity = true;
  const auto mode_bytes = round_trip(*participant, mode, "offboard_control_mode");
  ASSERT_GE(mode_bytes.size(), kHeader + 15);
  EXPECT_EQ(mode_bytes[kHeader + 8], 1);  // position right after the timestamp
  EXPECT_EQ(mode_bytes[kHeader + 9], 1);  // velocity

  msg::TrajectorySetpoint setpoint{};
  const float nan = std::nanf("");
  for (int i = 0; i < 3; ++i) setpoint.position[i] = setpoint.acceleration[i] = setpoint.jerk[i] = nan;
  setpoint.position[2] = -1.5f;
  setpoint.velocity[0] = 0.5f;
  setpoint.yaw = nan;
  setpoint.yawspeed = -0.2f;
  EXPECT_EQ(round_trip(*participant, setpoint, "trajectory_setpoint").size(),
            kHeader + 8 + std::size_t{12} * 4 + 8);

  msg::VehicleCommand command{};
  command.command = 176;
  command.param1 = 1.0f;
  command.param2 = 6.0f;
  command.target_system = command.target_component = command.source_system = 1;
  command.source_component = 1;
  command.from_external = true;
  const auto command_bytes = round_trip(*participant, command, "vehicle_command");
  // timestamp 8, param1..4 16, param5/6 16, param7 4, command 4, three uint8, pad, uint16,
  // confirmation, from_external: 56 bytes.
  ASSERT_EQ(command_bytes.size(), kHeader + 56);
  std::uint32_t id = 0;
  std::memcpy(&id, command_bytes.data() + kHeader + 44, sizeof id);
  EXPECT_EQ(id, 176u);
  EXPECT_EQ(command_bytes[kHeader + 55], 1);  // from_external last

  msg::VehicleOdometry odometry{};
  odometry.pose_frame = 1;
  odometry.position[0] = 3.0f;
  odometry.q[0] = 1.0f;
  odometry.velocity_frame = 1;
  odometry.quality = -1;
  round_trip(*participant, odometry, "vehicle_odometry");
}

}  // namespace
}  // namespace robostral::dds
