// The manifest reference must not lie: every ```yaml block in docs/manifest.md is a valid manifest.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "sfc/manifest/manifest.hpp"

namespace sfc::manifest {
namespace {

std::vector<std::string> yaml_blocks(const std::string& markdown) {
  std::vector<std::string> blocks;
  std::istringstream in(markdown);
  std::string line, block;
  bool inside = false;
  while (std::getline(in, line)) {
    if (!inside && line == "```yaml") {
      inside = true;
      block.clear();
    } else if (inside && line == "```") {
      inside = false;
      blocks.push_back(block);
    } else if (inside) {
      block += line + "\n";
    }
  }
  return blocks;
}

TEST(ManifestDocs, EveryYamlExampleInTheReferenceParses) {
  std::ifstream in(SFC_MANIFEST_DOC);
  ASSERT_TRUE(in) << "cannot read " << SFC_MANIFEST_DOC;
  std::stringstream text;
  text << in.rdbuf();
  const auto blocks = yaml_blocks(text.str());
  ASSERT_GE(blocks.size(), 2u);
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    try {
      const Manifest m = parse_manifest_text(blocks[i], "docs/manifest.md#" + std::to_string(i + 1), "/etc/sfc");
      EXPECT_FALSE(m.modules.empty());
    } catch (const ManifestError& e) {
      ADD_FAILURE() << "example " << i + 1 << " of docs/manifest.md does not parse:\n" << e.what();
    }
  }
}

}  // namespace
}  // namespace sfc::manifest
