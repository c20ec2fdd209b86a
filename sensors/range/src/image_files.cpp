#include "sfc/range/image_files.hpp"

#include "sfc/range/input_error.hpp"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <csetjmp>
#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>

namespace sfc::range {
namespace {

// Next whitespace-separated header token of a PNM file, skipping '#' comments.
std::string pnm_token(std::istream& in, const std::filesystem::path& file) {
  std::string token;
  int c = in.get();
  while (c != EOF) {
    if (c == '#') {
      while (c != EOF && c != '\n') c = in.get();
    } else if (std::isspace(c)) {
      if (!token.empty()) return token;
    } else {
      token.push_back(static_cast<char>(c));
    }
    c = in.get();
  }
  if (token.empty()) throw InputError(file, 0, 0, "truncated PGM header");
  return token;
}

long pnm_number(std::istream& in, const std::filesystem::path& file, const char* what) {
  const std::string t = pnm_token(in, file);
  if (t.empty() || !std::all_of(t.begin(), t.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }) ||
      t.size() > 9)
    throw InputError(file, 0, 0, std::string("PGM ") + what + " is '" + t + "', expected a positive integer");
  return std::stol(t);
}

struct PngReadState {
  std::string error;
  std::jmp_buf jump;
};

void png_error_handler(png_structp png, png_const_charp message) {
  auto* state = static_cast<PngReadState*>(png_get_error_ptr(png));
  state->error = message;
  std::longjmp(state->jump, 1);
}
void png_warning_handler(png_structp, png_const_charp) {}

struct FileCloser {
  void operator()(std::FILE* f) const { if (f) std::fclose(f); }
};

}  // namespace

RangeImage read_pgm16(const std::filesystem::path& file, std::uint16_t no_measurement) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file, 0, 0, "cannot open the file for reading");
  char magic[2] = {};
  in.read(magic, 2);
  if (in.gcount() != 2 || magic[0] != 'P' || magic[1] != '5')
    throw InputError(file, 0, 0, "not a binary PGM: it does not start with 'P5'");
  const long width = pnm_number(in, file, "width");
  const long height = pnm_number(in, file, "height");
  const long maxval = pnm_number(in, file, "maxval");
  if (width <= 0 || height <= 0) throw InputError(file, 0, 0, "PGM size " + std::to_string(width) + " x " + std::to_string(height) + " is empty");
  if (maxval < 256 || maxval > 65535)
    throw InputError(file, 0, 0, "PGM maxval = " + std::to_string(maxval) +
                                     ". Violated constraint: 256 <= maxval <= 65535 (a 16-bit range image)");
  // The header's size is only a claim: refuse one the file cannot hold before allocating for it.
  const std::size_t need = static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 2;
  std::error_code ec;
  const auto file_size = std::filesystem::file_size(file, ec);
  const auto offset = in.tellg();  // -1 when the header ran into the end of the file: nothing is left
  const std::uintmax_t left = ec ? need : offset >= 0 ? file_size - static_cast<std::uintmax_t>(offset) : 0;
  if (left < need)
    throw InputError(file, 0, 0, "truncated: " + std::to_string(width) + " x " + std::to_string(height) +
                                     " 16-bit pixels need " + std::to_string(need) + " bytes, found " +
                                     std::to_string(left));
  RangeImage image(static_cast<std::size_t>(width), static_cast<std::size_t>(height), no_measurement);
  std::vector<unsigned char> bytes(need);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (static_cast<std::size_t>(in.gcount()) != bytes.size())
    throw InputError(file, 0, 0, "truncated: " + std::to_string(width) + " x " + std::to_string(height) +
                                     " 16-bit pixels need " + std::to_string(bytes.size()) + " bytes, found " +
                                     std::to_string(in.gcount()));
  for (std::size_t i = 0; i < image.codes().size(); ++i)
    image.codes()[i] = static_cast<std::uint16_t>((bytes[2 * i] << 8) | bytes[2 * i + 1]);
  return image;
}

void write_pgm16(const std::filesystem::path& file, const RangeImage& image) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << "P5\n# SFC range image, no_measurement " << image.no_measurement() << "\n"
      << image.width() << " " << image.profiles() << "\n65535\n";
  std::vector<unsigned char> bytes(image.codes().size() * 2);
  for (std::size_t i = 0; i < image.codes().size(); ++i) {
    bytes[2 * i] = static_cast<unsigned char>(image.codes()[i] >> 8);
    bytes[2 * i + 1] = static_cast<unsigned char>(image.codes()[i] & 0xFF);
  }
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error(file.string() + ": cannot write the file");
}

RangeImage read_png16(const std::filesystem::path& file, std::uint16_t no_measurement) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(file.c_str(), "rb"));
  if (!f) throw InputError(file, 0, 0, "cannot open the file for reading");
  unsigned char signature[8] = {};
  if (std::fread(signature, 1, 8, f.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0)
    throw InputError(file, 0, 0, "not a PNG file: bad signature");
  PngReadState state;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &state, png_error_handler, png_warning_handler);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_read_struct(&png, &info, nullptr);
    throw std::bad_alloc();
  }
  RangeImage image;
  std::vector<png_bytep> rows;
  std::string problem;
  if (setjmp(state.jump) == 0) {
    png_init_io(png, f.get());
    png_set_sig_bytes(png, 8);
    png_read_info(png, info);
    const png_uint_32 width = png_get_image_width(png, info);
    const png_uint_32 height = png_get_image_height(png, info);
    const int depth = png_get_bit_depth(png, info);
    const int colour = png_get_color_type(png, info);
    if (depth != 16 || colour != PNG_COLOR_TYPE_GRAY) {
      problem = "PNG is " + std::to_string(depth) + "-bit with colour type " + std::to_string(colour) +
                "; a range image must be 16-bit greyscale (colour type 0)";
    } else {
      png_set_swap(png);  // PNG samples are big-endian; ours are host (little-endian)
      image = RangeImage(width, height, no_measurement);
      rows.resize(height);
      for (png_uint_32 r = 0; r < height; ++r)
        rows[r] = reinterpret_cast<png_bytep>(image.profile(r).data());
      png_read_image(png, rows.data());
      png_read_end(png, nullptr);
    }
  } else {
    problem = "corrupt or truncated PNG: " + state.error;
  }
  png_destroy_read_struct(&png, &info, nullptr);
  if (!problem.empty()) throw InputError(file, 0, 0, problem);
  return image;
}

void write_png16(const std::filesystem::path& file, const RangeImage& image) {
  std::unique_ptr<std::FILE, FileCloser> f(std::fopen(file.c_str(), "wb"));
  if (!f) throw std::runtime_error(file.string() + ": cannot open the file for writing");
  PngReadState state;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &state, png_error_handler, png_warning_handler);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!png || !info) {
    png_destroy_write_struct(&png, &info);
    throw std::bad_alloc();
  }
  std::vector<std::uint16_t> copy = image.codes();  // png_set_swap needs writable rows in some versions
  std::vector<png_bytep> rows(image.profiles());
  for (std::size_t r = 0; r < image.profiles(); ++r)
    rows[r] = reinterpret_cast<png_bytep>(copy.data() + r * image.width());
  volatile bool failed = false;
  if (setjmp(state.jump) == 0) {
    png_init_io(png, f.get());
    png_set_IHDR(png, info, static_cast<png_uint_32>(image.width()), static_cast<png_uint_32>(image.profiles()), 16,
                 PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    png_set_swap(png);
    png_write_image(png, rows.data());
    png_write_end(png, nullptr);
  } else {
    failed = true;
  }
  png_destroy_write_struct(&png, &info);
  if (failed) throw std::runtime_error(file.string() + ": cannot write the PNG: " + state.error);
}

RangeImage read_range_image(const std::filesystem::path& file, std::uint16_t no_measurement) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".pgm") return read_pgm16(file, no_measurement);
  if (ext == ".png") return read_png16(file, no_measurement);
  throw InputError(file, 0, 0, "unknown range image extension '" + ext + "'. Valid: .pgm, .png");
}

CalibratedImage read_calibrated_image(const std::filesystem::path& image, const std::filesystem::path& calibration_yaml) {
  CalibratedImage out;
  out.calibration = load_calibration_file(calibration_yaml);
  out.image = read_range_image(image, out.calibration.no_measurement);
  if (out.image.width() != static_cast<std::size_t>(out.calibration.calibration.columns()))
    throw InputError(image, 0, 0, "image is " + std::to_string(out.image.width()) + " columns wide; the calibration " +
                                      calibration_yaml.string() + " is for " +
                                      std::to_string(out.calibration.calibration.columns()) + " columns");
  const ConstantMotion motion = out.calibration.motion.value_or(ConstantMotion{0.0, 500.0});
  out.poses = ProfilePoses::constant_speed(Eigen::Isometry3d::Identity(), motion.speed, motion.profile_rate);
  return out;
}

}  // namespace sfc::range
