#include "sfc/range/range_image.hpp"

#include <algorithm>

namespace sfc::range {

std::size_t RangeImage::measured_count() const {
  return static_cast<std::size_t>(
      std::count_if(codes_.begin(), codes_.end(), [this](std::uint16_t c) { return c != no_measurement_; }));
}

}  // namespace sfc::range
