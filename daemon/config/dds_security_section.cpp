#include "daemon/config/dds_security_section.hpp"

#include <filesystem>
#include <fstream>

namespace robostral::config {
namespace {

namespace fs = std::filesystem;

constexpr const char* kHowTo = "scripts/dds-security-certs makes them; README, DDS Security";

// What each file must look like: a PEM block, or an S/MIME document (openssl smime -sign).
enum class FileKind { kCertificate, kPrivateKey, kSigned };

// The file's first MiB (more than any certificate or signed document); readable says whether it opened.
std::string read_head(const std::string& path, bool& readable) {
  std::ifstream in(path, std::ios::binary);
  readable = static_cast<bool>(in);
  std::string head(std::size_t{1} << 20U, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  return head;
}

void check_kind(ConfigNode& node, std::string_view key, const std::string& path, const std::string& head,
                FileKind kind) {
  switch (kind) {
    case FileKind::kCertificate:
      if (head.find("-----BEGIN CERTIFICATE-----") == std::string::npos)
        node.fail(key, "'" + path + "' is not a PEM certificate (-----BEGIN CERTIFICATE-----)");
      return;
    case FileKind::kPrivateKey:
      if (head.find("PRIVATE KEY-----") == std::string::npos)
        node.fail(key, "'" + path + "' is not a PEM private key (-----BEGIN PRIVATE KEY-----)");
      return;
    case FileKind::kSigned:
      if (head.find("MIME-Version") == std::string::npos &&
          head.find("-----BEGIN PKCS7-----") == std::string::npos) {
        node.fail(key, "'" + path +
                           "' is not a signed document: give the .p7s that `openssl smime -sign` made from "
                           "the XML, not the XML itself");
      }
      return;
  }
}

// Reads a required file path, makes it absolute (relative paths are taken from the working
// directory) and checks that the file is there, readable and of the expected kind.
void read_file(ConfigNode& node, std::string_view key, std::string& out, FileKind kind) {
  node.require(key, out);
  if (out.empty()) node.fail(key, std::string("expected a file path (") + kHowTo + ")");
  std::error_code error;
  const fs::path absolute = fs::absolute(out, error);
  if (!error) out = absolute.lexically_normal().string();
  bool readable = false;
  const std::string head = read_head(out, readable);
  if (!readable || !fs::is_regular_file(out, error)) {
    node.fail(key, "cannot read '" + out + "' (does it exist, and may this user read it?); " + kHowTo);
  }
  check_kind(node, key, out, head, kind);
}

}  // namespace

void read_dds_security(ConfigNode& node, DdsSecurityConfig& out) {
  read_file(node, "identity_ca", out.identity_ca, FileKind::kCertificate);
  read_file(node, "identity_certificate", out.identity_certificate, FileKind::kCertificate);
  read_file(node, "private_key", out.private_key, FileKind::kPrivateKey);
  read_file(node, "permissions_ca", out.permissions_ca, FileKind::kCertificate);
  read_file(node, "governance", out.governance, FileKind::kSigned);
  read_file(node, "permissions", out.permissions, FileKind::kSigned);
  // The key's password lives in its own file (mode 0600), never in the configuration itself.
  std::string password_file;
  node.read("password_file", password_file);
  if (!password_file.empty()) {
    std::ifstream in(password_file);
    if (!in)
      node.fail("password_file",
                "cannot read '" + password_file + "' (does it exist, and may this user read it?)");
    std::getline(in, out.password);
    if (out.password.empty())
      node.fail("password_file", "'" + password_file + "' is empty: its first line is the password");
  }
  node.read("plugin_dir", out.plugin_dir);
  if (!out.plugin_dir.empty() && !fs::is_directory(out.plugin_dir)) {
    node.fail("plugin_dir", "'" + out.plugin_dir + "' is not a folder (it holds libdds_security_auth.so)");
  }
}

}  // namespace robostral::config

namespace robostral {

Result<DdsSecurityConfig> load_dds_security(const std::string& path) {
  Result<std::string> text = config::read_file(path, "the DDS Security file");
  if (!text) return text.status();
  DdsSecurityConfig out;
  Status read = config::read_document(
      *text, path, [&out](config::ConfigNode& root) { config::read_dds_security(root, out); });
  if (!read) return read;
  return out;
}

}  // namespace robostral
