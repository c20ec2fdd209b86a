#include "ply_reader.hpp"

#include "file_bytes.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>
#include <vector>

namespace sfc::geometry::detail {
namespace {

enum class Scalar { i8, u8, i16, u16, i32, u32, f32, f64 };

std::optional<Scalar> parse_scalar(const std::string& s) {
  if (s == "char" || s == "int8") return Scalar::i8;
  if (s == "uchar" || s == "uint8") return Scalar::u8;
  if (s == "short" || s == "int16") return Scalar::i16;
  if (s == "ushort" || s == "uint16") return Scalar::u16;
  if (s == "int" || s == "int32") return Scalar::i32;
  if (s == "uint" || s == "uint32") return Scalar::u32;
  if (s == "float" || s == "float32") return Scalar::f32;
  if (s == "double" || s == "float64") return Scalar::f64;
  return std::nullopt;
}

std::size_t scalar_size(Scalar s) {
  switch (s) {
    case Scalar::i8: case Scalar::u8: return 1;
    case Scalar::i16: case Scalar::u16: return 2;
    case Scalar::i32: case Scalar::u32: case Scalar::f32: return 4;
    case Scalar::f64: return 8;
  }
  return 0;
}

struct Property {
  std::string name;
  Scalar type = Scalar::f32;
  bool is_list = false;
  Scalar count_type = Scalar::u8;
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
  std::size_t header_line = 0;
};

enum class Format { ascii, binary_le, binary_be };

constexpr const char* kValidTypes = "valid types: char uchar short ushort int uint float double (or int8 ... float64)";

// Reads values one by one from the data section, ascii or binary, tracking where it is for errors.
class DataCursor {
 public:
  DataCursor(const std::filesystem::path& path, const std::string& bytes, std::size_t start, Format format,
             std::size_t first_line)
      : path_(path), bytes_(bytes), pos_(start), format_(format), line_(first_line) {}

  double read(Scalar type, const std::string& what) {
    return format_ == Format::ascii ? read_ascii(what) : read_binary(type, what);
  }

  std::string where() const { return format_ == Format::ascii ? line_at(line_) : byte_at(pos_); }
  std::size_t position() const { return pos_; }

 private:
  double read_ascii(const std::string& what) {
    while (pos_ < bytes_.size() && std::isspace(static_cast<unsigned char>(bytes_[pos_]))) {
      if (bytes_[pos_] == '\n') ++line_;
      ++pos_;
    }
    if (pos_ >= bytes_.size())
      throw GeometryIoError(path_, line_at(line_), "file ends before " + what + "; the header promises more data");
    std::size_t end = pos_;
    while (end < bytes_.size() && !std::isspace(static_cast<unsigned char>(bytes_[end]))) ++end;
    double value = 0;
    const auto [ptr, ec] = std::from_chars(bytes_.data() + pos_, bytes_.data() + end, value);
    if (ec != std::errc() || ptr != bytes_.data() + end)
      throw GeometryIoError(path_, line_at(line_),
                            "'" + bytes_.substr(pos_, std::min<std::size_t>(end - pos_, 40)) + "' is not a number (" +
                                what + ")");
    pos_ = end;
    return value;
  }

  double read_binary(Scalar type, const std::string& what) {
    const std::size_t n = scalar_size(type);
    if (pos_ + n > bytes_.size())
      throw GeometryIoError(path_, byte_at(pos_),
                            "file ends inside " + what + "; the header promises more data (file size " +
                                std::to_string(bytes_.size()) + " bytes)");
    const char* p = bytes_.data() + pos_;
    const bool be = format_ == Format::binary_be;
    pos_ += n;
    switch (type) {
      case Scalar::i8: return static_cast<signed char>(*p);
      case Scalar::u8: return static_cast<unsigned char>(*p);
      case Scalar::i16: return load_scalar<std::int16_t>(p, be);
      case Scalar::u16: return load_scalar<std::uint16_t>(p, be);
      case Scalar::i32: return load_scalar<std::int32_t>(p, be);
      case Scalar::u32: return load_scalar<std::uint32_t>(p, be);
      case Scalar::f32: return load_scalar<float>(p, be);
      case Scalar::f64: return load_scalar<double>(p, be);
    }
    return 0;
  }

  const std::filesystem::path& path_;
  const std::string& bytes_;
  std::size_t pos_;
  Format format_;
  std::size_t line_;
};

int property_index(const Element& e, const std::string& name) {
  for (std::size_t i = 0; i < e.properties.size(); ++i)
    if (e.properties[i].name == name) return static_cast<int>(i);
  return -1;
}

}  // namespace

bool looks_like_ply(const std::string& bytes) {
  return bytes.size() >= 4 && bytes.compare(0, 3, "ply") == 0 && (bytes[3] == '\n' || bytes[3] == '\r');
}

TriangleMesh read_ply(const std::filesystem::path& path, const std::string& bytes) {
  if (!looks_like_ply(bytes))
    throw GeometryIoError(path, line_at(1), "not a PLY file: it must start with the line 'ply'");

  // --- header ---
  std::optional<Format> format;
  std::vector<Element> elements;
  std::size_t pos = 0;
  std::size_t line_no = 0;
  bool ended = false;
  while (pos < bytes.size()) {
    std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos)
      throw GeometryIoError(path, line_at(line_no + 1), "header never ends: expected a line 'end_header'");
    std::string line = bytes.substr(pos, eol - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = eol + 1;
    ++line_no;
    std::istringstream ls(line);
    std::string keyword;
    ls >> keyword;
    if (line_no == 1) continue;  // "ply"
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      std::string f, version;
      ls >> f >> version;
      if (f == "ascii") format = Format::ascii;
      else if (f == "binary_little_endian") format = Format::binary_le;
      else if (f == "binary_big_endian") format = Format::binary_be;
      else
        throw GeometryIoError(path, line_at(line_no),
                              "unknown format '" + f + "'; valid: ascii, binary_little_endian, binary_big_endian");
    } else if (keyword == "element") {
      Element e;
      long long count = -1;
      ls >> e.name >> count;
      if (e.name.empty() || !ls || count < 0)
        throw GeometryIoError(path, line_at(line_no),
                              "bad element line '" + line + "'; expected 'element NAME COUNT' with COUNT >= 0");
      e.count = static_cast<std::size_t>(count);
      e.header_line = line_no;
      elements.push_back(std::move(e));
    } else if (keyword == "property") {
      if (elements.empty())
        throw GeometryIoError(path, line_at(line_no), "property before any element line");
      Property p;
      std::string type;
      ls >> type;
      if (type == "list") {
        std::string count_type, item_type;
        ls >> count_type >> item_type >> p.name;
        auto ct = parse_scalar(count_type);
        auto it = parse_scalar(item_type);
        if (!ct || !it || p.name.empty())
          throw GeometryIoError(path, line_at(line_no),
                                "bad list property '" + line + "'; expected 'property list COUNT_TYPE ITEM_TYPE NAME', " +
                                    kValidTypes);
        if (*ct == Scalar::f32 || *ct == Scalar::f64)
          throw GeometryIoError(path, line_at(line_no), "list count type must be an integer type, got '" + count_type + "'");
        p.is_list = true;
        p.count_type = *ct;
        p.type = *it;
      } else {
        auto t = parse_scalar(type);
        ls >> p.name;
        if (!t || p.name.empty())
          throw GeometryIoError(path, line_at(line_no),
                                "bad property '" + line + "'; expected 'property TYPE NAME', " + kValidTypes);
        p.type = *t;
      }
      elements.back().properties.push_back(std::move(p));
    } else if (keyword == "end_header") {
      ended = true;
      break;
    } else {
      throw GeometryIoError(path, line_at(line_no),
                            "unknown header keyword '" + keyword +
                                "'; valid: format, element, property, comment, obj_info, end_header");
    }
  }
  if (!ended) throw GeometryIoError(path, line_at(line_no), "header never ends: expected a line 'end_header'");
  if (!format) throw GeometryIoError(path, "header", "no 'format' line; expected e.g. 'format binary_little_endian 1.0'");

  const Element* vertex_el = nullptr;
  for (const auto& e : elements)
    if (e.name == "vertex") vertex_el = &e;
  if (!vertex_el) throw GeometryIoError(path, "header", "no 'element vertex N' line; a point or mesh file needs vertices");
  for (const char* axis : {"x", "y", "z"}) {
    const int i = property_index(*vertex_el, axis);
    if (i < 0 || vertex_el->properties[i].is_list)
      throw GeometryIoError(path, line_at(vertex_el->header_line),
                            std::string("element vertex has no scalar property '") + axis + "'; it needs x, y and z");
  }

  // A count in the header is only a claim: each row takes at least a byte per value and separator
  // (binary: the values' sizes), so a count the rest of the file cannot hold is refused before
  // anything is sized by it.
  const std::size_t available = bytes.size() - pos;
  for (const auto& e : elements) {
    std::size_t row = 0;
    for (const auto& p : e.properties) row += *format == Format::ascii ? 2 : scalar_size(p.is_list ? p.count_type : p.type);
    const std::size_t fits = *format == Format::ascii ? (available + 1) / std::max<std::size_t>(row, 1) : available / std::max<std::size_t>(row, 1);
    if (row > 0 && e.count > fits)
      throw GeometryIoError(path, line_at(e.header_line),
                            "element '" + e.name + "' has " + std::to_string(e.count) + " rows, but the " +
                                std::to_string(available) + " bytes after the header hold at most " + std::to_string(fits) +
                                "; the file is truncated or the count is wrong");
  }

  // --- data ---
  TriangleMesh mesh;
  DataCursor cur(path, bytes, pos, *format, line_no + 1);
  for (const auto& e : elements) {
    const bool is_vertex = &e == vertex_el;
    const bool is_face = e.name == "face";
    int ix = -1, iy = -1, iz = -1, inx = -1, iny = -1, inz = -1, ilabel = -1, iindices = -1;
    if (is_vertex) {
      ix = property_index(e, "x"), iy = property_index(e, "y"), iz = property_index(e, "z");
      inx = property_index(e, "nx"), iny = property_index(e, "ny"), inz = property_index(e, "nz");
      if (inx < 0 || iny < 0 || inz < 0) inx = iny = inz = -1;
      mesh.vertices.resize(e.count);
      if (inx >= 0) mesh.normals.resize(e.count);
    }
    if (is_face) {
      iindices = property_index(e, "vertex_indices");
      if (iindices < 0) iindices = property_index(e, "vertex_index");
      if (iindices < 0 || !e.properties[iindices].is_list)
        throw GeometryIoError(path, line_at(e.header_line),
                              "element face has no list property 'vertex_indices' (or 'vertex_index')");
      mesh.triangles.reserve(e.count);
    }
    ilabel = property_index(e, "label");
    if (ilabel >= 0 && e.properties[ilabel].is_list) ilabel = -1;
    if (ilabel >= 0 && is_vertex) mesh.vertex_labels.resize(e.count);
    if (ilabel >= 0 && is_face) mesh.face_labels.reserve(e.count);

    std::vector<int> polygon;
    if (e.properties.empty()) continue;  // rows without values take no bytes
    for (std::size_t r = 0; r < e.count; ++r) {
      int face_label = 0;
      for (int pi = 0; pi < static_cast<int>(e.properties.size()); ++pi) {
        const Property& p = e.properties[pi];
        if (p.is_list) {
          const std::string what = "the count of list '" + p.name + "' of " + e.name + " " + std::to_string(r) +
                                   " of " + std::to_string(e.count);
          const std::string where = cur.where();
          const double n = cur.read(p.count_type, what);
          if (n < 0) throw GeometryIoError(path, where, "negative list count in " + what);
          // Every item takes at least a byte, so a count beyond the bytes left is a corrupt file.
          if (!(n <= static_cast<double>(bytes.size() - cur.position())) || n != std::floor(n))
            throw GeometryIoError(path, where,
                                  "list count " + std::to_string(n) + " in " + what + " is not a whole number of items " +
                                      "the rest of the file could hold (" + std::to_string(bytes.size() - cur.position()) +
                                      " bytes)");
          polygon.clear();
          for (long long k = 0; k < static_cast<long long>(n); ++k) {
            const double v = cur.read(p.type, "item " + std::to_string(k) + " of list '" + p.name + "' of " + e.name +
                                                  " " + std::to_string(r) + " of " + std::to_string(e.count));
            if (pi == iindices) {
              if (!(v >= 0 && v < static_cast<double>(vertex_el->count)))  // NaN included
                throw GeometryIoError(path, cur.where(),
                                      "face " + std::to_string(r) + " refers to vertex " +
                                          (v == std::floor(v) && std::abs(v) < 1e18 ? std::to_string(static_cast<long long>(v))
                                                                                   : std::to_string(v)) +
                                          "; valid indices: 0.." + std::to_string(static_cast<long long>(vertex_el->count) - 1));
              polygon.push_back(static_cast<int>(v));
            }
          }
          if (pi == iindices && polygon.size() < 3)
            throw GeometryIoError(path, where,
                                  "face " + std::to_string(r) + " has " + std::to_string(polygon.size()) +
                                      " vertices; a face needs at least 3");
        } else {
          const double v = cur.read(p.type, "property '" + p.name + "' of " + e.name + " " + std::to_string(r) + " of " +
                                                std::to_string(e.count));
          const auto label = [&] {
            const auto l = to_int(v);
            if (!l)
              throw GeometryIoError(path, cur.where(),
                                    "label " + std::to_string(v) + " of " + e.name + " " + std::to_string(r) +
                                        " is not a whole number in int range");
            return *l;
          };
          if (is_vertex) {
            if (pi == ix) mesh.vertices[r].x() = to_float(v);
            else if (pi == iy) mesh.vertices[r].y() = to_float(v);
            else if (pi == iz) mesh.vertices[r].z() = to_float(v);
            else if (pi == inx) mesh.normals[r].x() = to_float(v);
            else if (pi == iny) mesh.normals[r].y() = to_float(v);
            else if (pi == inz) mesh.normals[r].z() = to_float(v);
            else if (pi == ilabel) mesh.vertex_labels[r] = label();
          } else if (is_face && pi == ilabel) {
            face_label = label();
          }
        }
      }
      if (is_face) {
        // Fan triangulation keeps planar convex polygons exact.
        for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
          mesh.triangles.push_back({polygon[0], polygon[k], polygon[k + 1]});
          if (ilabel >= 0) mesh.face_labels.push_back(face_label);
        }
      }
    }
  }
  return mesh;
}

}  // namespace sfc::geometry::detail
