// The evaluation's report files (sim/report/episode_report.hpp).
#include "sim/report/episode_report.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "core/image_codec.hpp"
#include "sim/render/episode_map.hpp"
#include "sim/render/summary_plot.hpp"
#include "sim/world/occupancy_grid.hpp"
#include "sim/world/scene_loader.hpp"

namespace robostral::sim {
namespace {

const char* const kJsonl = "episodes.jsonl";

nlohmann::json points_json(const std::vector<Eigen::Vector2d>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : points) out.push_back({p.x(), p.y()});
  return out;
}

nlohmann::json metrics_json(const EpisodeMetrics& m) {
  return {{"navigation_error_m", m.navigation_error_m}, {"success", m.success},
          {"oracle_success", m.oracle_success},         {"spl", m.spl},
          {"path_length_m", m.path_length_m},           {"shortest_m", m.shortest_m}};
}

nlohmann::json failed_calls_json(const std::vector<FailedCall>& calls) {
  nlohmann::json out = nlohmann::json::array();
  for (const FailedCall& c : calls) out.push_back({c.position.x(), c.position.y(), c.outcome});
  return out;
}

std::string map_caption(const std::string& mode, const EpisodeResult& r) {
  char line[320];
  std::snprintf(line, sizeof line, "episode %llu  %s  NE %.2f m  success %s  SPL %.2f  collisions %llu  (%s)",
                static_cast<unsigned long long>(r.episode.id), mode.c_str(), r.metrics.navigation_error_m,
                r.metrics.success ? "yes" : "no", r.metrics.spl,
                static_cast<unsigned long long>(r.collisions), r.stop_reason.c_str());
  std::string caption = line;
  if (!r.vlm.failed.empty()) {
    const auto rejected = static_cast<std::size_t>(std::count_if(
        r.vlm.failed.begin(), r.vlm.failed.end(), [](const FailedCall& c) { return c.rejected(); }));
    std::snprintf(line, sizeof line, "  calls %llu: rejected %zu, failed %zu",
                  static_cast<unsigned long long>(r.vlm_calls), rejected, r.vlm.failed.size() - rejected);
    caption += line;
  }
  return caption;
}

Status write_png(const std::string& path, const cv::Mat& image) {
  Result<std::vector<std::uint8_t>> png = encode_png(image);
  if (!png) return {StatusCode::kIoError, "cannot write " + path + ": " + png.status().message()};
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(png->data()), static_cast<std::streamsize>(png->size()));
  if (!out.flush())
    return {StatusCode::kIoError, "cannot write " + path + ": check that the folder is writable"};
  return Status::ok();
}

nlohmann::json policy_json(const PolicyFigures& f) {
  return {{"chunks", f.chunks},
          {"diffusion_chunks", f.primary_chunks},
          {"fallback_late", f.fallback_late},
          {"fallback_invalid", f.fallback_invalid},
          {"fallback_other", f.fallback_other},
          {"compute_mean_ms", f.compute_mean_ms},
          {"compute_max_ms", f.compute_max_ms},
          {"last_fallback_reason", f.last_fallback_reason}};
}

struct Means {
  MetricsSummary metrics;
  double calls = 0.0;
  double collisions = 0.0;
  double time_s = 0.0;
  PolicyFigures policy;  // totals over the episodes; compute_mean_ms the mean per plan
};

void add_policy(const PolicyFigures& f, PolicyFigures& total, double& compute_ms) {
  total.chunks += f.chunks;
  total.primary_chunks += f.primary_chunks;
  total.fallback_late += f.fallback_late;
  total.fallback_invalid += f.fallback_invalid;
  total.fallback_other += f.fallback_other;
  total.compute_max_ms = std::max(total.compute_max_ms, f.compute_max_ms);
  compute_ms += f.compute_mean_ms * static_cast<double>(f.chunks);
}

Means means_of(const ModeResults& run) {
  Means m;
  std::vector<EpisodeMetrics> metrics;
  double compute_ms = 0.0;
  for (const EpisodeResult& r : run.results) {
    metrics.push_back(r.metrics);
    m.calls += static_cast<double>(r.vlm_calls);
    m.collisions += static_cast<double>(r.collisions);
    m.time_s += r.time_s;
    add_policy(r.policy_figures, m.policy, compute_ms);
  }
  if (m.policy.chunks > 0) m.policy.compute_mean_ms = compute_ms / static_cast<double>(m.policy.chunks);
  m.metrics = summarise(metrics);
  const double n = run.results.empty() ? 1.0 : static_cast<double>(run.results.size());
  m.calls /= n;
  m.collisions /= n;
  m.time_s /= n;
  return m;
}

// One run's row of the summary table. Policy columns are blank for a mode without one (teleport).
std::string table_row(const ModeResults& run) {
  const Means m = means_of(run);
  char policy[64] = "-";
  char fallbacks[64] = "-";
  char plan_ms[32] = "-";
  if (m.policy.chunks > 0) {
    const double share = static_cast<double>(m.policy.primary_chunks) / static_cast<double>(m.policy.chunks);
    std::snprintf(policy, sizeof policy, "%.2f", share);
    std::snprintf(fallbacks, sizeof fallbacks, "%llu/%llu/%llu",
                  static_cast<unsigned long long>(m.policy.fallback_late),
                  static_cast<unsigned long long>(m.policy.fallback_invalid),
                  static_cast<unsigned long long>(m.policy.fallback_other));
    std::snprintf(plan_ms, sizeof plan_ms, "%.2f", m.policy.compute_mean_ms);
  }
  char line[320];
  std::snprintf(line, sizeof line, "%-18s %8zu %8.2f %6.2f %6.2f %6.2f %10.1f %10.2f %8.1f %9s %14s %9s\n",
                run_label(run).c_str(), m.metrics.episodes, m.metrics.navigation_error_m,
                m.metrics.success_rate, m.metrics.oracle_success_rate, m.metrics.spl, m.calls, m.collisions,
                m.time_s, policy, fallbacks, plan_ms);
  return line;
}

const ModeResults* find_run(const std::vector<ModeResults>& runs, const std::string& mode,
                            const std::string& policy) {
  for (const ModeResults& run : runs)
    if (run.mode == mode && run.policy == policy) return &run;
  return nullptr;
}

// The lines under the table: each full run against teleport, and diffusion against geometric.
std::string comparisons(const std::vector<ModeResults>& runs) {
  std::string out;
  char line[256];
  const ModeResults* teleport = find_run(runs, "teleport", "");
  for (const ModeResults& run : runs) {
    if (teleport == nullptr || run.mode != "full") continue;
    const MetricsSummary t = means_of(*teleport).metrics;
    const MetricsSummary f = means_of(run).metrics;
    const std::string which = run.policy.empty() ? "full" : "full " + run.policy;
    std::snprintf(line, sizeof line, "execution fidelity (%s - teleport): SR %+.2f, SPL %+.2f, NE %+.2f m\n",
                  which.c_str(), f.success_rate - t.success_rate, f.spl - t.spl,
                  f.navigation_error_m - t.navigation_error_m);
    out += line;
  }
  const ModeResults* geometric = find_run(runs, "full", "geometric");
  const ModeResults* diffusion = find_run(runs, "full", "diffusion");
  if (geometric != nullptr && diffusion != nullptr) {
    const Means g = means_of(*geometric);
    const Means d = means_of(*diffusion);
    std::snprintf(line, sizeof line,
                  "diffusion - geometric: SR %+.2f, SPL %+.2f, NE %+.2f m, collisions per episode %+.2f\n",
                  d.metrics.success_rate - g.metrics.success_rate, d.metrics.spl - g.metrics.spl,
                  d.metrics.navigation_error_m - g.metrics.navigation_error_m, d.collisions - g.collisions);
    out += line;
  }
  return out;
}

// The scenes of the runs' episodes, in the order they first appear.
std::vector<std::string> scenes_of(const std::vector<ModeResults>& runs) {
  std::vector<std::string> scenes;
  for (const ModeResults& run : runs)
    for (const EpisodeResult& r : run.results)
      if (std::find(scenes.begin(), scenes.end(), r.episode.scene) == scenes.end())
        scenes.push_back(r.episode.scene);
  return scenes;
}

// A run's results in one scene only.
ModeResults in_scene(const ModeResults& run, const std::string& scene) {
  ModeResults part{run.mode, {}, run.policy};
  for (const EpisodeResult& r : run.results)
    if (r.episode.scene == scene) part.results.push_back(r);
  return part;
}

// The per-scene table, when the runs' episodes span several scenes: per mode, policy and scene the
// episodes, NE, SR, OSR, SPL and collisions (means).
std::string scene_breakdown(const std::vector<ModeResults>& runs) {
  const std::vector<std::string> scenes = scenes_of(runs);
  if (scenes.size() < 2) return {};
  char line[320];
  std::snprintf(line, sizeof line, "per scene:\n%-18s %-22s %8s %8s %6s %6s %6s %10s\n", "mode", "scene",
                "episodes", "NE (m)", "SR", "OSR", "SPL", "collisions");
  std::string out = line;
  for (const ModeResults& run : runs) {
    for (const std::string& scene : scenes) {
      const ModeResults part = in_scene(run, scene);
      if (part.results.empty()) continue;
      const Means m = means_of(part);
      std::snprintf(line, sizeof line, "%-18s %-22s %8zu %8.2f %6.2f %6.2f %6.2f %10.2f\n",
                    run_label(run).c_str(), scene.c_str(), m.metrics.episodes, m.metrics.navigation_error_m,
                    m.metrics.success_rate, m.metrics.oracle_success_rate, m.metrics.spl, m.collisions);
      out += line;
    }
  }
  return out;
}

// Says so when the runtime was told another field of view than the scene was rendered with.
std::string field_of_view_note(const std::vector<ModeResults>& runs) {
  for (const ModeResults& run : runs) {
    for (const EpisodeResult& r : run.results) {
      if (r.rendered_hfov_deg <= 0.0 || std::abs(r.runtime_hfov_deg - r.rendered_hfov_deg) < 1e-6) continue;
      char line[256];
      std::snprintf(
          line, sizeof line,
          "wrong intrinsics: rendered horizontal fov %.1f deg, the runtime told %.1f deg (%+.0f %%)\n",
          r.rendered_hfov_deg, r.runtime_hfov_deg, 100.0 * (r.runtime_hfov_deg / r.rendered_hfov_deg - 1.0));
      return line;
    }
  }
  return {};
}

// Per run whose VLM calls did not all become waypoints: what became of them, totals over its episodes.
std::string vlm_outcome_note(const std::vector<ModeResults>& runs) {
  std::string out;
  for (const ModeResults& run : runs) {
    planner::PlannerCounters total;
    std::uint64_t unanswered = 0;  // in flight at an episode's end, or cancelled
    for (const EpisodeResult& r : run.results) {
      add_counts(r.vlm.counts, total);
      unanswered += r.vlm.unanswered;
    }
    unanswered += total.cancelled;
    if (total.successes == total.calls) continue;
    std::string reasons;
    for (std::size_t k = 0; k < planner::kRejectReasonCount; ++k) {
      if (total.rejects[k] == 0) continue;
      reasons += (reasons.empty() ? " (" : ", ") +
                 std::string(to_string(static_cast<planner::RejectReason>(k))) + " " +
                 std::to_string(total.rejects[k]);
    }
    if (!reasons.empty()) reasons += ")";
    char line[512];
    std::snprintf(
        line, sizeof line,
        "%s VLM calls: %llu, waypoints %llu, rejected %llu%s, timeouts %llu, HTTP errors %llu, "
        "unavailable %llu, oversized %llu, unanswered at the end %llu\n",
        run_label(run).c_str(), static_cast<unsigned long long>(total.calls),
        static_cast<unsigned long long>(total.successes),
        static_cast<unsigned long long>(total.total_rejects()), reasons.c_str(),
        static_cast<unsigned long long>(total.timeouts), static_cast<unsigned long long>(total.http_errors),
        static_cast<unsigned long long>(total.unavailable), static_cast<unsigned long long>(total.oversized),
        static_cast<unsigned long long>(unanswered) + static_cast<unsigned long long>(total.cancelled));
    out += line;
  }
  return out;
}

}  // namespace

Result<Scene> load_episode_scene(const Episode& episode) {
  return load_named_scene(episode.scene);
}

EpisodeResult to_episode_result(const Episode& episode, const TeleportOutcome& outcome) {
  EpisodeResult r;
  r.episode = episode;
  r.metrics = outcome.metrics;
  r.trajectory = outcome.trajectory;
  r.waypoints = outcome.waypoints;
  r.stop_reason = outcome.stopped ? "stop" : "call limit";
  r.vlm_calls = static_cast<std::uint64_t>(outcome.calls);
  r.vlm.counts.calls = r.vlm_calls;  // the expert's answers are never refused
  r.vlm.counts.successes = r.vlm_calls;
  return r;
}

Status start_report(const std::string& out_dir) {
  std::error_code error;
  std::filesystem::create_directories(out_dir, error);
  if (error)
    return {StatusCode::kIoError, "cannot create the report folder " + out_dir + ": " + error.message()};
  std::ofstream truncate(out_dir + "/" + kJsonl, std::ios::trunc);
  if (!truncate) return {StatusCode::kIoError, "cannot write " + out_dir + "/" + kJsonl};
  return Status::ok();
}

std::string episode_json_line(const std::string& mode, const EpisodeResult& r) {
  const Episode& e = r.episode;
  const nlohmann::json line = {
      {"id", e.id},
      {"mode", mode},
      {"scene", e.scene},
      {"instruction", e.instruction},
      {"start", {e.start.x, e.start.y, e.start.theta}},
      {"goal", {e.goal.x(), e.goal.y()}},
      {"shortest_m", e.shortest_m},
      {"robot",
       {{"height_m", e.robot.height_m},
        {"radius_m", e.robot.radius_m},
        {"camera_height_m", e.robot.camera_height_m},
        {"camera_pitch_rad", e.robot.camera_pitch_rad}}},
      {"metrics", metrics_json(r.metrics)},
      {"vlm_calls", r.vlm_calls},
      {"collisions", r.collisions},
      {"time_s", r.time_s},
      {"stop_reason", r.stop_reason},
      {"final_position", r.trajectory.empty()
                             ? nlohmann::json()
                             : nlohmann::json{r.trajectory.back().x(), r.trajectory.back().y()}},
      {"vlm_outcomes", vlm_calls_json(r.vlm)},
      {"failed_calls", failed_calls_json(r.vlm.failed)},
      {"waypoints", points_json(r.waypoints)},
      {"trajectory", points_json(r.trajectory)}};
  if (r.policy.empty()) return line.dump();
  nlohmann::json with_policy = line;
  with_policy["policy"] = r.policy;
  with_policy["policy_figures"] = policy_json(r.policy_figures);
  with_policy["rendered_hfov_deg"] = r.rendered_hfov_deg;
  with_policy["runtime_hfov_deg"] = r.runtime_hfov_deg;
  return with_policy.dump();
}

Status write_episode_report(const std::string& out_dir, const std::string& mode, const EpisodeResult& result,
                            const Scene& scene, const PathFinder& finder) {
  const std::string jsonl = out_dir + "/" + kJsonl;
  {
    std::ofstream out(jsonl, std::ios::app);
    out << episode_json_line(mode, result) << '\n';
    if (!out)
      return {StatusCode::kIoError, "cannot append to " + jsonl + ": check the folder and free space"};
  }
  EpisodeMap map;
  map.start = result.episode.start;
  map.goal = result.episode.goal;
  map.success_radius_m = kSuccessRadius;
  // No path (a goal the robot cannot reach) still gives a map, without the path.
  if (const Result<GeodesicPath> path = finder.shortest_path(map.start.translation(), map.goal)) {
    map.shortest_path = path->points;
  }
  map.trajectory = result.trajectory;
  map.waypoints = result.waypoints;
  for (const FailedCall& c : result.vlm.failed)
    (c.rejected() ? map.rejected_calls : map.failed_calls).push_back(c.position);
  const std::string run = result.policy.empty() ? mode : mode + "-" + result.policy;
  map.caption = map_caption(run, result);
  return write_png(out_dir + "/" + run + "-" + std::to_string(result.episode.id) + ".png",
                   draw_episode_map(scene, map, map_scale_for(scene)));
}

Status write_episode_report(const std::string& out_dir, const std::string& mode,
                            const EpisodeResult& result) {
  Result<Scene> scene = load_episode_scene(result.episode);
  if (!scene) return scene.status();
  const PathFinder finder(OccupancyGrid::build(*scene, result.episode.robot.radius_m));
  return write_episode_report(out_dir, mode, result, *scene, finder);
}

std::string run_label(const ModeResults& run) {
  return run.policy.empty() ? run.mode : run.mode + " " + run.policy;
}

std::string summary_table(const std::vector<ModeResults>& runs) {
  std::string out;
  char line[320];
  std::snprintf(line, sizeof line, "%-18s %8s %8s %6s %6s %6s %10s %10s %8s %9s %14s %9s\n", "mode",
                "episodes", "NE (m)", "SR", "OSR", "SPL", "VLM calls", "collisions", "time (s)", "diffusion",
                "late/inv/other", "plan (ms)");
  out += line;
  for (const ModeResults& run : runs) out += table_row(run);
  out += comparisons(runs);
  out += field_of_view_note(runs);
  out += vlm_outcome_note(runs);
  out += scene_breakdown(runs);
  return out;
}

Status write_summary(const std::string& out_dir, const std::vector<ModeResults>& runs, std::FILE* print_to) {
  // Episodes in id order, each mode's SPL at its episode's slot (NaN where a mode lacks it).
  std::set<std::uint64_t> ids;
  for (const ModeResults& run : runs)
    for (const EpisodeResult& r : run.results) ids.insert(r.episode.id);
  std::map<std::uint64_t, std::size_t> slot;
  SummaryPlot plot;
  plot.metric = "SPL";
  plot.value_max = 1.0;
  for (const std::uint64_t id : ids) {
    slot[id] = plot.episode_labels.size();
    plot.episode_labels.push_back(std::to_string(id));
  }
  for (const ModeResults& run : runs) {
    SummarySeries series;
    series.mode = run_label(run);
    series.values.assign(ids.size(), std::numeric_limits<double>::quiet_NaN());
    for (const EpisodeResult& r : run.results) series.values[slot[r.episode.id]] = r.metrics.spl;
    series.summary = means_of(run).metrics;
    plot.series.push_back(std::move(series));
  }
  const std::string png = out_dir + "/summary.png";
  if (Status s = write_png(png, draw_summary_plot(plot)); !s) return s;

  const std::string table = summary_table(runs);
  const std::string txt = out_dir + "/summary.txt";
  {
    std::ofstream out(txt, std::ios::trunc);
    out << table;
    if (!out) return {StatusCode::kIoError, "cannot write " + txt + ": check the folder and free space"};
  }
  if (print_to != nullptr) {
    std::fprintf(print_to, "\n%s", table.c_str());
    std::fprintf(print_to, "per-episode results: %s/%s\n", out_dir.c_str(), kJsonl);
    std::fprintf(print_to, "per-episode maps:    %s/<mode>-<episode id>.png\n", out_dir.c_str());
    std::fprintf(print_to, "summary plot:        %s (table: %s)\n", png.c_str(), txt.c_str());
  }
  return Status::ok();
}

}  // namespace robostral::sim
