// Helpers for asserting on manifest diagnostics: collect them from a throwing call and look for one at
// an exact place containing a message fragment.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sfc/manifest/diagnostic.hpp"
#include "sfc/manifest/manifest.hpp"

namespace sfc::manifest::testing {

inline std::vector<Diagnostic> diagnostics_of(const std::function<void()>& call) {
  try {
    call();
  } catch (const ManifestError& e) {
    return e.diagnostics();
  }
  ADD_FAILURE() << "expected a ManifestError";
  return {};
}

inline std::vector<Diagnostic> manifest_errors(const std::string& yaml, const std::string& file = "demo.yaml") {
  return diagnostics_of([&] { parse_manifest_text(yaml, file, "/bricks"); });
}

inline std::string dump(const std::vector<Diagnostic>& diagnostics) {
  std::string out;
  for (const auto& d : diagnostics) out += "  " + d.to_string() + "\n";
  return out;
}

// True when some diagnostic sits exactly at file:line:column and contains every fragment.
inline ::testing::AssertionResult has_diagnostic(const std::vector<Diagnostic>& diagnostics, int line, int column,
                                                 const std::vector<std::string>& fragments,
                                                 const std::string& file = "demo.yaml") {
  for (const auto& d : diagnostics) {
    if (d.where.file != file || d.where.line != line || d.where.column != column) continue;
    bool all = true;
    for (const auto& f : fragments) all = all && d.message.find(f) != std::string::npos;
    if (all) return ::testing::AssertionSuccess();
  }
  std::string wanted;
  for (const auto& f : fragments) wanted += " [" + f + "]";
  return ::testing::AssertionFailure() << "no diagnostic at " << file << ":" << line << ":" << column << " containing"
                                       << wanted << "; got:\n"
                                       << dump(diagnostics);
}

}  // namespace sfc::manifest::testing
