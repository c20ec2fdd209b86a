#include "pcd_reader.hpp"

#include "file_bytes.hpp"

#include <charconv>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

namespace sfc::geometry::detail {
namespace {

struct Field {
  std::string name;
  std::size_t size = 4;
  char type = 'F';
  std::size_t count = 1;
  std::size_t offset = 0;  // within a point record (binary) or column index (ascii)
};

enum class Data { ascii, binary, binary_compressed };

double load_field(const char* p, const Field& f) {
  switch (f.type) {
    case 'F': return f.size == 4 ? load_scalar<float>(p, false) : load_scalar<double>(p, false);
    case 'I':
      switch (f.size) {
        case 1: return static_cast<signed char>(*p);
        case 2: return load_scalar<std::int16_t>(p, false);
        case 4: return load_scalar<std::int32_t>(p, false);
        default: return static_cast<double>(load_scalar<std::int64_t>(p, false));
      }
    default:
      switch (f.size) {
        case 1: return static_cast<unsigned char>(*p);
        case 2: return load_scalar<std::uint16_t>(p, false);
        case 4: return load_scalar<std::uint32_t>(p, false);
        default: return static_cast<double>(load_scalar<std::uint64_t>(p, false));
      }
  }
}

// LZF as used by PCL's binary_compressed: literal runs (ctrl < 32) and back references.
bool lzf_decompress(const unsigned char* in, std::size_t in_len, unsigned char* out, std::size_t out_len) {
  std::size_t ip = 0, op = 0;
  while (ip < in_len) {
    std::size_t ctrl = in[ip++];
    if (ctrl < 32) {
      const std::size_t len = ctrl + 1;
      if (ip + len > in_len || op + len > out_len) return false;
      std::memcpy(out + op, in + ip, len);
      ip += len;
      op += len;
    } else {
      std::size_t len = ctrl >> 5;
      if (len == 7) {
        if (ip >= in_len) return false;
        len += in[ip++];
      }
      if (ip >= in_len) return false;
      const std::size_t back = ((ctrl & 0x1f) << 8) + in[ip++] + 1;
      len += 2;
      if (back > op || op + len > out_len) return false;
      for (std::size_t k = 0; k < len; ++k, ++op) out[op] = out[op - back];  // may overlap
    }
  }
  return op == out_len;
}

}  // namespace

bool looks_like_pcd(const std::string& bytes) {
  const std::size_t n = std::min<std::size_t>(bytes.size(), 512);
  const std::string head = bytes.substr(0, n);
  return head.rfind("# .PCD", 0) == 0 || head.rfind("VERSION", 0) == 0 || head.find("\nFIELDS ") != std::string::npos;
}

PointCloud read_pcd(const std::filesystem::path& path, const std::string& bytes, PcdLayout* layout) {
  Eigen::Vector3f viewpoint = Eigen::Vector3f::Zero();
  std::vector<Field> fields;
  std::vector<std::size_t> sizes, counts;
  std::vector<char> types;
  long long width = -1, height = -1, points = -1;
  std::optional<Data> data;
  std::size_t pos = 0, line_no = 0;
  std::size_t fields_line = 0;

  while (!data) {
    if (pos >= bytes.size())
      throw GeometryIoError(path, line_at(line_no + 1), "header never ends: expected a 'DATA ascii|binary|binary_compressed' line");
    std::size_t eol = bytes.find('\n', pos);
    if (eol == std::string::npos) eol = bytes.size();
    std::string line = bytes.substr(pos, eol - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = std::min(eol + 1, bytes.size());
    ++line_no;
    std::istringstream ls(line);
    std::string key;
    ls >> key;
    if (key.empty() || key[0] == '#') continue;
    const auto bad = [&](const std::string& what) { throw GeometryIoError(path, line_at(line_no), what); };
    if (key == "VERSION") {
      continue;
    } else if (key == "FIELDS") {
      std::string name;
      while (ls >> name) fields.push_back(Field{name});
      fields_line = line_no;
      if (fields.empty()) bad("FIELDS lists no field; expected e.g. 'FIELDS x y z'");
    } else if (key == "SIZE") {
      std::size_t s;
      while (ls >> s) {
        if (s != 1 && s != 2 && s != 4 && s != 8) bad("SIZE " + std::to_string(s) + " is invalid; valid sizes: 1, 2, 4, 8");
        sizes.push_back(s);
      }
    } else if (key == "TYPE") {
      std::string t;
      while (ls >> t) {
        if (t != "F" && t != "I" && t != "U") bad("TYPE '" + t + "' is invalid; valid types: F, I, U");
        types.push_back(t[0]);
      }
    } else if (key == "COUNT") {
      long long c;
      while (ls >> c) {
        if (c < 1) bad("COUNT " + std::to_string(c) + " is invalid; a field count must be >= 1");
        counts.push_back(static_cast<std::size_t>(c));
      }
    } else if (key == "WIDTH") {
      if (!(ls >> width) || width < 0) bad("bad WIDTH; expected a non-negative integer");
    } else if (key == "HEIGHT") {
      if (!(ls >> height) || height < 0) bad("bad HEIGHT; expected a non-negative integer");
    } else if (key == "VIEWPOINT") {
      float tx = 0, ty = 0, tz = 0;
      if (!(ls >> tx >> ty >> tz)) bad("bad VIEWPOINT; expected 'VIEWPOINT tx ty tz qw qx qy qz'");
      viewpoint = {tx, ty, tz};
    } else if (key == "POINTS") {
      if (!(ls >> points) || points < 0) bad("bad POINTS; expected a non-negative integer");
    } else if (key == "DATA") {
      std::string d;
      ls >> d;
      if (d == "ascii") data = Data::ascii;
      else if (d == "binary") data = Data::binary;
      else if (d == "binary_compressed") data = Data::binary_compressed;
      else bad("DATA '" + d + "' is invalid; valid: ascii, binary, binary_compressed");
    } else {
      bad("unknown header key '" + key + "'; valid: VERSION FIELDS SIZE TYPE COUNT WIDTH HEIGHT VIEWPOINT POINTS DATA");
    }
  }

  const auto header_error = [&](const std::string& what) { throw GeometryIoError(path, "header", what); };
  if (fields.empty()) header_error("no FIELDS line; expected e.g. 'FIELDS x y z'");
  if (sizes.size() != fields.size())
    header_error("SIZE has " + std::to_string(sizes.size()) + " entries but FIELDS has " + std::to_string(fields.size()));
  if (types.size() != fields.size())
    header_error("TYPE has " + std::to_string(types.size()) + " entries but FIELDS has " + std::to_string(fields.size()));
  if (counts.empty()) counts.assign(fields.size(), 1);
  if (counts.size() != fields.size())
    header_error("COUNT has " + std::to_string(counts.size()) + " entries but FIELDS has " + std::to_string(fields.size()));
  if (points < 0) {
    if (width < 0) header_error("neither POINTS nor WIDTH is given");
    points = width * std::max(height, 1LL);
  }
  long long cells = 0;
  if (width >= 0 && height >= 0 && (__builtin_mul_overflow(width, height, &cells) || cells != points))
    header_error("WIDTH x HEIGHT = " + std::to_string(width) + " x " + std::to_string(height) + " = " +
                 std::to_string(static_cast<double>(width) * static_cast<double>(height)) + " but POINTS = " +
                 std::to_string(points) + "; they must agree");

  std::size_t point_bytes = 0, columns = 0;
  int ix = -1, iy = -1, iz = -1, inx = -1, iny = -1, inz = -1, ilabel = -1;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    Field& f = fields[i];
    f.size = sizes[i];
    f.type = types[i];
    f.count = counts[i];
    if (f.type == 'F' && f.size != 4 && f.size != 8)
      header_error("field '" + f.name + "' is TYPE F with SIZE " + std::to_string(f.size) + "; F needs SIZE 4 or 8");
    f.offset = *data == Data::ascii ? columns : point_bytes;
    if (f.count > bytes.size())  // every value takes at least a byte: also keeps the sums below exact
      header_error("field '" + f.name + "' has COUNT " + std::to_string(f.count) + ", more values than the file has bytes");
    point_bytes += f.size * f.count;
    columns += f.count;
    const int ii = static_cast<int>(i);
    if (f.name == "x") ix = ii;
    else if (f.name == "y") iy = ii;
    else if (f.name == "z") iz = ii;
    else if (f.name == "normal_x") inx = ii;
    else if (f.name == "normal_y") iny = ii;
    else if (f.name == "normal_z") inz = ii;
    else if (f.name == "label") ilabel = ii;
  }
  if (ix < 0 || iy < 0 || iz < 0)
    throw GeometryIoError(path, line_at(fields_line), "FIELDS lacks x, y or z; a point file needs all three");
  if (inx < 0 || iny < 0 || inz < 0) inx = iny = inz = -1;

  const std::size_t n = static_cast<std::size_t>(points);
  // POINTS is only a claim: the data must be able to hold that many points before anything is sized
  // by it (ascii: a value and a separator per column at least; binary: point_bytes each).
  const std::size_t available = bytes.size() - pos;
  if (*data == Data::ascii && n > (available + 1) / (2 * columns))
    throw GeometryIoError(path, line_at(line_no + 1),
                          "POINTS = " + std::to_string(n) + ", but the " + std::to_string(available) +
                              " bytes after the header hold at most " + std::to_string((available + 1) / (2 * columns)) +
                              " points of " + std::to_string(columns) + " values");
  if (*data == Data::binary && n > available / point_bytes) {
    const std::size_t complete = available / point_bytes;
    throw GeometryIoError(path, byte_at(pos + complete * point_bytes),
                          "file ends inside point " + std::to_string(complete) + " of " + std::to_string(n) +
                              "; DATA binary needs " + std::to_string(n) + " points x " + std::to_string(point_bytes) +
                              " bytes after the header, the file has " + std::to_string(available));
  }
  if (*data == Data::binary_compressed && n > (std::size_t{1} << 32) / point_bytes)
    throw GeometryIoError(path, "header", "POINTS = " + std::to_string(n) + " x " + std::to_string(point_bytes) +
                                              " bytes is more than DATA binary_compressed can hold (4 GiB)");
  if (layout) {
    layout->width = width >= 0 ? width : points;
    layout->height = height >= 0 ? height : 1;
    layout->viewpoint = viewpoint;
  }
  PointCloud cloud;
  cloud.positions.resize(n);
  if (inx >= 0) cloud.normals.resize(n);
  if (ilabel >= 0) cloud.labels.resize(n);
  const auto store = [&](std::size_t r, std::size_t fi, double v) {
    const int f = static_cast<int>(fi);
    if (f == ix) cloud.positions[r].x() = to_float(v);
    else if (f == iy) cloud.positions[r].y() = to_float(v);
    else if (f == iz) cloud.positions[r].z() = to_float(v);
    else if (f == inx) cloud.normals[r].x() = to_float(v);
    else if (f == iny) cloud.normals[r].y() = to_float(v);
    else if (f == inz) cloud.normals[r].z() = to_float(v);
    else if (f == ilabel) {
      const auto label = to_int(v);
      if (!label)
        throw GeometryIoError(path, "point " + std::to_string(r),
                              "label " + std::to_string(v) + " is not a whole number in int range");
      cloud.labels[r] = *label;
    }
  };

  if (*data == Data::ascii) {
    std::size_t r = 0;
    while (r < n) {
      if (pos >= bytes.size())
        throw GeometryIoError(path, line_at(line_no + 1),
                              "file ends after " + std::to_string(r) + " points; POINTS promises " + std::to_string(n));
      std::size_t eol = bytes.find('\n', pos);
      if (eol == std::string::npos) eol = bytes.size();
      const char* p = bytes.data() + pos;
      const char* end = bytes.data() + eol;
      pos = std::min(eol + 1, bytes.size());
      ++line_no;
      std::size_t column = 0;
      std::size_t fi = 0, within = 0;
      bool any = false;
      while (true) {
        while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
        if (p >= end) break;
        any = true;
        const char* tok_end = p;
        while (tok_end < end && !std::isspace(static_cast<unsigned char>(*tok_end))) ++tok_end;
        double v = 0;
        const std::string token(p, tok_end);
        if (token == "nan" || token == "NaN" || token == "NAN") {
          v = std::numeric_limits<double>::quiet_NaN();
        } else {
          const auto [ptr, ec] = std::from_chars(p, tok_end, v);
          if (ec != std::errc() || ptr != tok_end)
            throw GeometryIoError(path, line_at(line_no),
                                  "column " + std::to_string(column + 1) + " '" + token.substr(0, 40) + "' is not a number");
        }
        if (column >= columns)
          throw GeometryIoError(path, line_at(line_no),
                                "more than " + std::to_string(columns) + " values on a point line; FIELDS/COUNT give " +
                                    std::to_string(columns));
        if (within == 0) store(r, fi, v);
        if (++within == fields[fi].count) within = 0, ++fi;
        ++column;
        p = tok_end;
      }
      if (!any) continue;  // blank line
      if (column != columns)
        throw GeometryIoError(path, line_at(line_no),
                              std::to_string(column) + " values on a point line; FIELDS/COUNT give " + std::to_string(columns));
      ++r;
    }
  } else if (*data == Data::binary) {
    const std::size_t available = bytes.size() - pos;
    if (available < n * point_bytes) {
      const std::size_t complete = available / point_bytes;
      throw GeometryIoError(path, byte_at(pos + complete * point_bytes),
                            "file ends inside point " + std::to_string(complete) + " of " + std::to_string(n) +
                                "; DATA binary needs " + std::to_string(n) + " points x " + std::to_string(point_bytes) +
                                " bytes = " + std::to_string(n * point_bytes) + " bytes after the header, the file has " +
                                std::to_string(available));
    }
    const char* base = bytes.data() + pos;
    for (std::size_t r = 0; r < n; ++r)
      for (std::size_t fi = 0; fi < fields.size(); ++fi)
        store(r, fi, load_field(base + r * point_bytes + fields[fi].offset, fields[fi]));
  } else {
    if (bytes.size() - pos < 8)
      throw GeometryIoError(path, byte_at(pos), "file ends before the binary_compressed sizes (two uint32 values)");
    const std::uint32_t compressed = load_scalar<std::uint32_t>(bytes.data() + pos, false);
    const std::uint32_t uncompressed = load_scalar<std::uint32_t>(bytes.data() + pos + 4, false);
    if (std::uint64_t{uncompressed} != std::uint64_t{n} * point_bytes)
      throw GeometryIoError(path, byte_at(pos + 4),
                            "uncompressed size " + std::to_string(uncompressed) + " does not match " + std::to_string(n) +
                                " points x " + std::to_string(point_bytes) + " bytes = " + std::to_string(n * point_bytes));
    // LZF turns 3 bytes into at most 264: a larger claim is corrupt, and is refused before allocating.
    if (uncompressed / 88 > compressed)
      throw GeometryIoError(path, byte_at(pos + 4),
                            "uncompressed size " + std::to_string(uncompressed) + " cannot come from " +
                                std::to_string(compressed) + " bytes of LZF data");
    if (bytes.size() - pos - 8 < compressed)
      throw GeometryIoError(path, byte_at(bytes.size()),
                            "file ends inside the compressed data: " + std::to_string(compressed) + " bytes announced, " +
                                std::to_string(bytes.size() - pos - 8) + " present");
    std::vector<unsigned char> raw(uncompressed);
    if (!lzf_decompress(reinterpret_cast<const unsigned char*>(bytes.data() + pos + 8), compressed, raw.data(),
                        raw.size()))
      throw GeometryIoError(path, byte_at(pos + 8), "corrupt LZF data in DATA binary_compressed");
    // Compressed PCD stores each field for all points contiguously (structure of arrays).
    std::size_t column_start = 0;
    for (std::size_t fi = 0; fi < fields.size(); ++fi) {
      const std::size_t stride = fields[fi].size * fields[fi].count;
      for (std::size_t r = 0; r < n; ++r)
        store(r, fi, load_field(reinterpret_cast<const char*>(raw.data()) + column_start + r * stride, fields[fi]));
      column_start += stride * n;
    }
  }
  return cloud;
}

}  // namespace sfc::geometry::detail
