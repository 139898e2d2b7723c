# Robostral Navigate on any ROS 2 base that takes geometry_msgs/Twist on /cmd_vel and publishes
# nav_msgs/Odometry on /odom (TurtleBot 4, Clearpath, a ros2_control diff drive...), with the
# camera's image_transport "compressed" topic. The daemon needs no ROS installation: it joins the
# graph over DDS on the robot's domain. Install as /etc/robostral-navd/config.yaml.
# Every key: docs/configuration.md.

platform:
  type: ros2_cmd_vel
  name: ros2-base
  ros2_cmd_vel:
    cmd_vel_topic: /cmd_vel
    odom_topic: /odom
    twist_stamped: false       # true for ros2_control's diff_drive_controller on Jazzy
    frame_id: base_link
    holonomic: false
    rate_hz: 50
    command_timeout_s: 0.25
    feedback_timeout_s: 0.5
    height_m: 0.5
    radius_m: 0.3
    camera_height_m: 0.4

camera:
  source: ros2
  topic: /camera/image_raw/compressed   # sensor_msgs/CompressedImage (JPEG or PNG)
  message: auto                # compressed for ".../compressed", else raw (sensor_msgs/Image rgb8/bgr8)
  width: 640
  height: 480
  fps: 30
  max_stamp_age_s: 0.5
  # No camera.intrinsics: start-up takes them from /camera/camera_info, waiting at most this long.
  camera_info_timeout_s: 3.0
  mount:
    height_m: 0.4
    pitch_rad: 0.1

planner:
  url: http://127.0.0.1:8000/v1/chat/completions
  model: robostral-nav-8b

policy:
  kind: geometric

controller:
  limits:
    vx: {max_velocity: 0.5, max_acceleration: 1.0, max_deceleration: 1.5}
    wz: {max_velocity: 1.5, max_acceleration: 3.0, max_deceleration: 4.0}
  tracking_law: auto

safety:
  start_latched: true          # the default here: up in e-stop until `robostral-nav release`

api:
  odom_topic: /robostral/odom  # the base publishes /odom itself: the daemon must not read its own

dds:
  domain_id: -1                # ROS_DOMAIN_ID, as the robot's nodes use
  multicast: true              # ROS 2's default discovery

rt:
  threads:
    control: {rate_hz: 100, priority: 80}
    policy: {rate_hz: 10, priority: 60}
    planner: {rate_hz: 0.5}
    camera: {rate_hz: 30}
    io: {rate_hz: 100}

recording:
  enabled: false
