#include "experiments/plot.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>

#include "io/atomic_file.hpp"
#include "io/error.hpp"

namespace etank::experiments {

namespace fs = std::filesystem;

BandSeries summarize_runs(std::string label, const std::vector<double>& x,
                          const std::vector<std::vector<double>>& runs, Band band) {
  if (runs.empty()) throw std::invalid_argument("summarize_runs: no curve for '" + label + "'");
  std::size_t length = x.size();
  for (const auto& run : runs) length = std::min(length, run.size());
  BandSeries series{std::move(label), {x.begin(), x.begin() + static_cast<long>(length)}, {}, {}, {}};
  for (std::size_t i = 0; i < length; ++i) {
    double sum = 0.0, lowest = runs[0][i], highest = runs[0][i];
    for (const auto& run : runs) {
      sum += run[i];
      lowest = std::min(lowest, run[i]);
      highest = std::max(highest, run[i]);
    }
    const double mean = sum / static_cast<double>(runs.size());
    series.mean.push_back(mean);
    if (band == Band::min_max) {
      series.low.push_back(lowest);
      series.high.push_back(highest);
    } else {
      double squares = 0.0;
      for (const auto& run : runs) squares += (run[i] - mean) * (run[i] - mean);
      const double std_dev = std::sqrt(squares / static_cast<double>(runs.size()));
      series.low.push_back(mean - std_dev);
      series.high.push_back(mean + std_dev);
    }
  }
  return series;
}

namespace {

// gnuplot single-quoted strings escape a quote by doubling it.
std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += (c == '\'') ? std::string("''") : std::string(1, c);
  return out + "'";
}

constexpr std::array<const char*, 6> kColours = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

void write_series_data(const BandSeries& series, const fs::path& path) {
  std::string text;
  for (std::size_t i = 0; i < series.x.size(); ++i) {
    text += fmt::format("{} {} {} {}\n", series.x[i], series.mean[i], series.low[i], series.high[i]);
  }
  io::write_file_atomic(path, text);
}

// gnuplot exits 0 even when its PNG could not be written whole (a full disk): a PNG is complete when it
// ends with its IEND chunk.
bool png_is_complete(const fs::path& path) {
  static constexpr unsigned char kEnd[] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
  std::ifstream in(path, std::ios::binary);
  if (!in.seekg(-static_cast<std::streamoff>(sizeof kEnd), std::ios::end)) return false;
  char tail[sizeof kEnd];
  if (!in.read(tail, sizeof tail)) return false;
  return std::memcmp(tail, kEnd, sizeof kEnd) == 0;
}

// Why a PNG is incomplete, when the file system says so.
std::string space_left(const fs::path& directory) {
  std::error_code error;
  const fs::space_info space = fs::space(directory, error);
  if (error) return "";
  return fmt::format(" ({} bytes free on its file system{})", space.available,
                     space.available < 65536 ? ": No space left on device" : "");
}

// One panel: its labels, axes and curves. Everything a panel sets is set again by the next one, so panels of
// a multiplot do not inherit each other's settings.
std::string panel_script(const PlotSpec& spec, const std::vector<fs::path>& data) {
  std::string s = "set title " + quoted(spec.title) + "\nset xlabel " + quoted(spec.x_label) + "\nset ylabel " +
                  quoted(spec.y_label) + "\nset grid\n";
  // The legend sits below the plot, where it cannot cover a curve.
  s += "set key outside below center horizontal Left reverse samplen 2\n";
  s += spec.log_y ? "set logscale y\n" : "unset logscale y\n";
  if (spec.integer_x) {
    double x_min = 0.0, x_max = 0.0;
    bool first = true;
    for (const auto& series : spec.series) {
      for (double x : series.x) {
        x_min = first ? x : std::min(x_min, x);
        x_max = first ? x : std::max(x_max, x);
        first = false;
      }
    }
    const double step = std::max(1.0, std::ceil((x_max - x_min) / 10.0));
    s += fmt::format("set xtics {}\nset format x '%.0f'\n", step);
  } else {
    s += "set xtics autofreq\nset format x '% h'\n";
  }
  s += "plot ";
  for (std::size_t i = 0; i < spec.series.size(); ++i) {
    const std::string colour = kColours[i % kColours.size()];
    const std::string file = quoted(data[i].string());
    if (i) s += ", \\\n     ";
    s += fmt::format("{} using 1:3:4 with filledcurves fs transparent solid 0.18 noborder lc rgb '{}' notitle, ",
                     file, colour);
    s += fmt::format("{} using 1:2 with {} lw 2 lc rgb '{}' title {}", file,
                     spec.markers ? "linespoints pt 7 ps 1.2" : "lines", colour, quoted(spec.series[i].label));
  }
  for (std::size_t i = 0; i < spec.reference_lines.size(); ++i) {
    const ReferenceLine& line = spec.reference_lines[i];
    s += fmt::format(", \\\n     {} with lines dt 2 lw 1.5 lc rgb '#444444' title {}", line.y, quoted(line.label));
  }
  return s + "\n";
}

// The whole figure: one panel, or several stacked in one column (gnuplot's multiplot).
std::string script_for(const std::vector<PlotSpec>& panels, const std::vector<std::vector<fs::path>>& data,
                       const fs::path& png) {
  const int height = panels.size() == 1 ? 600 : 380 * static_cast<int>(panels.size());
  std::string s = fmt::format("set terminal pngcairo size 960,{} enhanced font 'DejaVu Sans,11'\n", height);
  s += "set output " + quoted(png.string()) + "\n";
  if (panels.size() > 1) s += fmt::format("set multiplot layout {},1\n", panels.size());
  for (std::size_t p = 0; p < panels.size(); ++p) s += panel_script(panels[p], data[p]);
  if (panels.size() > 1) s += "unset multiplot\n";
  return s;
}

std::string read_all(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

void render_band_plot(const PlotSpec& spec, const fs::path& png_path) { render_stacked_plots({spec}, png_path); }

void render_stacked_plots(const std::vector<PlotSpec>& panels, const fs::path& png_path) {
  if (panels.empty()) throw std::invalid_argument("render_stacked_plots: no panel for " + png_path.string());
  for (const PlotSpec& spec : panels) {
    if (spec.series.empty()) throw std::invalid_argument("render_band_plot: no series for " + png_path.string());
  }
  const fs::path parent = png_path.has_parent_path() ? png_path.parent_path() : fs::path(".");
  const fs::path work = parent / fmt::format(".plot-{}-{}", png_path.stem().string(), ::getpid());
  std::error_code error;
  fs::create_directories(work, error);
  if (error) throw UserError("cannot create plot directory " + work.string() + ": " + error.message());
  std::vector<std::vector<fs::path>> data(panels.size());
  for (std::size_t p = 0; p < panels.size(); ++p) {
    for (std::size_t i = 0; i < panels[p].series.size(); ++i) {
      data[p].push_back(work / fmt::format("panel{}_series{}.dat", p, i));
      write_series_data(panels[p].series[i], data[p].back());
    }
  }
  const fs::path temp_png = work / "figure.png";
  const fs::path script = work / "figure.gp";
  io::write_file_atomic(script, script_for(panels, data, temp_png));
  const fs::path log = work / "gnuplot.log";
  const std::string command = fmt::format("gnuplot {} > {} 2>&1", quoted(script.string()), quoted(log.string()));
  const int status = std::system(command.c_str());
  const bool rendered = status == 0 && fs::file_size(temp_png, error) > 0 && !error;
  const bool whole = rendered && png_is_complete(temp_png);
  if (whole) fs::rename(temp_png, png_path, error);
  std::string complaint = read_all(log);
  const std::string space = space_left(work);
  fs::remove_all(work);
  if (rendered && !whole)
    throw UserError("cannot write " + png_path.string() + ": gnuplot wrote an incomplete PNG" + space);
  if (!rendered || error) {
    if (complaint.empty()) complaint = "is gnuplot installed? (scripts/setup installs gnuplot-nox)";
    for (char& c : complaint) c = (c == '\n') ? ' ' : c;  // one-line error
    throw UserError("plot " + png_path.string() + " failed: gnuplot said: " + complaint.substr(0, 400));
  }
}

}  // namespace etank::experiments
