#include "sfc/range/ply_range_grid.hpp"

#include "sfc/range/input_error.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cfloat>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

namespace sfc::range {
namespace {

enum class Format { ascii, binary_le, binary_be };
enum class Type { i8, u8, i16, u16, i32, u32, f32, f64 };

std::optional<Type> parse_type(const std::string& t) {
  if (t == "char" || t == "int8") return Type::i8;
  if (t == "uchar" || t == "uint8") return Type::u8;
  if (t == "short" || t == "int16") return Type::i16;
  if (t == "ushort" || t == "uint16") return Type::u16;
  if (t == "int" || t == "int32") return Type::i32;
  if (t == "uint" || t == "uint32") return Type::u32;
  if (t == "float" || t == "float32") return Type::f32;
  if (t == "double" || t == "float64") return Type::f64;
  return std::nullopt;
}
std::size_t type_size(Type t) {
  switch (t) {
    case Type::i8: case Type::u8: return 1;
    case Type::i16: case Type::u16: return 2;
    case Type::i32: case Type::u32: case Type::f32: return 4;
    case Type::f64: return 8;
  }
  return 0;
}
bool is_integer(Type t) { return t != Type::f32 && t != Type::f64; }

struct Property {
  std::string name;
  bool is_list = false;
  Type count_type = Type::u8;  // lists only
  Type type = Type::f32;       // the value, or each list item
};

struct Element {
  std::string name;
  std::size_t count = 0;
  int line = 0;
  std::vector<Property> properties;
};

struct Header {
  Format format = Format::ascii;
  std::vector<Element> elements;
  std::map<std::string, std::string> obj_info;
  std::size_t body_offset = 0;  // bytes from the file's start
  int body_line = 0;            // first body line (ascii)
};

std::vector<std::string> split(const std::string& line) {
  std::istringstream in(line);
  return {std::istream_iterator<std::string>(in), std::istream_iterator<std::string>()};
}

// Reads the header; `in` is left at the first body byte.
Header read_header(std::istream& in, const std::filesystem::path& file) {
  Header h;
  std::string line;
  int number = 0;
  bool format_seen = false;
  const std::string valid_types = "char, uchar, short, ushort, int, uint, float, double (or int8 ... float64)";
  while (true) {
    if (!std::getline(in, line))
      throw InputError(file, 0, 0, number == 0 ? "empty file: not a PLY file" : "truncated header: no 'end_header' line");
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    const auto words = split(line);
    if (number == 1) {
      if (line != "ply") throw InputError(file, 1, 1, "not a PLY file: the first line is not 'ply'");
      continue;
    }
    if (words.empty()) continue;
    const std::string& key = words[0];
    if (key == "end_header") break;
    if (key == "comment") continue;
    if (key == "obj_info") {
      if (words.size() >= 2) {
        const std::size_t at = line.find(words[1]) + words[1].size();
        std::string value = at < line.size() ? line.substr(at) : std::string();
        value.erase(0, value.find_first_not_of(" \t"));
        h.obj_info[words[1]] = value;
      }
      continue;
    }
    if (key == "format") {
      if (words.size() != 3) throw InputError(file, number, 1, "format line must be 'format <ascii|binary_little_endian|binary_big_endian> 1.0'");
      if (words[1] == "ascii") h.format = Format::ascii;
      else if (words[1] == "binary_little_endian") h.format = Format::binary_le;
      else if (words[1] == "binary_big_endian") h.format = Format::binary_be;
      else
        throw InputError(file, number, 8, "unknown PLY format '" + words[1] +
                                              "' (valid: ascii, binary_little_endian, binary_big_endian)");
      if (words[2] != "1.0") throw InputError(file, number, 1, "PLY version '" + words[2] + "' is not supported (valid: 1.0)");
      format_seen = true;
      continue;
    }
    if (key == "element") {
      if (words.size() != 3 || words[2].find_first_not_of("0123456789") != std::string::npos || words[2].size() > 12)
        throw InputError(file, number, 1, "element line must be 'element <name> <count>', found '" + line + "'");
      h.elements.push_back({words[1], static_cast<std::size_t>(std::stoull(words[2])), number, {}});
      continue;
    }
    if (key == "property") {
      if (h.elements.empty()) throw InputError(file, number, 1, "property before any element");
      Property p;
      if (words.size() == 5 && words[1] == "list") {
        auto ct = parse_type(words[2]);
        auto it = parse_type(words[3]);
        if (!ct || !is_integer(*ct)) throw InputError(file, number, 15, "list count type '" + words[2] + "' is not an integer type");
        if (!it) throw InputError(file, number, 16 + static_cast<int>(words[2].size()), "unknown property type '" + words[3] + "' (valid: " + valid_types + ")");
        p = {words[4], true, *ct, *it};
      } else if (words.size() == 3) {
        auto t = parse_type(words[1]);
        if (!t) throw InputError(file, number, 10, "unknown property type '" + words[1] + "' (valid: " + valid_types + ")");
        p = {words[2], false, Type::u8, *t};
      } else {
        throw InputError(file, number, 1, "property line must be 'property <type> <name>' or 'property list <count type> <type> <name>'");
      }
      h.elements.back().properties.push_back(p);
      continue;
    }
    throw InputError(file, number, 1, "unknown PLY header keyword '" + key +
                                          "' (valid: format, comment, obj_info, element, property, end_header)");
  }
  if (!format_seen) throw InputError(file, number, 1, "the header has no 'format' line");
  h.body_offset = static_cast<std::size_t>(in.tellg());
  h.body_line = number + 1;
  return h;
}

std::string entry_name(const Element& e, std::size_t i) {
  return "element '" + e.name + "' entry " + std::to_string(i) + " of " + std::to_string(e.count);
}

// Values of the body, one at a time, in file order; says where it is when something is missing.
class BodyReader {
 public:
  BodyReader(const std::filesystem::path& file, Format format, std::vector<char> bytes, std::size_t offset, int line)
      : file_(file), format_(format), bytes_(std::move(bytes)), base_(offset), line_(line) {}

  // `e` and `i` say which entry is being read, for the messages.
  double read(Type t, const Element& e, std::size_t i) {
    if (format_ == Format::ascii) return read_text(t, e, i);
    const std::size_t n = type_size(t);
    if (pos_ + n > bytes_.size())
      throw InputError(file_, 0, 0, "truncated: " + entry_name(e, i) + " needs bytes at offset " + std::to_string(base_ + pos_) +
                                        ", the file ends at " + std::to_string(base_ + bytes_.size()));
    unsigned char b[8];
    std::memcpy(b, bytes_.data() + pos_, n);
    pos_ += n;
    const bool swap = (format_ == Format::binary_be) == (std::endian::native == std::endian::little);
    if (swap)
      for (std::size_t i = 0; i < n / 2; ++i) std::swap(b[i], b[n - 1 - i]);
    switch (t) {
      case Type::i8: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
      case Type::u8: return b[0];
      case Type::i16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
      case Type::u16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
      case Type::i32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
      case Type::u32: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
      case Type::f32: { float v; std::memcpy(&v, b, 4); return v; }
      case Type::f64: { double v; std::memcpy(&v, b, 8); return v; }
    }
    return 0;
  }

  // Where the reader is, for messages about a value's meaning.
  std::string where() const {
    return format_ == Format::ascii ? "line " + std::to_string(line_) : "offset " + std::to_string(base_ + pos_);
  }

  std::size_t remaining_bytes() const { return bytes_.size() - pos_; }
  bool only_whitespace_left() const {
    for (std::size_t i = pos_; i < bytes_.size(); ++i)
      if (!std::isspace(static_cast<unsigned char>(bytes_[i]))) return false;
    return true;
  }

 private:
  double read_text(Type t, const Element& e, std::size_t i) {
    while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[pos_]))) {
      if (bytes_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= bytes_.size()) throw InputError(file_, 0, 0, "truncated: the file ends before " + entry_name(e, i));
    const std::size_t start = pos_;
    while (pos_ < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[pos_]))) ++pos_;
    const std::string token(bytes_.data() + start, pos_ - start);
    char* end = nullptr;
    const double v = std::strtod(token.c_str(), &end);
    if (end != token.c_str() + token.size() || token.empty())
      throw InputError(file_, 0, 0, entry_name(e, i) + " (" + where() + ") has '" + token + "', expected a number");
    if (is_integer(t) && v != std::floor(v))
      throw InputError(file_, 0, 0, entry_name(e, i) + " (" + where() + ") has '" + token + "', expected an integer");
    return v;
  }

  const std::filesystem::path& file_;
  Format format_;
  std::vector<char> bytes_;
  std::size_t base_;
  std::size_t pos_ = 0;
  int line_;
};

std::size_t grid_dimension(const Header& h, const std::filesystem::path& file, const std::string& key) {
  auto it = h.obj_info.find(key);
  if (it == h.obj_info.end())
    throw InputError(file, 0, 0, "organized PLY without 'obj_info " + key +
                                     " N' in its header: the range_grid's size is unknown");
  const std::string& v = it->second;
  if (v.empty() || v.find_first_not_of("0123456789") != std::string::npos || v.size() > 9 || std::stoul(v) == 0)
    throw InputError(file, 0, 0, "obj_info " + key + " is '" + v + "', expected a positive integer");
  return std::stoul(v);
}

std::optional<float> obj_info_number(const Header& h, const std::filesystem::path& file, const std::string& key) {
  auto it = h.obj_info.find(key);
  if (it == h.obj_info.end()) return std::nullopt;
  char* end = nullptr;
  const float v = std::strtof(it->second.c_str(), &end);
  if (it->second.empty() || *end != '\0' || !std::isfinite(v))
    throw InputError(file, 0, 0, "obj_info " + key + " is '" + it->second + "', expected a number");
  return v;
}

// Every pixel's origin, from the first of: a camera element, Cyberware data (line of sight +z),
// PCL's echo_rgb_offset lines, nothing (the frame's origin). See RangeGridViewpoint.
void set_viewpoint(RangeGridScan& scan, const Header& h, const std::optional<Eigen::Vector3f>& camera,
                   const std::filesystem::path& file) {
  OrganizedPoints& g = scan.points;
  auto cyberware = h.obj_info.find("is_cyberware_data");
  const bool is_cyberware = cyberware != h.obj_info.end() && cyberware->second == "1";
  if (camera) {
    scan.viewpoint = RangeGridViewpoint::sensor_origin;
    scan.sensor_origin = *camera;
  } else if (is_cyberware) {
    scan.viewpoint = RangeGridViewpoint::line_of_sight_z;
    Eigen::AlignedBox3f box;
    for (std::size_t i = 0; i < g.points.size(); ++i)
      if (g.valid[i]) box.extend(g.points[i]);
    // One origin far up +z over the scan's centre: every ray within 0.3 degrees of +z, and the
    // same origin for pixels without a point (meshing asks for a cell's corner pixel's origin).
    const Eigen::Vector3f centre = box.isEmpty() ? Eigen::Vector3f(Eigen::Vector3f::Zero()) : Eigen::Vector3f(box.center());
    const float extent = box.isEmpty() ? 1.f : std::max(box.diagonal().norm(), 1e-6f);
    scan.sensor_origin = centre + Eigen::Vector3f(0.f, 0.f, 100.f * extent);
  } else {
    const auto x = obj_info_number(h, file, "echo_rgb_offset_x"), y = obj_info_number(h, file, "echo_rgb_offset_y"),
               z = obj_info_number(h, file, "echo_rgb_offset_z");
    const bool offset = x && y && z;
    scan.viewpoint = offset ? RangeGridViewpoint::sensor_origin : RangeGridViewpoint::unknown;
    scan.sensor_origin = offset ? Eigen::Vector3f(*x, *y, *z) : Eigen::Vector3f::Zero();
  }
  std::fill(g.origins.begin(), g.origins.end(), scan.sensor_origin);
}

}  // namespace

bool is_ply_range_grid(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::string line;
  if (!std::getline(in, line) || (line != "ply" && line != "ply\r")) return false;
  for (int i = 0; i < 10000 && std::getline(in, line); ++i) {
    if (line.rfind("end_header", 0) == 0) return false;
    if (line.rfind("element range_grid", 0) == 0) return true;
  }
  return false;
}

RangeGridScan read_ply_range_grid(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, 0, 0, "cannot open the file for reading");
  const Header h = read_header(in, file);

  const Element* vertex = nullptr;
  const Element* grid = nullptr;
  for (const Element& e : h.elements) {
    if (e.name == "vertex") vertex = &e;
    if (e.name == "range_grid") grid = &e;
  }
  if (!vertex) throw InputError(file, 0, 0, "no 'element vertex' in the header");
  if (!grid)
    throw InputError(file, 0, 0, "no 'element range_grid' in the header: not an organized scan (a plain mesh or "
                                 "point cloud has no grid to replay)");
  int xyz[3] = {-1, -1, -1};
  for (std::size_t i = 0; i < vertex->properties.size(); ++i) {
    const Property& p = vertex->properties[i];
    for (int k = 0; k < 3; ++k)
      if (p.name == std::string(1, static_cast<char>('x' + k))) {
        if (p.is_list) throw InputError(file, vertex->line, 1, "vertex property " + p.name + " is a list, expected a number");
        xyz[k] = static_cast<int>(i);
      }
  }
  for (int k = 0; k < 3; ++k)
    if (xyz[k] < 0)
      throw InputError(file, vertex->line, 1, std::string("vertex element has no property '") +
                                                   static_cast<char>('x' + k) + "'");
  if (grid->properties.size() != 1 || !grid->properties[0].is_list || !is_integer(grid->properties[0].type))
    throw InputError(file, grid->line, 1, "range_grid must have exactly one property, a list of integer vertex indices "
                                          "('property list uchar int vertex_indices')");
  const std::size_t cols = grid_dimension(h, file, "num_cols");
  const std::size_t rows = grid_dimension(h, file, "num_rows");
  if (grid->count != cols * rows)
    throw InputError(file, grid->line, 1, "element range_grid has " + std::to_string(grid->count) +
                                              " entries; obj_info says num_cols " + std::to_string(cols) +
                                              " x num_rows " + std::to_string(rows) + " = " +
                                              std::to_string(cols * rows));
  // A hostile count must not make us allocate: every entry takes at least one byte.
  const auto file_size = std::filesystem::file_size(file);
  if (vertex->count > file_size || grid->count > file_size)
    throw InputError(file, 0, 0, "truncated: the header promises " + std::to_string(vertex->count) + " vertices and " +
                                     std::to_string(grid->count) + " grid entries, the file has only " +
                                     std::to_string(file_size) + " bytes");

  std::vector<char> body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  BodyReader reader(file, h.format, std::move(body), h.body_offset, h.body_line);

  RangeGridScan scan;
  scan.obj_info = h.obj_info;
  scan.vertex_count = vertex->count;
  std::vector<Eigen::Vector3f> vertices;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  OrganizedPoints& g = scan.points;
  g.width = cols;
  g.height = rows;
  g.points.assign(cols * rows, Eigen::Vector3f(nan, nan, nan));
  g.origins.assign(cols * rows, Eigen::Vector3f::Zero());
  g.valid.assign(cols * rows, 0);

  // A PCL-style camera element's first entry gives the sensor origin (view_px, view_py, view_pz).
  std::optional<Eigen::Vector3f> camera_origin;
  for (const Element& e : h.elements) {
    const bool is_vertex = &e == vertex, is_grid = &e == grid;
    const bool is_camera = e.name == "camera";
    int view[3] = {-1, -1, -1};
    if (is_camera)
      for (std::size_t k = 0; k < e.properties.size(); ++k)
        for (int c = 0; c < 3; ++c)
          if (!e.properties[k].is_list && e.properties[k].name == std::string("view_p") + static_cast<char>('x' + c))
            view[c] = static_cast<int>(k);
    const bool camera_has_view = is_camera && view[0] >= 0 && view[1] >= 0 && view[2] >= 0;
    if (is_vertex) vertices.reserve(e.count);
    for (std::size_t i = 0; i < e.count; ++i) {
      Eigen::Vector3f v;
      Eigen::Vector3f viewpoint;
      for (std::size_t k = 0; k < e.properties.size(); ++k) {
        const Property& p = e.properties[k];
        if (!p.is_list) {
          const double value = reader.read(p.type, e, i);
          // Beyond float's range: +-inf, as IEEE rounding gives, without UB.
          const float narrowed = value > FLT_MAX ? INFINITY : value < -FLT_MAX ? -INFINITY : static_cast<float>(value);
          for (int c = 0; c < 3; ++c) {
            if (is_vertex && static_cast<int>(k) == xyz[c]) v[c] = narrowed;
            if (camera_has_view && static_cast<int>(k) == view[c]) viewpoint[c] = narrowed;
          }
          continue;
        }
        const double count = reader.read(p.count_type, e, i);
        if (count < 0) throw InputError(file, 0, 0, entry_name(e, i) + " (" + reader.where() + ") has a negative list length");
        // Every item takes at least a byte: a longer list (an ascii "inf" too) cannot be in the file.
        if (count > static_cast<double>(reader.remaining_bytes()))
          throw InputError(file, 0, 0, entry_name(e, i) + " (" + reader.where() + ") has a list length of " +
                                           std::to_string(count) + ", more than the " +
                                           std::to_string(reader.remaining_bytes()) + " bytes left in the file");
        if (is_grid && count > 1)
          throw InputError(file, 0, 0, entry_name(e, i) + " (" + reader.where() + ") lists " +
                                           std::to_string(static_cast<long long>(count)) +
                                           " vertices; a range_grid cell holds 0 or 1");
        for (long long j = 0; j < static_cast<long long>(count); ++j) {
          const double item = reader.read(p.type, e, i);
          if (!is_grid) continue;
          if (item < 0 || item >= static_cast<double>(vertices.size()))
            throw InputError(file, 0, 0, entry_name(e, i) + " (" + reader.where() + ") refers to vertex " +
                                             std::to_string(static_cast<long long>(item)) + "; valid: 0 to " +
                                             std::to_string(static_cast<long long>(vertices.size()) - 1) +
                                             (vertices.size() < vertex->count ? " (vertices must come before the grid)" : ""));
          g.points[i] = vertices[static_cast<std::size_t>(item)];
          g.valid[i] = 1;
        }
      }
      if (is_vertex) vertices.push_back(v);
      if (camera_has_view && i == 0) camera_origin = viewpoint;
    }
  }
  if (h.format == Format::ascii ? !reader.only_whitespace_left() : reader.remaining_bytes() != 0)
    throw InputError(file, 0, 0, "the file is longer than its header says: " + std::to_string(reader.remaining_bytes()) +
                                     " bytes follow the last element");
  set_viewpoint(scan, h, camera_origin, file);
  return scan;
}

std::string describe(const RangeGridScan& scan) {
  const Eigen::Vector3f& o = scan.sensor_origin;
  const std::string at = "(" + std::to_string(o.x()) + ", " + std::to_string(o.y()) + ", " + std::to_string(o.z()) + ")";
  switch (scan.viewpoint) {
    case RangeGridViewpoint::sensor_origin: return "sensor origin " + at;
    case RangeGridViewpoint::line_of_sight_z: return "line of sight +z (Cyberware data)";
    case RangeGridViewpoint::unknown: break;
  }
  return "no viewpoint in the file: origin " + at;
}

}  // namespace sfc::range
