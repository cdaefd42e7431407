#pragma once
// Figures through gnuplot (Debian's gnuplot-nox, pngcairo terminal): curves with a shaded band, the shape of
// every figure in the paper (mean over seeds or episodes with a min–max or ±std band).
#include <filesystem>
#include <string>
#include <vector>

namespace etank::experiments {

struct BandSeries {
  std::string label;
  std::vector<double> x;
  std::vector<double> mean;
  std::vector<double> low;   // band lower edge (same length as x)
  std::vector<double> high;  // band upper edge
};

// A horizontal dashed line, e.g. a task energy e* or a reference agent's level.
struct ReferenceLine {
  std::string label;
  double y = 0.0;
};

struct PlotSpec {
  std::string title;
  std::string x_label;
  std::string y_label;
  bool log_y = false;
  std::vector<BandSeries> series;
  bool integer_x = false;  // x counts something (epochs, steps): whole-number ticks only
  std::vector<ReferenceLine> reference_lines = {};
  bool markers = false;    // a point at every x (curves through a few settings, single runs)
};

enum class Band { min_max, standard_deviation };

// Mean of several equally indexed curves (one per seed or episode) with the chosen band. Curves of
// different lengths are cut to the shortest. Throws std::invalid_argument if there is no curve or x is short.
BandSeries summarize_runs(std::string label, const std::vector<double>& x,
                          const std::vector<std::vector<double>>& runs, Band band);

// Renders spec to png_path atomically (a temporary PNG renamed into place). Throws UserError when gnuplot
// is missing or fails; the message carries gnuplot's own complaint.
void render_band_plot(const PlotSpec& spec, const std::filesystem::path& png_path);

// Several plots stacked in one column of one PNG (a shared time axis: e.g. torque above tank level), each
// with its own title, labels and legend. Same atomicity and errors as render_band_plot.
void render_stacked_plots(const std::vector<PlotSpec>& panels, const std::filesystem::path& png_path);

}  // namespace etank::experiments
