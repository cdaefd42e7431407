#pragma once
// What is drawn over every frame, and where: the tank gauge (level / e0 as a bar whose colour goes from green
// through yellow to red as it drains, replaced by a red DEPLETED mark once the level is at or below ε) and
// labelled lines of text. The geometry is a pure function of the frame size so that a test can read the gauge
// back from the pixels.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace etank::render {

struct FrameSize {
  int width = 640;
  int height = 480;
};

// "WxH", e.g. "640x480"; throws UserError naming `flag` and the text when it is not two positive integers.
FrameSize parse_frame_size(std::string_view text, std::string_view flag);

struct TankGauge {
  double level_j = 0.0;    // e_k
  double initial_j = 1.0;  // e0 (> 0)
  bool depleted = false;   // e_k <= ε: the gate zeroes the torque
};

struct FrameOverlay {
  std::string title;                                        // top left: policy and tank mode
  std::vector<std::pair<std::string, std::string>> lines;   // top right: label, value
  std::optional<TankGauge> gauge;                           // bottom: absent when no tank gates (tank off)
};

// A rectangle in image coordinates: x to the right, y downwards from the top-left pixel, in pixels.
struct PixelRect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

struct GaugeGeometry {
  PixelRect frame;  // the gauge's outline
  PixelRect bar;    // inside the outline: filled from the left to level / e0 of its width
};
GaugeGeometry gauge_geometry(FrameSize size);

using Rgb = std::array<float, 3>;  // components in [0, 1]

// Fraction of the bar that is filled: level / e0 clamped to [0, 1], 0 once depleted.
double gauge_fill_fraction(const TankGauge& gauge);
// The fill colour: green when full, yellow at half, red when empty.
Rgb gauge_fill_colour(double fraction);
inline constexpr Rgb kGaugeEmptyColour = {0.12f, 0.12f, 0.12f};     // the unfilled part of the bar
inline constexpr Rgb kGaugeDepletedColour = {0.75f, 0.0f, 0.0f};    // the bar once depleted (DEPLETED mark)

}  // namespace etank::render
