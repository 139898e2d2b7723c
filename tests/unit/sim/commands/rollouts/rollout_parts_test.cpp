// The parts of `robostral-sim rollouts` (sim/commands/rollouts): the reward −max(2, d), group-relative
// advantages against values worked out by hand (and 0 for a group of equal rewards), the sampling
// fields added after the planner's last field, the calls' seeds, vLLM's log-probabilities read from a
// reply, the request's images replaced by frame files, and episodes ordered by scene.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "sim/commands/rollouts/group_advantage.hpp"
#include "sim/commands/rollouts/rollout_record.hpp"
#include "sim/commands/rollouts/rollout_run.hpp"
#include "sim/commands/rollouts/sampling_transport.hpp"
#include "tests/support/scripted_vlm.hpp"

namespace robostral::sim::rollouts {
namespace {

TEST(RolloutReward, IsMinusTheDistanceButNeverAboveMinusTwo) {
  EXPECT_EQ(rollout_reward(0.0), -2.0);
  EXPECT_EQ(rollout_reward(1.99), -2.0);
  EXPECT_EQ(rollout_reward(2.0), -2.0);
  EXPECT_EQ(rollout_reward(5.25), -5.25);
}

TEST(GroupAdvantages, AreTheRewardsStandardisedWithinTheGroup) {
  // Rewards −2, −4: mean −3, population standard deviation 1.
  const std::vector<double> two = group_advantages({-2.0, -4.0});
  ASSERT_EQ(two.size(), 2u);
  EXPECT_DOUBLE_EQ(two[0], 1.0 / (1.0 + kAdvantageEpsilon));
  EXPECT_DOUBLE_EQ(two[1], -1.0 / (1.0 + kAdvantageEpsilon));
  // −2, −2, −5, −3: mean −3, squares 1 + 1 + 4 + 0 = 6, std sqrt(6 / 4).
  const std::vector<double> four = group_advantages({-2.0, -2.0, -5.0, -3.0});
  const double sd = std::sqrt(1.5);
  EXPECT_DOUBLE_EQ(four[0], 1.0 / (sd + kAdvantageEpsilon));
  EXPECT_DOUBLE_EQ(four[1], 1.0 / (sd + kAdvantageEpsilon));
  EXPECT_DOUBLE_EQ(four[2], -2.0 / (sd + kAdvantageEpsilon));
  EXPECT_DOUBLE_EQ(four[3], 0.0);
  double sum = 0.0;
  for (const double a : four) sum += a;
  EXPECT_NEAR(sum, 0.0, 1e-12);
}

TEST(GroupAdvantages, AGroupOfEqualRewardsHasAdvantageZero) {
  // 0.1 + 0.2-like sums would round: equal rewards still give exactly 0.
  for (const std::vector<double>& rewards : std::vector<std::vector<double>>{
           {-2.0, -2.0, -2.0}, {-7.3, -7.3, -7.3, -7.3, -7.3, -7.3, -7.3}, {-4.1}, {}}) {
    for (const double a : group_advantages(rewards)) EXPECT_EQ(a, 0.0);
    EXPECT_EQ(group_advantages(rewards).size(), rewards.size());
  }
}

TEST(SamplingFields, GoAfterThePlannersLastFieldSoItsPrefixStays) {
  const std::string body = R"({"model":"m","messages":[{"role":"user","content":"x"}]})";
  const std::string sent = with_sampling_fields(body, 42);
  EXPECT_EQ(sent, R"({"model":"m","messages":[{"role":"user","content":"x"}],"logprobs":true,"seed":42})");
  EXPECT_EQ(sent.compare(0, body.size() - 1, body, 0, body.size() - 1), 0);
  EXPECT_EQ(planner::testing::request_seed(sent), 42);
}

TEST(CallSeeds, AreFixedByRunEpisodeRolloutAndCallAndDifferAcrossThem) {
  EXPECT_EQ(call_seed(1, 3, 2, 5), call_seed(1, 3, 2, 5));
  std::set<std::uint64_t> seen;
  for (std::uint64_t run = 1; run <= 2; ++run)
    for (std::uint64_t episode = 0; episode < 4; ++episode)
      for (int rollout = 0; rollout < 4; ++rollout)
        for (int call = 0; call < 4; ++call) {
          const std::uint64_t seed = call_seed(run, episode, rollout, call);
          EXPECT_LT(seed, std::uint64_t{1} << 31);  // a 32-bit signed int on any server
          seen.insert(seed);
        }
  EXPECT_EQ(seen.size(), 2u * 4u * 4u * 4u);
}

TEST(ReplyLogprobs, AreVllmsTokensAndLogprobsInOrder) {
  const std::string reply = planner::testing::completion_with_logprobs("STOP", {{"ST", -0.25}, {"OP", -1.5}});
  const std::optional<std::vector<TokenLogprob>> tokens = reply_logprobs(reply);
  ASSERT_TRUE(tokens);
  ASSERT_EQ(tokens->size(), 2u);
  EXPECT_EQ((*tokens)[0].token, "ST");
  EXPECT_EQ((*tokens)[0].logprob, -0.25);
  EXPECT_EQ((*tokens)[1].token, "OP");
  EXPECT_EQ((*tokens)[1].logprob, -1.5);
  EXPECT_FALSE(reply_logprobs(R"({"choices":[{"message":{"content":"STOP"}}]})"));  // none asked or given
  EXPECT_FALSE(reply_logprobs("not json"));
}

TEST(RequestWithFrameFiles, ReplacesEachImageInOrderAndKeepsTheRest) {
  const std::string body =
      R"({"model":"m","temperature":0.7,"messages":[{"role":"system","content":"s"},{"role":"user","content":[)"
      R"({"type":"text","text":"go"},{"type":"image_url","image_url":{"url":"data:image/jpeg;base64,AAAA"},"uuid":"cam0/1"},)"
      R"({"type":"image_url","image_url":{"url":"data:image/jpeg;base64,BBBB"},"uuid":"cam0/2"},)"
      R"({"type":"text","text":"where?"}]}]})";
  const Result<nlohmann::ordered_json> request =
      request_with_frame_files(body, {"frames/a.jpg", "frames/b.jpg"});
  ASSERT_TRUE(request) << request.status().to_string();
  const std::string expected =
      R"({"model":"m","temperature":0.7,"messages":[{"role":"system","content":"s"},{"role":"user","content":[)"
      R"({"type":"text","text":"go"},{"type":"image_url","image_url":{"url":"frames/a.jpg"},"uuid":"cam0/1"},)"
      R"({"type":"image_url","image_url":{"url":"frames/b.jpg"},"uuid":"cam0/2"},)"
      R"({"type":"text","text":"where?"}]}]})";
  EXPECT_EQ(request->dump(), expected);  // key order and numbers as the planner wrote them
  EXPECT_FALSE(request_with_frame_files(body, {"frames/a.jpg"}));
  EXPECT_FALSE(request_with_frame_files("{", {}));
}

TEST(RolloutFramePath, NamesEpisodeRolloutAndCall) {
  EXPECT_EQ(rollout_frame_path(12, 3, 7), "frames/00000012/003/0007.jpg");
  EXPECT_EQ(rollouts_file_name(2), "rollouts-00002.jsonl");
  EXPECT_EQ(calls_file_name(2), "calls-00002.jsonl");
  EXPECT_EQ(manifest_file_name(2), "rollouts-00002.json");
}

TEST(OrderedByScene, GroupsEachScenesEpisodesInFirstAppearanceOrder) {
  std::vector<Episode> episodes(5);
  const char* scenes[] = {"office_corridor", "apartment", "office_corridor", "generated:3", "apartment"};
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    episodes[i].id = i;
    episodes[i].scene = scenes[i];
  }
  const std::vector<Episode> ordered = ordered_by_scene(episodes);
  std::vector<std::uint64_t> ids;
  ids.reserve(ordered.size());
  for (const Episode& e : ordered) ids.push_back(e.id);
  EXPECT_EQ(ids, (std::vector<std::uint64_t>{0, 2, 1, 4, 3}));
}

}  // namespace
}  // namespace robostral::sim::rollouts
