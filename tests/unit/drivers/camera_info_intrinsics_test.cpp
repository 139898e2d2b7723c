// A ROS 2 camera driver's CameraInfo as the camera's intrinsics: the topic beside the image topic
// (image_transport's and camera_info_manager's naming), a calibrated plumb_bob or
// rational_polynomial CameraInfo taken as it is (P without distortion for a rectified image topic),
// and every CameraInfo the camera model cannot use refused with its reason.
#include "drivers/camera/camera_info_intrinsics.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace robostral {
namespace {

TEST(CameraInfoTopic, FollowsTheRosNaming) {
  EXPECT_EQ(camera_info_topic("/camera/image_raw/compressed"), "/camera/camera_info");
  EXPECT_EQ(camera_info_topic("/head/color/image_raw"), "/head/color/camera_info");
  EXPECT_EQ(camera_info_topic("/hdas/camera_head/left_raw/image_raw_color/compressed"),
            "/hdas/camera_head/left_raw/camera_info");
  EXPECT_EQ(camera_info_topic("/image"), "/camera_info");
  EXPECT_EQ(camera_info_topic("/image/compressed"), "/camera_info");
  // Only the transport's suffix is dropped, not a segment that merely ends like it.
  EXPECT_EQ(camera_info_topic("/cam/uncompressed"), "/cam/camera_info");
  EXPECT_EQ(camera_info_topic("/compressed"), "/camera_info");
}

TEST(CameraInfoImage, RectifiedTopicsAreImageProcsImageRect) {
  EXPECT_EQ(camera_info_image("/camera/image_raw/compressed"), CameraInfoImage::kRaw);
  EXPECT_EQ(camera_info_image("/head/color/image_raw"), CameraInfoImage::kRaw);
  EXPECT_EQ(camera_info_image("/camera/image_rect"), CameraInfoImage::kRectified);
  EXPECT_EQ(camera_info_image("/camera/image_rect_color/compressed"), CameraInfoImage::kRectified);
  EXPECT_EQ(camera_info_image("/image_rect/raw"), CameraInfoImage::kRaw);
}

CameraGeometry configured(int width = 640, int height = 480) {
  CameraGeometry geometry;
  geometry.intrinsics.width = width;
  geometry.intrinsics.height = height;
  geometry.mount.height_m = 0.5;
  return geometry;
}

// A calibrated 640x480 camera as a driver publishes it; `d` must outlive the message.
dds::msg::CameraInfo calibrated(std::vector<double>& d, const char* model = "plumb_bob") {
  dds::msg::CameraInfo info{};
  info.width = 640;
  info.height = 480;
  info.distortion_model = const_cast<char*>(model);
  info.d._length = info.d._maximum = static_cast<std::uint32_t>(d.size());
  info.d._buffer = d.empty() ? nullptr : d.data();
  const double k[9] = {612.5, 0.0, 321.25, 0.0, 611.75, 238.5, 0.0, 0.0, 1.0};
  std::copy(std::begin(k), std::end(k), std::begin(info.k));
  info.r[0] = info.r[4] = info.r[8] = 1.0;
  info.p[0] = 612.5;
  info.p[2] = 321.25;
  info.p[5] = 611.75;
  info.p[6] = 238.5;
  info.p[10] = 1.0;
  return info;
}

std::string reason(const dds::msg::CameraInfo& info, const CameraGeometry& geometry = configured()) {
  const Result<CameraIntrinsics> got = intrinsics_from_camera_info(info, geometry);
  EXPECT_FALSE(got);
  return got ? std::string() : got.status().message();
}

TEST(CameraInfoIntrinsics, PlumbBobBecomesTheIntrinsics) {
  std::vector<double> d = {-0.1, 0.02, 0.001, -0.002, 0.003};
  const Result<CameraIntrinsics> got = intrinsics_from_camera_info(calibrated(d), configured());
  ASSERT_TRUE(got) << got.status().message();
  EXPECT_EQ(got->width, 640);
  EXPECT_EQ(got->height, 480);
  EXPECT_DOUBLE_EQ(got->fx, 612.5);
  EXPECT_DOUBLE_EQ(got->fy, 611.75);
  EXPECT_DOUBLE_EQ(got->cx, 321.25);
  EXPECT_DOUBLE_EQ(got->cy, 238.5);
  EXPECT_EQ(got->distortion, d);
}

TEST(CameraInfoIntrinsics, RationalPolynomialAndNoDistortionAreTaken) {
  std::vector<double> eight = {-0.1, 0.02, 0.001, -0.002, 0.003, 0.1, 0.01, 0.001};
  const Result<CameraIntrinsics> rational =
      intrinsics_from_camera_info(calibrated(eight, "rational_polynomial"), configured());
  ASSERT_TRUE(rational) << rational.status().message();
  EXPECT_EQ(rational->distortion, eight);

  // An empty D is no distortion, whatever the model says (a rectified or simulated camera).
  std::vector<double> none;
  for (const char* model : {"", "plumb_bob", "equidistant"}) {
    const Result<CameraIntrinsics> got = intrinsics_from_camera_info(calibrated(none, model), configured());
    ASSERT_TRUE(got) << model << ": " << got.status().message();
    EXPECT_TRUE(got->distortion.empty());
  }
}

TEST(CameraInfoIntrinsics, ARectifiedImageTakesPWithoutDistortion) {
  std::vector<double> d = {-0.1, 0.02, 0.001, -0.002, 0.003};
  dds::msg::CameraInfo info = calibrated(d);
  info.p[0] = 600.0;
  info.p[2] = 320.0;
  info.p[3] = -42.0;  // a stereo pair's right camera: Tx places it, and does not matter here
  info.p[5] = 601.0;
  info.p[6] = 240.0;
  const Result<CameraIntrinsics> got =
      intrinsics_from_camera_info(info, configured(), CameraInfoImage::kRectified);
  ASSERT_TRUE(got) << got.status().message();
  EXPECT_DOUBLE_EQ(got->fx, 600.0);
  EXPECT_DOUBLE_EQ(got->fy, 601.0);
  EXPECT_DOUBLE_EQ(got->cx, 320.0);
  EXPECT_DOUBLE_EQ(got->cy, 240.0);
  EXPECT_TRUE(got->distortion.empty());

  // Its distortion model does not matter (nothing is left to undistort); a P that is not a
  // calibrated pinhole matrix does.
  std::vector<double> fisheye = {0.1, 0.01, 0.001, 0.0001};
  EXPECT_TRUE(intrinsics_from_camera_info(calibrated(fisheye, "equidistant"), configured(),
                                          CameraInfoImage::kRectified));
  dds::msg::CameraInfo no_p = calibrated(d);
  std::fill(std::begin(no_p.p), std::end(no_p.p), 0.0);
  const Result<CameraIntrinsics> zero =
      intrinsics_from_camera_info(no_p, configured(), CameraInfoImage::kRectified);
  ASSERT_FALSE(zero);
  EXPECT_NE(zero.status().message().find("P (the topic is rectified) is all zeros"), std::string::npos);
  dds::msg::CameraInfo bad_p = calibrated(d);
  bad_p.p[11] = 1.0;
  const Result<CameraIntrinsics> bad =
      intrinsics_from_camera_info(bad_p, configured(), CameraInfoImage::kRectified);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.status().message().find("is not [fx 0 cx Tx; 0 fy cy Ty; 0 0 1 0]"), std::string::npos);
}

TEST(CameraInfoIntrinsics, AnotherSizeIsRefused) {
  std::vector<double> d;
  EXPECT_NE(reason(calibrated(d), configured(1280, 720)).find("CameraInfo is 640x480"), std::string::npos);
  dds::msg::CameraInfo info = calibrated(d);
  info.height = 0;
  EXPECT_NE(reason(info).find("CameraInfo is 640x0"), std::string::npos);
}

TEST(CameraInfoIntrinsics, BinningAndRegionsOfInterestAreRefused) {
  std::vector<double> d;
  dds::msg::CameraInfo binned = calibrated(d);
  binned.binning_x = binned.binning_y = 2;
  EXPECT_NE(reason(binned).find("binning or a region of interest"), std::string::npos);
  dds::msg::CameraInfo cropped = calibrated(d);
  cropped.roi = {10, 20, 100, 200, false};
  EXPECT_NE(reason(cropped).find("binning or a region of interest"), std::string::npos);
  // Binning 1 and a region that is the whole image change nothing.
  dds::msg::CameraInfo whole = calibrated(d);
  whole.binning_x = whole.binning_y = 1;
  whole.roi = {0, 0, 480, 640, false};
  EXPECT_TRUE(intrinsics_from_camera_info(whole, configured()));
}

TEST(CameraInfoIntrinsics, BadKIsRefused) {
  std::vector<double> d;
  dds::msg::CameraInfo uncalibrated = calibrated(d);
  std::fill(std::begin(uncalibrated.k), std::end(uncalibrated.k), 0.0);
  EXPECT_NE(reason(uncalibrated).find("K is all zeros"), std::string::npos);

  dds::msg::CameraInfo negative = calibrated(d);
  negative.k[0] = -612.5;
  EXPECT_NE(reason(negative).find("fx and fy must be positive"), std::string::npos);
  dds::msg::CameraInfo zero_fy = calibrated(d);
  zero_fy.k[4] = 0.0;
  EXPECT_NE(reason(zero_fy).find("fx and fy must be positive"), std::string::npos);
  dds::msg::CameraInfo infinite = calibrated(d);
  infinite.k[0] = std::numeric_limits<double>::infinity();
  EXPECT_NE(reason(infinite).find("fx and fy must be positive"), std::string::npos);

  dds::msg::CameraInfo no_cx = calibrated(d);
  no_cx.k[2] = std::nan("");
  EXPECT_NE(reason(no_cx).find("cx or cy of K is not finite"), std::string::npos);
  dds::msg::CameraInfo no_cy = calibrated(d);
  no_cy.k[5] = std::numeric_limits<double>::infinity();
  EXPECT_NE(reason(no_cy).find("cx or cy of K is not finite"), std::string::npos);

  dds::msg::CameraInfo skewed = calibrated(d);
  skewed.k[1] = 0.5;
  EXPECT_NE(reason(skewed).find("K is not [fx 0 cx; 0 fy cy; 0 0 1]"), std::string::npos);
  dds::msg::CameraInfo projective = calibrated(d);
  projective.k[8] = 2.0;
  EXPECT_NE(reason(projective).find("K is not [fx 0 cx; 0 fy cy; 0 0 1]"), std::string::npos);
}

TEST(CameraInfoIntrinsics, DistortionTheModelCannotRepresentIsRefused) {
  std::vector<double> four = {0.1, 0.01, 0.001, 0.0001};
  EXPECT_NE(reason(calibrated(four, "equidistant")).find("distortion model 'equidistant' is not supported"),
            std::string::npos);
  std::vector<double> five = {0.1, 0.01, 0.0, 0.0, 0.001};
  EXPECT_NE(reason(calibrated(five, "")).find("distortion model '' is not supported"), std::string::npos);
  EXPECT_NE(
      reason(calibrated(five, "rational_polynomial")).find("rational_polynomial has 8 coefficients, D has 5"),
      std::string::npos);
  EXPECT_NE(reason(calibrated(four, "plumb_bob")).find("plumb_bob has 5 coefficients, D has 4"),
            std::string::npos);
  std::vector<double> not_finite = {0.1, std::nan(""), 0.0, 0.0, 0.0};
  EXPECT_NE(reason(calibrated(not_finite)).find("D has a value that is not finite"), std::string::npos);
}

TEST(CameraInfoIntrinsics, MalformedSamplesAreRefused) {
  std::vector<double> none;
  dds::msg::CameraInfo no_data = calibrated(none);
  no_data.d._length = 5;  // a length without its buffer
  EXPECT_NE(reason(no_data).find("D has 5 values but no data"), std::string::npos);
  // A null distortion model (never on the wire, but a C struct can hold one) is the empty name.
  std::vector<double> five = {0.1, 0.01, 0.0, 0.0, 0.001};
  dds::msg::CameraInfo no_model = calibrated(five);
  no_model.distortion_model = nullptr;
  EXPECT_NE(reason(no_model).find("distortion model '' is not supported"), std::string::npos);
}

}  // namespace
}  // namespace robostral
