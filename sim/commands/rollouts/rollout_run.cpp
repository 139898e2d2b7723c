// One shard of rollouts (sim/commands/rollouts/rollout_run.hpp).
#include "sim/commands/rollouts/rollout_run.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "planner/vlm_client.hpp"
#include "sim/commands/dataset/manifest_files.hpp"
#include "sim/commands/dataset/vlm_record.hpp"
#include "sim/commands/rollouts/group_advantage.hpp"
#include "sim/commands/rollouts/rollout_record.hpp"
#include "sim/commands/rollouts/sampling_transport.hpp"
#include "sim/report/episode_report.hpp"
#include "sim/vlm_run/vlm_teleport_episode.hpp"

namespace robostral::sim::rollouts {
namespace {

namespace fs = std::filesystem;

// "<stem>-KKKKK<extension>"
std::string numbered(const std::string& stem, std::size_t shard, const std::string& extension) {
  char number[16];
  std::snprintf(number, sizeof number, "%05zu", shard);
  return stem + "-" + number + extension;
}

Status write_bytes(const fs::path& path, const std::vector<std::uint8_t>& bytes) {
  std::error_code ec;
  fs::create_directories(path.parent_path(), ec);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) return Status(StatusCode::kIoError, "cannot write " + path.string());
  return {};
}

// What one rollout leaves before its group is scored: its result and its calls' lines.
struct Rollout {
  EpisodeResult result;
  std::vector<nlohmann::ordered_json> calls;
};

class ShardRun {
 public:
  ShardRun(const RolloutRunOptions& options, planner::ChatTransport& client)
      : o_(options), sampling_(client) {
    settings_.group = options.group;
    settings_.temperature = options.temperature;
    settings_.seed = options.seed;
    settings_.model = options.config.planner.model;
    settings_.format = options.format;
  }

  Status open() {
    rollouts_.open(fs::path(o_.out) / rollouts_file_name(o_.shard.index), std::ios::binary | std::ios::trunc);
    calls_.open(fs::path(o_.out) / calls_file_name(o_.shard.index), std::ios::binary | std::ios::trunc);
    if (!rollouts_ || !calls_) return Status(StatusCode::kIoError, "cannot write into " + o_.out);
    return {};
  }

  Status group(const Episode& episode) {
    Result<Scene> scene = load_episode_scene(episode);
    if (!scene) return scene.status();
    VlmTeleportOptions teleport;
    teleport.planner = o_.config.planner;
    teleport.camera = vlm_episode_camera(episode, o_.config);
    teleport.max_calls = o_.max_calls;
    std::vector<Rollout> rollouts(o_.group);
    for (std::size_t g = 0; g < o_.group; ++g) {
      const int rollout = static_cast<int>(g);
      sampling_.start_rollout(o_.seed, episode.id, rollout);
      const auto on_call = [&](const VlmTeleportCall& call) {
        return record_call(episode, rollout, call, rollouts[g]);
      };
      Result<EpisodeResult> result = run_vlm_teleport_episode(*scene, episode, teleport, sampling_, on_call);
      if (!result) return result.status();
      rollouts[g].result = std::move(result).value();
    }
    return write_group(rollouts);
  }

  Status finish() {
    rollouts_.close();
    calls_.close();
    if (!rollouts_ || !calls_) return Status(StatusCode::kIoError, "cannot finish the files in " + o_.out);
    const double n = static_cast<double>(std::max<std::size_t>(counts_.rollouts, 1));
    const nlohmann::json manifest = {
        {"command", o_.command_line},
        {"shard", {{"index", o_.shard.index}, {"count", o_.shard.count}}},
        {"url", o_.config.planner.url},
        {"model", settings_.model},
        {"format", settings_.format},
        {"group", o_.group},
        {"temperature", o_.temperature},
        {"seed", o_.seed},
        {"max_calls", o_.max_calls},
        {"episodes", counts_.episodes},
        {"rollouts", counts_.rollouts},
        {"calls", counts_.calls},
        {"calls_with_logprobs", counts_.calls_with_logprobs},
        {"mean_reward", counts_.reward_sum / n},
        {"success_rate", static_cast<double>(counts_.successes) / n},
        {"files", {rollouts_file_name(o_.shard.index), calls_file_name(o_.shard.index)}}};
    return dataset::write_json_file(fs::path(o_.out) / manifest_file_name(o_.shard.index), manifest);
  }

  const RolloutCounts& counts() const { return counts_; }

 private:
  // The call's frame as sent, and its line with the request's images as the frames' files.
  Status record_call(const Episode& episode, int rollout, const VlmTeleportCall& call, Rollout& out) {
    const planner::FrameHistory& history = *call.history;
    Result<std::vector<std::uint8_t>> jpeg = dataset::frame_jpeg(history.newest());
    if (!jpeg) return jpeg.status();
    const std::string path = rollout_frame_path(episode.id, rollout, call.index);
    if (Status s = write_bytes(fs::path(o_.out) / path, *jpeg); !s) return s;
    CallRecord record;
    record.episode = episode.id;
    record.rollout = rollout;
    record.call = call.index;
    record.seed = sampling_.last_seed();
    record.pose = call.pose;
    // The driver's frames are numbered 1, 2, ... one per call: frame id k is call k − 1's.
    for (std::size_t i = 0; i < history.size(); ++i)
      record.images.push_back(
          rollout_frame_path(episode.id, rollout, static_cast<int>(history.at(i).frame_id) - 1));
    Result<nlohmann::ordered_json> request =
        request_with_frame_files(sampling_.last_request(), record.images);
    if (!request) return request.status();
    record.request = std::move(request).value();
    record.exchange = call.exchange;
    out.calls.push_back(call_json(record));
    return {};
  }

  Status write_group(std::vector<Rollout>& rollouts) {
    std::vector<double> rewards;
    rewards.reserve(rollouts.size());
    for (const Rollout& r : rollouts) rewards.push_back(rollout_reward(r.result.metrics.navigation_error_m));
    const std::vector<double> advantages = group_advantages(rewards);
    for (std::size_t g = 0; g < rollouts.size(); ++g) {
      for (nlohmann::ordered_json& call : rollouts[g].calls) {
        call["reward"] = rewards[g];
        call["advantage"] = advantages[g];
        if (!call["logprobs"].is_null()) ++counts_.calls_with_logprobs;
        calls_ << call.dump() << '\n';
        ++counts_.calls;
      }
      rollouts_ << rollout_json(rollouts[g].result, static_cast<int>(g), settings_, rewards[g], advantages[g])
                       .dump()
                << '\n';
      ++counts_.rollouts;
      counts_.reward_sum += rewards[g];
      if (rollouts[g].result.metrics.success) ++counts_.successes;
    }
    ++counts_.episodes;
    if (!rollouts_ || !calls_) return Status(StatusCode::kIoError, "cannot write into " + o_.out);
    return {};
  }

  const RolloutRunOptions& o_;
  SamplingTransport sampling_;
  RolloutSettings settings_;
  std::ofstream rollouts_;
  std::ofstream calls_;
  RolloutCounts counts_;
};

}  // namespace

std::vector<Episode> ordered_by_scene(std::vector<Episode> episodes) {
  std::vector<std::string> scenes;
  for (const Episode& e : episodes)
    if (std::find(scenes.begin(), scenes.end(), e.scene) == scenes.end()) scenes.push_back(e.scene);
  const auto rank = [&scenes](const Episode& e) {
    return std::find(scenes.begin(), scenes.end(), e.scene) - scenes.begin();
  };
  std::stable_sort(episodes.begin(), episodes.end(),
                   [&rank](const Episode& a, const Episode& b) { return rank(a) < rank(b); });
  return episodes;
}

Result<RolloutCounts> run_rollout_shard(const RolloutRunOptions& options,
                                        const std::vector<Episode>& episodes) {
  std::error_code ec;
  fs::create_directories(options.out, ec);
  if (ec) return Status(StatusCode::kIoError, "cannot create " + options.out + ": " + ec.message());
  Result<std::unique_ptr<planner::VlmClient>> client = planner::VlmClient::create(options.config.planner);
  if (!client) return client.status();
  ShardRun run(options, **client);
  if (Status s = run.open(); !s) return s;
  for (std::size_t e = 0; e < episodes.size(); ++e) {
    if (!options.shard.takes(e)) continue;
    if (Status s = run.group(episodes[e]); !s)
      return Status(s.code(), "episode " + std::to_string(episodes[e].id) + ": " + s.message());
  }
  if (Status s = run.finish(); !s) return s;
  return run.counts();
}

std::string rollouts_file_name(std::size_t shard) {
  return numbered("rollouts", shard, ".jsonl");
}

std::string calls_file_name(std::size_t shard) {
  return numbered("calls", shard, ".jsonl");
}

std::string manifest_file_name(std::size_t shard) {
  return numbered("rollouts", shard, ".json");
}

}  // namespace robostral::sim::rollouts
