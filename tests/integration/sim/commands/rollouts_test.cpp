// `robostral-sim rollouts` as a user runs it (the binary) against a scripted OpenAI-compatible
// server that samples by the request's seed and returns log-probabilities as vLLM does
// (tests/support/scripted_vlm.hpp): every call's record holds the request the server received (its
// images restored from the frame files, byte for byte), the script's answer and log-probabilities;
// rewards are −max(2, d) and advantages the group's standardised rewards (0 for equal rewards); the
// same seed writes the same bytes, shards union to the unsharded run, and bad options exit 2.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "planner/base64.hpp"
#include "sim/commands/rollouts/sampling_transport.hpp"
#include "tests/support/fake_openai_server.hpp"
#include "tests/support/run_command.hpp"
#include "tests/support/scratch_files.hpp"
#include "tests/support/scripted_vlm.hpp"

namespace robostral::sim::rollouts {
namespace {

namespace fs = std::filesystem;
using planner::testing::completion_with_logprobs;
using planner::testing::FakeOpenAiServer;
using planner::testing::FakeReply;
using planner::testing::image_count;
using planner::testing::request_seed;
using robostral::testing::CommandRun;
using robostral::testing::read_file_bytes;
using robostral::testing::scratch_path;

using Tokens = std::vector<std::pair<std::string, double>>;

// The script: a rollout whose sampling seed is odd points ahead on its first two calls and then
// says STOP; an even seed says STOP at once. Its tokens are the text in threes, each with a
// log-probability made from its place and the seed.
std::string scripted_text(const std::string& body) {
  const std::int64_t seed = request_seed(body);
  if (seed % 2 == 1 && image_count(body) < 3)
    return R"({"action":"point","u":0.5,"v":0.85,"dtheta":0.1,"dx":1,"dy":0})";
  return "STOP";
}
Tokens scripted_tokens(const std::string& text, std::int64_t seed) {
  Tokens out;
  for (std::size_t i = 0; i < text.size(); i += 3)
    out.emplace_back(text.substr(i, 3),
                     -0.01 * static_cast<double>(out.size() + 1) - 0.001 * static_cast<double>(seed % 5));
  return out;
}
FakeReply sampled(std::size_t, const std::string& body) {
  const std::string text = scripted_text(body);
  return FakeReply{200, completion_with_logprobs(text, scripted_tokens(text, request_seed(body)))};
}

CommandRun rollouts(const std::string& url, const std::string& arguments) {
  return robostral::testing::run_command(std::string(ROBOSTRAL_SIM) + " rollouts --vlm " + url + " " +
                                         arguments);
}

const std::string kRun =
    "--episodes 2 --scene apartment,connected_rooms --group 4 --temperature 0.7 --seed 5 --max-calls 6";

// Parsed in file order, keys kept in their written order (the request is compared byte for byte).
std::vector<nlohmann::ordered_json> lines_of(const fs::path& path) {
  std::vector<nlohmann::ordered_json> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::ordered_json::parse(line));
  return out;
}

// Every file under dir but the manifests (they name the command line): relative path → bytes.
std::map<std::string, std::string> files(const fs::path& dir) {
  std::map<std::string, std::string> out;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(dir)) {
    const std::string name = fs::relative(entry.path(), dir).string();
    if (entry.is_regular_file() && !name.ends_with(".json")) out[name] = read_file_bytes(entry.path());
  }
  return out;
}

// The lines of every file named <prefix>-*.jsonl, sorted.
std::vector<std::string> sorted_lines(const std::map<std::string, std::string>& all,
                                      const std::string& prefix) {
  std::vector<std::string> out;
  for (const auto& [name, text] : all) {
    if (!name.starts_with(prefix)) continue;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) out.push_back(line);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The request as the server received it: the record's, each frame file back as its data URL, and
// the sampling fields after the last field.
std::string body_sent(const nlohmann::ordered_json& call, const fs::path& dir) {
  nlohmann::ordered_json request = call["request"];
  for (nlohmann::ordered_json& message : request["messages"]) {
    if (!message["content"].is_array()) continue;
    for (nlohmann::ordered_json& part : message["content"]) {
      if (part["type"] != "image_url") continue;
      const std::string jpeg = read_file_bytes(dir / part["image_url"]["url"].get<std::string>());
      std::string url = "data:image/jpeg;base64,";
      planner::append_base64(std::span(reinterpret_cast<const std::uint8_t*>(jpeg.data()), jpeg.size()), url);
      part["image_url"]["url"] = url;
    }
  }
  return with_sampling_fields(request.dump(), call["seed"].get<std::uint64_t>());
}

TEST(RolloutsCommand, EachCallsRecordIsWhatTheServerReceivedAndAnswered) {
  FakeOpenAiServer server(sampled);
  const fs::path out = scratch_path("rollouts_records");
  const CommandRun run = rollouts(server.url(), kRun + " --out " + out.string());
  ASSERT_EQ(run.code, 0) << run.output;
  const std::vector<nlohmann::ordered_json> calls = lines_of(out / "calls-00000.jsonl");
  const auto requests = server.requests();
  ASSERT_EQ(calls.size(), requests.size());
  ASSERT_GE(calls.size(), 8u);
  for (std::size_t i = 0; i < calls.size(); ++i) {
    SCOPED_TRACE(i);
    const nlohmann::ordered_json& call = calls[i];
    const std::string& received = requests[i].body;
    EXPECT_EQ(body_sent(call, out), received);
    const nlohmann::json sent = nlohmann::json::parse(received);
    EXPECT_EQ(sent["temperature"], 0.7);
    EXPECT_EQ(sent["logprobs"], true);
    EXPECT_EQ(call["images"].size(), static_cast<std::size_t>(image_count(received)));
    EXPECT_EQ(call["answer"], scripted_text(received));
    const Tokens expected = scripted_tokens(scripted_text(received), request_seed(received));
    ASSERT_EQ(call["logprobs"].size(), expected.size());
    for (std::size_t t = 0; t < expected.size(); ++t) {
      EXPECT_EQ(call["logprobs"][t]["token"], expected[t].first);
      EXPECT_EQ(call["logprobs"][t]["logprob"].get<double>(), expected[t].second);
    }
    EXPECT_EQ(call["outcome"], "waypoint");
    EXPECT_EQ(call["finish_reason"], "stop");
  }
  fs::remove_all(out);
}

TEST(RolloutsCommand, RewardsAndAdvantagesAreComputedFromTheFinalDistances) {
  FakeOpenAiServer server(sampled);
  const fs::path out = scratch_path("rollouts_rewards");
  const CommandRun run = rollouts(server.url(), kRun + " --out " + out.string());
  ASSERT_EQ(run.code, 0) << run.output;
  const std::vector<nlohmann::ordered_json> lines = lines_of(out / "rollouts-00000.jsonl");
  ASSERT_EQ(lines.size(), 8u);
  std::map<std::uint64_t, std::vector<nlohmann::ordered_json>> groups;
  for (const nlohmann::ordered_json& line : lines)
    groups[line["episode"].get<std::uint64_t>()].push_back(line);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(lines[0]["scene"], "apartment");  // by scene
  EXPECT_EQ(lines[4]["scene"], "connected_rooms");
  for (const auto& [episode, group] : groups) {
    ASSERT_EQ(group.size(), 4u);
    double mean = 0.0;
    for (const nlohmann::ordered_json& r : group) {
      const double d = r["distance_to_goal_m"].get<double>();
      EXPECT_EQ(r["reward"].get<double>(), -std::max(2.0, d));
      EXPECT_EQ(r["stop_reason"], "stop");
      EXPECT_EQ(r["group"], 4);
      mean += r["reward"].get<double>() / 4.0;
    }
    double squares = 0.0;
    for (const nlohmann::ordered_json& r : group) squares += std::pow(r["reward"].get<double>() - mean, 2.0);
    const double sd = std::sqrt(squares / 4.0);
    for (const nlohmann::ordered_json& r : group) {
      const double expected = sd == 0.0 ? 0.0 : (r["reward"].get<double>() - mean) / (sd + 1e-6);
      EXPECT_NEAR(r["advantage"].get<double>(), expected, 1e-9);
    }
  }
  // Each call carries its rollout's reward and advantage; a rollout's calls are its "calls", the
  // last one its STOP, and one that stopped at once never moved.
  const std::vector<nlohmann::ordered_json> calls = lines_of(out / "calls-00000.jsonl");
  for (const nlohmann::ordered_json& r : lines) {
    std::vector<nlohmann::ordered_json> own;
    for (const nlohmann::ordered_json& call : calls)
      if (call["episode"] == r["episode"] && call["rollout"] == r["rollout"]) own.push_back(call);
    ASSERT_EQ(own.size(), r["calls"].get<std::size_t>());
    for (std::size_t k = 0; k < own.size(); ++k) {
      EXPECT_EQ(own[k]["call"], k);
      EXPECT_EQ(own[k]["reward"], r["reward"]);
      EXPECT_EQ(own[k]["advantage"], r["advantage"]);
    }
    EXPECT_EQ(own.back()["answer"], "STOP");
    if (own.size() == 1) {
      EXPECT_EQ(r["path_length_m"].get<double>(), 0.0);
    }
  }
  const nlohmann::json manifest = nlohmann::json::parse(read_file_bytes(out / "rollouts-00000.json"));
  EXPECT_EQ(manifest["rollouts"], 8);
  EXPECT_EQ(manifest["calls"], manifest["calls_with_logprobs"]);
  fs::remove_all(out);
}

TEST(RolloutsCommand, AGroupOfEqualRewardsHasAdvantageZero) {
  FakeOpenAiServer server([](std::size_t, const std::string& body) {
    return FakeReply{200, completion_with_logprobs("STOP", scripted_tokens("STOP", request_seed(body)))};
  });
  const fs::path out = scratch_path("rollouts_equal");
  const CommandRun run =
      rollouts(server.url(), "--episodes 1 --group 3 --temperature 1 --out " + out.string());
  ASSERT_EQ(run.code, 0) << run.output;
  const std::vector<nlohmann::ordered_json> lines = lines_of(out / "rollouts-00000.jsonl");
  ASSERT_EQ(lines.size(), 3u);
  for (const nlohmann::ordered_json& r : lines) {
    EXPECT_EQ(r["reward"], lines[0]["reward"]);
    EXPECT_EQ(r["advantage"].get<double>(), 0.0);
    EXPECT_FALSE(r["success"].get<bool>());
  }
  fs::remove_all(out);
}

TEST(RolloutsCommand, TheSameSeedWritesTheSameBytesAndShardsUnionToTheWhole) {
  FakeOpenAiServer server(sampled);
  const fs::path a = scratch_path("rollouts_same_a");
  const fs::path b = scratch_path("rollouts_same_b");
  const fs::path sharded = scratch_path("rollouts_sharded");
  ASSERT_EQ(rollouts(server.url(), kRun + " --out " + a.string()).code, 0);
  ASSERT_EQ(rollouts(server.url(), kRun + " --out " + b.string()).code, 0);
  ASSERT_EQ(rollouts(server.url(), kRun + " --shard 0/2 --out " + sharded.string()).code, 0);
  ASSERT_EQ(rollouts(server.url(), kRun + " --shard 1/2 --out " + sharded.string()).code, 0);
  const std::map<std::string, std::string> whole = files(a);
  EXPECT_EQ(whole, files(b));
  const std::map<std::string, std::string> parts = files(sharded);
  EXPECT_EQ(sorted_lines(parts, "rollouts-"), sorted_lines(whole, "rollouts-"));
  EXPECT_EQ(sorted_lines(parts, "calls-"), sorted_lines(whole, "calls-"));
  for (const auto& [name, bytes] : whole) {
    if (name.starts_with("frames/")) {
      EXPECT_EQ(parts.at(name), bytes) << name;
    }
  }
  EXPECT_TRUE(parts.contains("rollouts-00001.jsonl"));
  for (const fs::path& dir : {a, b, sharded}) fs::remove_all(dir);
}

TEST(RolloutsCommand, BadOptionsAreUsageErrors) {
  const fs::path out = scratch_path("rollouts_bad");
  const std::pair<std::string, std::string> cases[] = {
      {"--episodes 1 --group 0 --temperature 1", "--group"},
      {"--episodes 1 --group 2 --temperature 3", "--temperature"},
      {"--episodes 1 --group 2 --temperature 1 --shard 2/2", "--shard"},
      {"--episodes 1 --group 2 --temperature 1 --format nope", "--format"}};
  for (const auto& [arguments, named] : cases) {
    const CommandRun run = rollouts("http://127.0.0.1:1", arguments + " --out " + out.string());
    EXPECT_EQ(run.code, 2) << arguments << ": " << run.output;
    EXPECT_NE(run.output.find(named), std::string::npos) << arguments << ": " << run.output;
  }
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace robostral::sim::rollouts
