// RangeImage: what a sheet-of-light scanner delivers, one profile (row) per laser line.
//
// Each pixel is a 16-bit range code: the range bin along the camera column where the laser
// line was seen, times the calibration's codes_per_bin (1 for whole bins, 16 for a scanner with
// 1/16-bin sub-pixel peaks). One code, `no_measurement`, marks a pixel where nothing was seen
// (out of the range window, shadowed, dropped out). Column c of profile p is at(c, p); a
// Calibration turns (column, code) into a point in the laser plane.
//
//   sfc::range::RangeImage image(512, 0);          // 512 columns, no profiles yet
//   std::vector<std::uint16_t> profile(512, image.no_measurement());
//   profile[100] = 37;
//   image.append_profile(profile);
//   assert(image.profiles() == 1 && image.is_measured(100, 0));
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace sfc::range {

class RangeImage {
 public:
  static constexpr std::uint16_t kDefaultNoMeasurement = 0xFFFF;

  RangeImage() = default;
  RangeImage(std::size_t width, std::size_t profiles,
             std::uint16_t no_measurement = kDefaultNoMeasurement)
      : width_(width), profiles_(profiles), no_measurement_(no_measurement),
        codes_(width * profiles, no_measurement) {}

  std::size_t width() const noexcept { return width_; }
  std::size_t profiles() const noexcept { return profiles_; }
  std::uint16_t no_measurement() const noexcept { return no_measurement_; }

  std::uint16_t at(std::size_t column, std::size_t profile) const {
    assert(column < width_ && profile < profiles_);
    return codes_[profile * width_ + column];
  }
  std::uint16_t& at(std::size_t column, std::size_t profile) {
    assert(column < width_ && profile < profiles_);
    return codes_[profile * width_ + column];
  }
  bool is_measured(std::size_t column, std::size_t profile) const {
    return at(column, profile) != no_measurement_;
  }

  std::span<const std::uint16_t> profile(std::size_t p) const {
    assert(p < profiles_);
    return {codes_.data() + p * width_, width_};
  }
  std::span<std::uint16_t> profile(std::size_t p) {
    assert(p < profiles_);
    return {codes_.data() + p * width_, width_};
  }
  void append_profile(std::span<const std::uint16_t> codes) {
    assert(codes.size() == width_);
    codes_.insert(codes_.end(), codes.begin(), codes.end());
    ++profiles_;
  }

  // Row-major, profile after profile.
  const std::vector<std::uint16_t>& codes() const noexcept { return codes_; }
  std::vector<std::uint16_t>& codes() noexcept { return codes_; }

  std::size_t measured_count() const;

  bool operator==(const RangeImage&) const = default;

 private:
  std::size_t width_ = 0;
  std::size_t profiles_ = 0;
  std::uint16_t no_measurement_ = kDefaultNoMeasurement;
  std::vector<std::uint16_t> codes_;
};

}  // namespace sfc::range
