// The checks on commands from DDS: instruction size, UTF-8, control characters, finite teleop and
// the per-topic token bucket; and the status JSON that reports what was rejected.
#include "daemon/api/command_checks.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "daemon/api/diagnostics.hpp"
#include "daemon/api/status_report.hpp"

namespace robostral::api {
namespace {

TEST(CommandChecks, AcceptsOrdinaryInstructionsInAnyLanguage) {
  RejectReason reason{};
  EXPECT_TRUE(check_instruction("go to the kitchen and stop at the fridge", 1000, reason));
  EXPECT_TRUE(check_instruction("geh in die Küche\nund warte", 1000, reason));
  EXPECT_TRUE(check_instruction("去厨房 🚪", 1000, reason));
}

TEST(CommandChecks, RefusesOversizeEmptyGarbageAndControlCharacters) {
  RejectReason reason{};
  EXPECT_FALSE(check_instruction(std::string(1001, 'a'), 1000, reason));
  EXPECT_EQ(reason, RejectReason::kTooLong);
  EXPECT_TRUE(check_instruction(std::string(1000, 'a'), 1000, reason));
  EXPECT_FALSE(check_instruction("   \n\t", 1000, reason));
  EXPECT_EQ(reason, RejectReason::kEmpty);
  EXPECT_FALSE(check_instruction("", 1000, reason));
  EXPECT_EQ(reason, RejectReason::kEmpty);
  EXPECT_FALSE(check_instruction("go \xff\xfe there", 1000, reason));
  EXPECT_EQ(reason, RejectReason::kInvalidUtf8);
  EXPECT_FALSE(check_instruction("go\x1b[2J there", 1000, reason));
  EXPECT_EQ(reason, RejectReason::kControlChars);
}

TEST(CommandChecks, StrictUtf8) {
  EXPECT_TRUE(valid_utf8("plain"));
  EXPECT_TRUE(valid_utf8("\xc3\xa9"));           // é
  EXPECT_FALSE(valid_utf8("\xc0\xaf"));          // overlong '/'
  EXPECT_FALSE(valid_utf8("\xed\xa0\x80"));      // a UTF-16 surrogate
  EXPECT_FALSE(valid_utf8("\xf4\x90\x80\x80"));  // above U+10FFFF
  EXPECT_FALSE(valid_utf8("\xe2\x82"));          // truncated
  EXPECT_FALSE(valid_utf8("\x80"));              // a lone continuation byte
}

TEST(CommandChecks, NonFiniteTwistsAreCaught) {
  EXPECT_TRUE(finite({0.1, 0.0, -0.2}));
  EXPECT_FALSE(finite({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0}));
  EXPECT_FALSE(finite({0.0, 0.0, std::numeric_limits<double>::infinity()}));
}

TEST(CommandChecks, TokenBucketAllowsABurstThenTheSustainedRate) {
  TokenBucket bucket(5.0, 3);
  const Timestamp t = seconds(10.0);
  EXPECT_TRUE(bucket.allow(t));
  EXPECT_TRUE(bucket.allow(t));
  EXPECT_TRUE(bucket.allow(t));
  EXPECT_FALSE(bucket.allow(t));
  EXPECT_FALSE(bucket.allow(t + millis(100)));  // half a token
  EXPECT_TRUE(bucket.allow(t + millis(200)));   // one token at 5 per second
  EXPECT_FALSE(bucket.allow(t + millis(200)));
  // Never more than the burst, however long it was quiet.
  const Timestamp later = t + seconds(100.0);
  int allowed = 0;
  for (int i = 0; i < 10; ++i) allowed += bucket.allow(later) ? 1 : 0;
  EXPECT_EQ(allowed, 3);
}

TEST(StatusJson, CarriesStateRejectsAndTheLastInstruction) {
  StatusInputs in;
  in.state = "navigating";
  in.reason = "instruction: go";
  in.control_mode = "tracking";
  in.instruction = "go";
  in.pose = {1.0, 2.0, 0.5};
  Waypoint w;
  w.seq = 4;
  w.mode = WaypointMode::kDisplacement;
  w.dx_m = 1.5;
  in.waypoint = w;
  in.waypoint_target = {2.5, 2.0, 0.5};
  in.rejects.add(RejectReason::kTooLong);
  in.rejects.add(RejectReason::kRateLimited);
  in.rejects.add(RejectReason::kRateLimited);
  in.commands.instruction = 3;
  in.last_instruction = LastInstruction{3, "go \xff", false, "invalid_utf8"};
  const nlohmann::json j = nlohmann::json::parse(status_json(in));
  EXPECT_EQ(j["state"], "navigating");
  EXPECT_EQ(j["control_mode"], "tracking");
  EXPECT_EQ(j["teleop"], false);
  EXPECT_DOUBLE_EQ(j["pose"]["x"].get<double>(), 1.0);
  EXPECT_EQ(j["waypoint"]["seq"], 4);
  EXPECT_EQ(j["waypoint"]["mode"], "displacement");
  EXPECT_DOUBLE_EQ(j["waypoint"]["target"]["x"].get<double>(), 2.5);
  EXPECT_EQ(j["rejects"]["too_long"], 1);
  EXPECT_EQ(j["rejects"]["rate_limited"], 2);
  EXPECT_EQ(j["rejects"]["total"], 3);
  EXPECT_EQ(j["commands"]["instruction"], 3);
  EXPECT_EQ(j["last_instruction"]["accepted"], false);
  EXPECT_EQ(j["last_instruction"]["reason"], "invalid_utf8");
  EXPECT_TRUE(j["faults"].is_array());
}

TEST(DiagnosticsReport, OneStatusPerConcernWithNumbersAsText) {
  DiagnosticsFigures f;
  f.control_hz = 100.0;
  f.policy_hz = 10.0;
  f.control_wake.p99_ns = 250'000;
  f.telemetry_drops = 2;
  f.state = "fault";
  f.state_reason = "fault: feedback_timeout";
  const DiagnosticsReport report = make_report(f, "test-bot");
  ASSERT_EQ(report.status.size(), 4U);
  EXPECT_EQ(report.status[0].name, "robostral/threads");
  EXPECT_EQ(report.status[0].hardware_id, "test-bot");
  EXPECT_EQ(report.status[0].values[0].key, "control_hz");
  EXPECT_EQ(report.status[0].values[0].value, "100.00");
  EXPECT_EQ(report.status[1].name, "robostral/control_latency");
  bool found = false;
  for (const auto& kv : report.status[1].values) found |= kv.key == "wake_p99_us" && kv.value == "250.00";
  EXPECT_TRUE(found);
  EXPECT_EQ(report.status[2].level, DiagnosticsReport::kWarn);   // drops
  EXPECT_EQ(report.status[3].level, DiagnosticsReport::kError);  // fault
  EXPECT_EQ(report.status[3].message, "fault: feedback_timeout");
}

}  // namespace
}  // namespace robostral::api
