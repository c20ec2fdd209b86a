// Did-you-mean: close typos are suggested, unrelated words are not.
#include <gtest/gtest.h>

#include "sfc/manifest/suggest.hpp"

namespace sfc::manifest {
namespace {

const std::vector<std::string> module_keys = {"name", "kind", "plugin", "sha256", "inputs", "config"};

TEST(ManifestSuggest, EditDistance) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("inptus", "inputs"), 1u);  // a swap of neighbours is one edit
  EXPECT_EQ(edit_distance("Inputs", "inputs"), 0u);  // case is ignored
  EXPECT_EQ(edit_distance("ca", "abc"), 3u);         // optimal string alignment, not full Damerau
}

TEST(ManifestSuggest, NearestOnlyWhenClose) {
  EXPECT_EQ(nearest("inptus", module_keys), "inputs");
  EXPECT_EQ(nearest("plgin", module_keys), "plugin");
  EXPECT_EQ(nearest("Kind", module_keys), "kind");
  EXPECT_EQ(nearest("conifg", module_keys), "config");
  EXPECT_EQ(nearest("tick", {"ticker", "stats"}), "ticker");  // cut short
  EXPECT_EQ(nearest("colour", module_keys), std::nullopt);
  EXPECT_EQ(nearest("zz", module_keys), std::nullopt);
  EXPECT_EQ(nearest("x", {}), std::nullopt);
  EXPECT_EQ(nearest("ab", {"cd"}), std::nullopt);
  EXPECT_EQ(nearest("c", {"a", "b"}), std::nullopt);  // one letter is one edit from any other
  EXPECT_EQ(nearest("AB", {"ab"}), "ab");
  EXPECT_EQ(nearest("drop_oldest", {"block", "drop-oldest"}), "drop-oldest");
  EXPECT_EQ(nearest("kine", {"kind", "line"}), "kind");  // ties go to the first candidate
}

}  // namespace
}  // namespace sfc::manifest
