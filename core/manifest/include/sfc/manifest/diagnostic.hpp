// Diagnostics: what went wrong in a brick manifest and exactly where.
//
// Every problem the manifest reader or the config validator finds is a Diagnostic carrying the file,
// the 1-based line and column, and a message that says what was found and what would be valid. The
// reader collects all problems of a manifest before giving up, so a user fixes them in one pass; they
// travel together in one ManifestError.
//
//   try {
//     auto manifest = sfc::manifest::parse_manifest_file("brick.yaml");
//   } catch (const sfc::manifest::ManifestError& e) {
//     for (const auto& d : e.diagnostics()) std::cerr << d.to_string() << '\n';
//     // brick.yaml:7:5: unknown key 'inptus' in module 'stats'; did you mean 'inputs'? Valid keys: ...
//   }
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace sfc::manifest {

// A place in a manifest. Lines and columns are 1-based, as editors show them; 0 means unknown.
struct Location {
  std::string file;
  int line = 0;
  int column = 0;
};

struct Diagnostic {
  Location where;
  std::string message;

  // "file:line:column: message"; the parts that are unknown are left out ("file: message").
  std::string to_string() const;
};

// Thrown by the manifest reader and the config validator. what() holds every diagnostic, one per line.
class ManifestError : public std::runtime_error {
 public:
  explicit ManifestError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace sfc::manifest
