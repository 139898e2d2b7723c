// Top-down episode maps (sim/render/episode_map.hpp).
#include "sim/render/episode_map.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "sim/world/footprint.hpp"

namespace robostral::sim {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

cv::Scalar bgr(Rgb c) {
  return {static_cast<double>(c.b), static_cast<double>(c.g), static_cast<double>(c.r)};
}

// Floors are washed out towards white so the overlays stand out on them.
cv::Scalar washed(Rgb c) {
  const cv::Scalar s = bgr(c);
  return {(s[0] + 2 * 255.0) / 3.0, (s[1] + 2 * 255.0) / 3.0, (s[2] + 2 * 255.0) / 3.0};
}

std::vector<cv::Point> pixels_of(const MapScale& scale, const std::vector<Eigen::Vector2d>& points) {
  std::vector<cv::Point> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back(scale.to_pixel_rounded(p));
  return out;
}

void fill_footprint(cv::Mat& image, const MapScale& scale, const Footprint& f, const cv::Scalar& colour) {
  std::vector<cv::Point> corners;
  for (const Eigen::Vector2d& v : f.vertices()) corners.push_back(scale.to_pixel_rounded(v));
  cv::fillConvexPoly(image, corners, colour, cv::LINE_8);
}

void draw_landmark(cv::Mat& image, const MapScale& scale, const Landmark& l) {
  const cv::Scalar colour = bgr(l.colour);
  const cv::Scalar outline(40, 40, 40);
  // Solid landmarks are filled; those the robot passes under or over (paintings, rugs) are outlines.
  if (l.shape == LandmarkShape::kCylinder) {
    const cv::Point c = scale.to_pixel_rounded(l.centre);
    const int r = std::max(2, static_cast<int>(std::lround(l.radius_m * scale.px_per_m)));
    if (l.solid) {
      cv::circle(image, c, r, colour, cv::FILLED, cv::LINE_AA);
      cv::circle(image, c, r, outline, 1, cv::LINE_AA);
    } else {
      cv::circle(image, c, r, colour, 2, cv::LINE_AA);
    }
  } else {
    const Footprint f = Footprint::of(l);
    std::vector<cv::Point> corners;
    for (const Eigen::Vector2d& v : f.vertices()) corners.push_back(scale.to_pixel_rounded(v));
    if (l.solid) {
      cv::fillConvexPoly(image, corners, colour, cv::LINE_AA);
      cv::polylines(image, corners, true, outline, 1, cv::LINE_AA);
    } else {
      cv::polylines(image, corners, true, colour, 2, cv::LINE_AA);
    }
  }
}

void draw_label(cv::Mat& image, const MapScale& scale, const Landmark& l) {
  const double font_scale = 0.33;
  int baseline = 0;
  const cv::Size size = cv::getTextSize(l.name, kFont, font_scale, 1, &baseline);
  const cv::Point c = scale.to_pixel_rounded(l.centre);
  const cv::Point at(c.x - size.width / 2, c.y + size.height / 2);
  // A white halo keeps the name legible on dark landmarks and walls.
  cv::putText(image, l.name, at, kFont, font_scale, cv::Scalar(255, 255, 255), 3, cv::LINE_AA);
  cv::putText(image, l.name, at, kFont, font_scale, cv::Scalar(20, 20, 20), 1, cv::LINE_AA);
}

void draw_legend(cv::Mat& image, const MapScale& scale, const EpisodeMap& map) {
  struct Entry {
    const char* name;
    cv::Scalar colour;
  };
  std::vector<Entry> entries = {{"start", map_colour::kStart},
                                {"goal (3 m circle)", map_colour::kGoal},
                                {"shortest path", map_colour::kShortestPath},
                                {"trajectory", map_colour::kTrajectory},
                                {"waypoints", map_colour::kWaypoint}};
  // Only when there are some: the expert's maps keep their legend.
  if (!map.rejected_calls.empty()) entries.push_back({"rejected", map_colour::kRejectedCall});
  if (!map.failed_calls.empty()) entries.push_back({"failed call", map_colour::kFailedCall});
  int x = scale.margin_px;
  const int y = scale.image_height() - 10;
  for (const Entry& e : entries) {
    cv::rectangle(image, cv::Rect(x, y - 9, 14, 9), e.colour, cv::FILLED);
    x += 18;
    int baseline = 0;
    cv::putText(image, e.name, cv::Point(x, y), kFont, 0.4, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
    x += cv::getTextSize(e.name, kFont, 0.4, 1, &baseline).width + 14;
  }
}

}  // namespace

cv::Point2d MapScale::to_pixel(const Eigen::Vector2d& p) const {
  return {margin_px + (p.x() - scene_min.x()) * px_per_m,
          margin_px + map_height_px - (p.y() - scene_min.y()) * px_per_m};
}

cv::Point MapScale::to_pixel_rounded(const Eigen::Vector2d& p) const {
  const cv::Point2d q = to_pixel(p);
  return {static_cast<int>(std::lround(q.x)), static_cast<int>(std::lround(q.y))};
}

MapScale map_scale_for(const Scene& scene, double preferred_px_per_m, int max_side_px) {
  const auto [lo, hi] = scene.bounds();
  const Eigen::Vector2d extent = (hi - lo).cwiseMax(Eigen::Vector2d::Constant(1.0));
  MapScale s;
  s.px_per_m = std::min(preferred_px_per_m, static_cast<double>(max_side_px) / extent.maxCoeff());
  s.scene_min = lo;
  s.map_width_px = static_cast<int>(std::ceil(extent.x() * s.px_per_m));
  s.map_height_px = static_cast<int>(std::ceil(extent.y() * s.px_per_m));
  return s;
}

cv::Mat draw_episode_map(const Scene& scene, const EpisodeMap& map, const MapScale& scale) {
  cv::Mat image(scale.image_height(), scale.image_width(), CV_8UC3, map_colour::kBackground);
  // The map is drawn into the band above the caption (same pixel coordinates), so a success
  // circle or a trajectory beyond the scene is clipped there and never crosses the caption.
  cv::Mat area = image(cv::Rect(0, 0, scale.image_width(), scale.image_height() - scale.caption_px));

  for (const FloorRegion& floor : scene.floors) {
    const std::vector<cv::Point> polygon = pixels_of(scale, floor.polygon);
    cv::fillPoly(area, std::vector<std::vector<cv::Point>>{polygon}, washed(floor.colour), cv::LINE_8);
  }
  for (const Landmark& l : scene.landmarks) draw_landmark(area, scale, l);
  for (const Wall& w : scene.walls) fill_footprint(area, scale, Footprint::of(w), map_colour::kWall);
  for (const Landmark& l : scene.landmarks) draw_label(area, scale, l);

  const int success_px = static_cast<int>(std::lround(map.success_radius_m * scale.px_per_m));
  cv::circle(area, scale.to_pixel_rounded(map.goal), success_px, map_colour::kGoal, 1, cv::LINE_AA);
  if (map.shortest_path.size() >= 2) {
    cv::polylines(area, pixels_of(scale, map.shortest_path), false, map_colour::kShortestPath, 2, cv::LINE_8);
  }
  for (const Eigen::Vector2d& w : map.waypoints) {
    cv::drawMarker(area, scale.to_pixel_rounded(w), map_colour::kWaypoint, cv::MARKER_TILTED_CROSS, 10, 2,
                   cv::LINE_8);
  }
  if (map.trajectory.size() >= 2) {
    cv::polylines(area, pixels_of(scale, map.trajectory), false, map_colour::kTrajectory, 2, cv::LINE_8);
  }
  // Squares wider than the start's disc, so one at the start still shows around it.
  for (const Eigen::Vector2d& p : map.rejected_calls)
    cv::drawMarker(area, scale.to_pixel_rounded(p), map_colour::kRejectedCall, cv::MARKER_SQUARE, 20, 2,
                   cv::LINE_8);
  for (const Eigen::Vector2d& p : map.failed_calls)
    cv::drawMarker(area, scale.to_pixel_rounded(p), map_colour::kFailedCall, cv::MARKER_SQUARE, 26, 2,
                   cv::LINE_8);

  // The start with an arrow along its heading, then the goal: drawn last, always on top.
  const cv::Point start = scale.to_pixel_rounded(map.start.translation());
  const Eigen::Vector2d ahead =
      map.start.translation() + 0.6 * Eigen::Vector2d(std::cos(map.start.theta), std::sin(map.start.theta));
  cv::arrowedLine(area, start, scale.to_pixel_rounded(ahead), map_colour::kStart, 2, cv::LINE_8, 0, 0.35);
  cv::circle(area, start, 6, map_colour::kStart, cv::FILLED, cv::LINE_8);
  cv::circle(area, scale.to_pixel_rounded(map.goal), 6, map_colour::kGoal, cv::FILLED, cv::LINE_8);

  // The caption shrinks to fit a small scene's map rather than being cut off.
  int baseline = 0;
  const int caption_width = cv::getTextSize(map.caption, kFont, 0.45, 1, &baseline).width;
  const double room = static_cast<double>(scale.image_width() - 2 * scale.margin_px);
  const double caption_scale = caption_width > room ? 0.45 * room / caption_width : 0.45;
  cv::putText(image, map.caption, cv::Point(scale.margin_px, scale.image_height() - 28), kFont, caption_scale,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  draw_legend(image, scale, map);
  return image;
}

}  // namespace robostral::sim
