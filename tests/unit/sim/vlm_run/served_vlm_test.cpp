// The served VLM's command-line options (sim/vlm_run/served_vlm.hpp): --vlm's forms of the endpoint,
// the format names both ways, what is refused and why, and the planner section they give.
#include "sim/vlm_run/served_vlm.hpp"

#include <gtest/gtest.h>

#include <cstdlib>

namespace robostral::sim {
namespace {

TEST(ServedVlm, TheEndpointIsCompletedFromAHostAVersionPathOrGivenWhole) {
  EXPECT_EQ(*chat_completions_url("http://127.0.0.1:8000"), "http://127.0.0.1:8000/v1/chat/completions");
  EXPECT_EQ(*chat_completions_url("http://127.0.0.1:8000/"), "http://127.0.0.1:8000/v1/chat/completions");
  EXPECT_EQ(*chat_completions_url("https://vlm.example/v1"), "https://vlm.example/v1/chat/completions");
  EXPECT_EQ(*chat_completions_url("http://h:1/api/v1/chat/completions"),
            "http://h:1/api/v1/chat/completions");
  EXPECT_FALSE(chat_completions_url("ftp://h:1"));
  EXPECT_FALSE(chat_completions_url("127.0.0.1:8000"));
}

TEST(ServedVlm, FormatNamesRoundTrip) {
  for (const char* name : {"native", "molmo", "molmo2", "qwen2_5_vl", "qwen2_vl", "qwen3_vl"}) {
    const Result<OutputFormat> format = parse_output_format(name);
    ASSERT_TRUE(format) << name;
    EXPECT_EQ(output_format_name(*format), name);
  }
  EXPECT_FALSE(parse_output_format("qwen"));
}

TEST(ServedVlm, BadOptionsAreRefusedWithTheOptionNamed) {
  EXPECT_EQ(served_vlm_error({}), "");
  EXPECT_NE(served_vlm_error({"", "m", "", ""}).find("--vlm URL"), std::string::npos);
  EXPECT_NE(served_vlm_error({"ftp://x", "", "", ""}).find("--vlm"), std::string::npos);
  EXPECT_NE(served_vlm_error({"http://x", "", "bogus", ""}).find("--format"), std::string::npos);
  ::unsetenv("SERVED_VLM_TEST_UNSET");
  EXPECT_NE(served_vlm_error({"http://x", "", "", "SERVED_VLM_TEST_UNSET"}).find("SERVED_VLM_TEST_UNSET"),
            std::string::npos);
  ::setenv("SERVED_VLM_TEST_SET", "k", 1);
  EXPECT_EQ(served_vlm_error({"http://x", "m", "molmo", "SERVED_VLM_TEST_SET"}), "");
}

TEST(ServedVlm, TheOptionsGoOverThePlannerSection) {
  PlannerConfig planner;
  planner.api_key_file = "/etc/key";
  apply_served_vlm({"http://10.0.0.2:8000", "nav-7b", "qwen2_5_vl", "KEY_VAR"}, planner);
  EXPECT_EQ(planner.url, "http://10.0.0.2:8000/v1/chat/completions");
  EXPECT_EQ(planner.model, "nav-7b");
  EXPECT_EQ(planner.output_format, OutputFormat::kQwen25Vl);
  EXPECT_EQ(planner.api_key_env, "KEY_VAR");
  EXPECT_EQ(planner.api_key_file, "");  // the key from the variable only

  PlannerConfig kept;
  kept.model = "configured";
  apply_served_vlm({"http://h:1", "", "", ""}, kept);
  EXPECT_EQ(kept.model, "configured");
  EXPECT_EQ(kept.output_format, OutputFormat::kNative);
}

}  // namespace
}  // namespace robostral::sim
