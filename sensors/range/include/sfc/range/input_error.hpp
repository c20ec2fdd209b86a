// InputError: the one exception type for bad files read by sfc::range and sfc::sim.
//
// A user can cause every one of these (a hand-edited YAML file, a truncated download), so the
// message always names the file, where in it (line:column for text, byte offset for binary) when
// known, what was found and what would be valid:
//
//   try { auto cal = sfc::range::load_calibration_file("cal.yaml"); }
//   catch (const sfc::range::InputError& e) {
//     std::cerr << e.what() << "\n";   // "cal.yaml:4:10: bins = -3. Violated constraint: bins >= 2"
//   }
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace sfc::range {

class InputError : public std::runtime_error {
 public:
  // line and column are 1-based; 0 means "not known" (binary files, missing files).
  InputError(std::filesystem::path file, int line, int column, const std::string& what)
      : std::runtime_error(format(file, line, column, what)),
        file_(std::move(file)), line_(line), column_(column) {}

  const std::filesystem::path& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }
  int column() const noexcept { return column_; }

 private:
  static std::string format(const std::filesystem::path& file, int line, int column,
                            const std::string& what) {
    std::string s = file.string();
    if (line > 0) s += ":" + std::to_string(line) + ":" + std::to_string(column);
    return s + ": " + what;
  }
  std::filesystem::path file_;
  int line_;
  int column_;
};

}  // namespace sfc::range
