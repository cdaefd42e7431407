#include "render/frame_overlay.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>

#include "io/error.hpp"

namespace etank::render {
namespace {

bool parse_positive(std::string_view text, int& value) {
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size() && value > 0;
}

}  // namespace

FrameSize parse_frame_size(std::string_view text, std::string_view flag) {
  const std::size_t x = text.find('x');
  FrameSize size;
  if (x == std::string_view::npos || !parse_positive(text.substr(0, x), size.width) ||
      !parse_positive(text.substr(x + 1), size.height)) {
    throw UserError(fmt::format("{} '{}' is not WIDTHxHEIGHT in pixels (e.g. 640x480)", flag, text));
  }
  return size;
}

// Along the bottom edge, a margin of 2.5% of the height around it, a third of the width wide.
GaugeGeometry gauge_geometry(FrameSize size) {
  const int margin = std::max(4, size.height / 40);
  const int height = std::max(8, size.height / 20);
  GaugeGeometry g;
  g.frame = {margin, size.height - margin - height, std::max(16, size.width / 3), height};
  const int border = std::max(1, height / 8);
  g.bar = {g.frame.x + border, g.frame.y + border, g.frame.width - 2 * border, g.frame.height - 2 * border};
  return g;
}

double gauge_fill_fraction(const TankGauge& gauge) {
  if (gauge.depleted || !(gauge.initial_j > 0.0)) return 0.0;
  return std::clamp(gauge.level_j / gauge.initial_j, 0.0, 1.0);
}

Rgb gauge_fill_colour(double fraction) {
  const auto f = static_cast<float>(std::clamp(fraction, 0.0, 1.0));
  // Red rises to full by half, green falls from full at half: green → yellow → red as the tank drains.
  const float red = std::min(1.0f, 2.0f * (1.0f - f));
  const float green = std::min(1.0f, 2.0f * f);
  return {red, green * 0.85f, 0.1f};
}

}  // namespace etank::render
