// The `dds.security` sub-section and robostral-nav's --security file: every file checked when the
// configuration loads, with the file, line, key and path of what is wrong.
#include "daemon/config/dds_security_section.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "daemon/config/daemon_config.hpp"

namespace robostral {
namespace {

namespace fs = std::filesystem;

class DdsSecuritySection : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) / ("dds-security-section-" + std::to_string(getpid()));
    fs::create_directories(dir_);
    write("ca.pem", "-----BEGIN CERTIFICATE-----\nMIIB\n-----END CERTIFICATE-----\n");
    write("cert.pem", "-----BEGIN CERTIFICATE-----\nMIIC\n-----END CERTIFICATE-----\n");
    write("key.pem", "-----BEGIN PRIVATE KEY-----\nMIGH\n-----END PRIVATE KEY-----\n");
    write("governance.p7s", "MIME-Version: 1.0\nContent-Type: multipart/signed\n");
    write("governance.xml", "<?xml version=\"1.0\"?><dds/>\n");
    write("permissions.p7s", "MIME-Version: 1.0\nContent-Type: multipart/signed\n");
    write("password", "s3cret\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // The six keys as YAML flow mapping entries, with `governance` replaceable.
  std::string keys(const std::string& governance = "governance.p7s") const {
    return "identity_ca: " + path("ca.pem") + ", identity_certificate: " + path("cert.pem") +
           ", private_key: " + path("key.pem") + ", permissions_ca: " + path("ca.pem") +
           ", governance: " + path(governance) + ", permissions: " + path("permissions.p7s");
  }

  fs::path dir_;
};

TEST_F(DdsSecuritySection, AbsentMeansPlainDds) {
  const Result<DaemonConfig> config = parse_config("dds: {domain_id: 3}\n", "robot.yaml");
  ASSERT_TRUE(config) << config.status().message();
  EXPECT_FALSE(config->dds.security.enabled());
}

TEST_F(DdsSecuritySection, EveryKeyIsRead) {
  const Result<DaemonConfig> config =
      parse_config("dds:\n  security: {" + keys() + ", password_file: " + path("password") +
                       ", plugin_dir: " + dir_.string() + "}\n",
                   "robot.yaml");
  ASSERT_TRUE(config) << config.status().message();
  const DdsSecurityConfig& security = config->dds.security;
  EXPECT_TRUE(security.enabled());
  EXPECT_EQ(security.identity_ca, path("ca.pem"));
  EXPECT_EQ(security.identity_certificate, path("cert.pem"));
  EXPECT_EQ(security.private_key, path("key.pem"));
  EXPECT_EQ(security.permissions_ca, path("ca.pem"));
  EXPECT_EQ(security.governance, path("governance.p7s"));
  EXPECT_EQ(security.permissions, path("permissions.p7s"));
  EXPECT_EQ(security.password, "s3cret");
  EXPECT_EQ(security.plugin_dir, dir_.string());
}

TEST_F(DdsSecuritySection, AMissingFileNamesTheLineTheKeyAndThePath) {
  const Result<DaemonConfig> config =
      parse_config("dds:\n  domain_id: 3\n  security: {" + keys("gone.p7s") + "}\n", "robot.yaml");
  ASSERT_FALSE(config);
  const std::string message = config.status().message();
  EXPECT_NE(message.find("robot.yaml:3:"), std::string::npos) << message;
  EXPECT_NE(message.find("dds.security.governance: cannot read '" + path("gone.p7s") + "'"),
            std::string::npos)
      << message;
}

TEST_F(DdsSecuritySection, AMissingKeyIsAnError) {
  const Result<DaemonConfig> config =
      parse_config("dds:\n  security: {identity_ca: " + path("ca.pem") + "}\n", "robot.yaml");
  ASSERT_FALSE(config);
  EXPECT_NE(config.status().message().find("dds.security.identity_certificate: required key is missing"),
            std::string::npos)
      << config.status().message();
}

TEST_F(DdsSecuritySection, TheUnsignedXmlIsRefusedWithWhatToGiveInstead) {
  const Result<DaemonConfig> config =
      parse_config("dds:\n  security: {" + keys("governance.xml") + "}\n", "robot.yaml");
  ASSERT_FALSE(config);
  EXPECT_NE(config.status().message().find("is not a signed document"), std::string::npos)
      << config.status().message();
  EXPECT_NE(config.status().message().find("openssl smime -sign"), std::string::npos)
      << config.status().message();
}

TEST_F(DdsSecuritySection, AKeyWhereTheCertificateBelongsIsRefused) {
  std::string yaml = keys();
  yaml.replace(yaml.find(path("cert.pem")), path("cert.pem").size(), path("key.pem"));
  const Result<DaemonConfig> config = parse_config("dds:\n  security: {" + yaml + "}\n", "robot.yaml");
  ASSERT_FALSE(config);
  EXPECT_NE(config.status().message().find("dds.security.identity_certificate"), std::string::npos)
      << config.status().message();
  EXPECT_NE(config.status().message().find("is not a PEM certificate"), std::string::npos)
      << config.status().message();
}

TEST_F(DdsSecuritySection, UnknownKeysFail) {
  const Result<DaemonConfig> config =
      parse_config("dds:\n  security: {" + keys() + ", identity_key: x}\n", "robot.yaml");
  ASSERT_FALSE(config);
  EXPECT_NE(config.status().message().find("dds.security.identity_key: unknown key"), std::string::npos)
      << config.status().message();
}

TEST_F(DdsSecuritySection, RelativePathsAreTakenFromTheWorkingDirectory) {
  const fs::path before = fs::current_path();
  fs::current_path(dir_);
  const Result<DaemonConfig> config = parse_config(
      "dds:\n  security: {identity_ca: ca.pem, identity_certificate: ./cert.pem, private_key: key.pem,"
      " permissions_ca: ca.pem, governance: governance.p7s, permissions: permissions.p7s}\n",
      "robot.yaml");
  fs::current_path(before);
  ASSERT_TRUE(config) << config.status().message();
  EXPECT_EQ(config->dds.security.identity_certificate, path("cert.pem"));
}

TEST_F(DdsSecuritySection, TheSecurityFileOfRobostralNavHasTheSameKeys) {
  // One key per line, as scripts/dds-security-certs writes it.
  std::string block = keys();
  for (std::size_t at = block.find(", "); at != std::string::npos; at = block.find(", ", at)) {
    block.replace(at, 2, "\n");
  }
  write("operator.yaml", block + "\n");
  const Result<DdsSecurityConfig> security = load_dds_security(path("operator.yaml"));
  ASSERT_TRUE(security) << security.status().message();
  EXPECT_EQ(security->permissions, path("permissions.p7s"));

  write("typo.yaml", block + "\npermission: x\n");
  const Result<DdsSecurityConfig> typo = load_dds_security(path("typo.yaml"));
  ASSERT_FALSE(typo);
  EXPECT_NE(typo.status().message().find(path("typo.yaml") + ":"), std::string::npos)
      << typo.status().message();
  EXPECT_NE(typo.status().message().find("permission: unknown key"), std::string::npos)
      << typo.status().message();

  EXPECT_FALSE(load_dds_security(path("none.yaml")));
}

}  // namespace
}  // namespace robostral
