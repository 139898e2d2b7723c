// A top-down map of one evaluation episode, drawn with OpenCV: the scene's floors, walls (with
// their thickness) and landmarks (coloured and labelled), the start (with its heading) and the goal
// with its success circle, the shortest path, the driven trajectory, the VLM's waypoints and a
// caption line with the episode's figures; VLM calls that were rejected or failed (time-out, HTTP
// error, no connection) are marked where the robot was. The scale is a fixed number of pixels per metre
// chosen once per scene (y up, x to the right), so a test or a reader can find any scene point's pixel.
// Drawing only: writing the PNG is the caller's (sim/report/episode_report.hpp).
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "core/se2.hpp"
#include "sim/world/scene.hpp"

namespace robostral::sim {

// The map's colours (BGR), distinct from every shipped scene's landmark colour.
namespace map_colour {
inline const cv::Scalar kStart{0, 180, 0};
inline const cv::Scalar kGoal{0, 0, 220};
inline const cv::Scalar kShortestPath{170, 150, 0};
inline const cv::Scalar kTrajectory{200, 0, 200};
inline const cv::Scalar kWaypoint{0, 140, 255};
inline const cv::Scalar kRejectedCall{255, 0, 0};  // a square where an answer was rejected
inline const cv::Scalar kFailedCall{0, 0, 0};      // a square where a call timed out or failed
inline const cv::Scalar kWall{55, 55, 55};
inline const cv::Scalar kBackground{255, 255, 255};
}  // namespace map_colour

// Scene metres ↔ map pixels. One scale for the whole map; y grows upwards in the scene and
// downwards in the image.
struct MapScale {
  double px_per_m = 60.0;
  Eigen::Vector2d scene_min = Eigen::Vector2d::Zero();  // the scene point at the map area's bottom left
  int margin_px = 20;                                   // around the map area
  int map_width_px = 0;                                 // the map area, margins excluded
  int map_height_px = 0;
  int caption_px = 44;  // the caption band under the map

  // The pixel (column, row) of a scene point, sub-pixel.
  cv::Point2d to_pixel(const Eigen::Vector2d& p) const;
  cv::Point to_pixel_rounded(const Eigen::Vector2d& p) const;
  int image_width() const { return map_width_px + 2 * margin_px; }
  int image_height() const { return map_height_px + 2 * margin_px + caption_px; }
};

// The scale for a scene: `preferred_px_per_m`, reduced where the scene would not fit in
// `max_side_px` (the map area's longer side).
MapScale map_scale_for(const Scene& scene, double preferred_px_per_m = 60.0, int max_side_px = 1600);

struct EpisodeMap {
  Pose2 start;
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();
  double success_radius_m = 3.0;
  std::vector<Eigen::Vector2d> shortest_path;   // scene frame, start to goal
  std::vector<Eigen::Vector2d> trajectory;      // the driven positions, in order
  std::vector<Eigen::Vector2d> waypoints;       // the VLM's targets
  std::vector<Eigen::Vector2d> rejected_calls;  // where the robot was when an answer was rejected
  std::vector<Eigen::Vector2d> failed_calls;    // ... when a call timed out or failed
  std::string caption;                          // "episode 3  full  NE 0.42 m  success yes  ..."
};

// CV_8UC3 BGR, scale.image_width() × scale.image_height(). The start and the goal are drawn last,
// so their centres always show their colours.
cv::Mat draw_episode_map(const Scene& scene, const EpisodeMap& map, const MapScale& scale);

}  // namespace robostral::sim
