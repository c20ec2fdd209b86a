#include "text_points_reader.hpp"

#include "file_bytes.hpp"

#include <charconv>

namespace sfc::geometry::detail {

PointCloud read_text_points(const std::filesystem::path& path, const std::string& bytes) {
  PointCloud cloud;
  std::size_t pos = 0, line_no = 0;
  const auto is_sep = [](char c) { return c == ' ' || c == '\t' || c == ',' || c == ';' || c == '\r'; };
  while (pos < bytes.size()) {
    std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) eol = bytes.size();
    const char* p = bytes.data() + pos;
    const char* end = bytes.data() + eol;
    pos = eol + 1;
    ++line_no;
    while (p < end && is_sep(*p)) ++p;
    if (p == end || *p == '#') continue;  // blank line or comment
    Eigen::Vector3f xyz;
    for (int c = 0; c < 3; ++c) {
      while (p < end && is_sep(*p)) ++p;
      const char* tok_end = p;
      while (tok_end < end && !is_sep(*tok_end)) ++tok_end;
      float v = 0;
      const auto [ptr, ec] = std::from_chars(p, tok_end, v);
      if (p == tok_end || ec != std::errc() || ptr != tok_end) {
        const std::string token(p, tok_end);
        throw GeometryIoError(path, line_at(line_no),
                              p == tok_end ? "only " + std::to_string(c) + " columns; a point line needs x y z first"
                                           : "column " + std::to_string(c + 1) + " '" + token.substr(0, 40) +
                                                 "' is not a number; a point line starts with x y z (comments start with #)");
      }
      xyz[c] = v;
      p = tok_end;
    }
    cloud.positions.push_back(xyz);
  }
  return cloud;
}

}  // namespace sfc::geometry::detail
