// Shared helpers for the runtime tests: a scratch directory, manifests written into it that find
// the test plugins, and the JSON reports the test sink writes when it stops.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "sfc/manifest/manifest.hpp"

namespace sfc::test {

class ScratchDir {
 public:
  ScratchDir() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "sfc-test-XXXXXX").string();
    path_ = ::mkdtemp(tmpl.data());
    std::filesystem::permissions(path_, std::filesystem::perms::owner_all | std::filesystem::perms::group_read |
                                            std::filesystem::perms::group_exec);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

  // Writes a manifest whose plugin_paths find the test plugins; `body` starts at `modules:`.
  std::filesystem::path manifest(const std::string& name, const std::string& body,
                                 const std::string& header = "brick: test-brick\n") const {
    auto file = path_ / name;
    std::ofstream(file) << header << "plugin_paths: [" << SFC_TEST_PLUGIN_DIR << "]\n" << body;
    return file;
  }

 private:
  std::filesystem::path path_;
};

inline nlohmann::json read_report(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) return nullptr;
  return nlohmann::json::parse(in);
}

}  // namespace sfc::test
