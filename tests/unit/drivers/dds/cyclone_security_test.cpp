// The <Security> element Cyclone gets from DdsSecurityConfig: every file as a file: URI, the three
// builtin plugins by absolute path, the password only when there is one, nothing without security.
#include "drivers/dds/cyclone_security.hpp"

#include <gtest/gtest.h>

#include <string>

#include "drivers/dds/cyclone_xml.hpp"

namespace robostral::dds {
namespace {

DdsSecurityConfig files() {
  DdsSecurityConfig config;
  config.identity_ca = "/etc/robostral/ca.pem";
  config.identity_certificate = "/etc/robostral/navd/cert.pem";
  config.private_key = "/etc/robostral/navd/key.pem";
  config.permissions_ca = "/etc/robostral/ca.pem";
  config.governance = "/etc/robostral/governance.p7s";
  config.permissions = "/etc/robostral/navd/permissions.p7s";
  config.plugin_dir = "/opt/cyclone/lib";
  return config;
}

TEST(CycloneSecurity, PlainDdsHasNoSecurityElement) {
  EXPECT_EQ(cyclone_xml(loopback_config(7)).find("<Security>"), std::string::npos);
}

TEST(CycloneSecurity, EveryFileAndPluginIsNamedInsideTheDomain) {
  DdsConfig config = loopback_config(7);
  config.security = files();
  const std::string xml = cyclone_xml(config);
  const std::size_t security = xml.find("<Security>");
  ASSERT_NE(security, std::string::npos) << xml;
  EXPECT_LT(security, xml.find("</Domain>")) << xml;
  for (const char* element : {"<IdentityCA>file:/etc/robostral/ca.pem</IdentityCA>",
                              "<IdentityCertificate>file:/etc/robostral/navd/cert.pem</IdentityCertificate>",
                              "<PrivateKey>file:/etc/robostral/navd/key.pem</PrivateKey>",
                              "<PermissionsCA>file:/etc/robostral/ca.pem</PermissionsCA>",
                              "<Governance>file:/etc/robostral/governance.p7s</Governance>",
                              "<Permissions>file:/etc/robostral/navd/permissions.p7s</Permissions>",
                              "path=\"/opt/cyclone/lib/libdds_security_auth.so\"",
                              "path=\"/opt/cyclone/lib/libdds_security_ac.so\"",
                              "path=\"/opt/cyclone/lib/libdds_security_crypto.so\""}) {
    EXPECT_NE(xml.find(element), std::string::npos) << element << "\n" << xml;
  }
  EXPECT_EQ(xml.find("<Password>"), std::string::npos) << xml;
}

TEST(CycloneSecurity, APasswordIsPassedEscaped) {
  DdsSecurityConfig config = files();
  config.password = "a<b&c";
  EXPECT_NE(security_xml(config).find("<Password>a&lt;b&amp;c</Password>"), std::string::npos);
}

TEST(CycloneSecurity, MissingPluginsSayWhereTheyWereLookedFor) {
  DdsSecurityConfig config = files();
  config.plugin_dir = "/nonexistent";
  const Status status = check_security_plugins(config);
  ASSERT_FALSE(status.is_ok());
  EXPECT_NE(status.message().find("/nonexistent/libdds_security_auth.so"), std::string::npos)
      << status.message();
  EXPECT_NE(status.message().find("dds.security.plugin_dir"), std::string::npos) << status.message();
}

TEST(CycloneSecurity, ThePluginsTheBuildFoundAreThere) {
  DdsSecurityConfig config = files();
  config.plugin_dir.clear();
  if (security_plugin_dir(config).empty()) GTEST_SKIP() << "this build found no DDS Security plugins";
  EXPECT_TRUE(check_security_plugins(config).is_ok()) << check_security_plugins(config).message();
}

}  // namespace
}  // namespace robostral::dds
