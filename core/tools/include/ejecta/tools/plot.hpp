#pragma once
// A small line-plot utility for the PNG figures commands write beside their tables (`ejecta eos
// --grid`, sweeps, Pareto fronts). The plot is drawn by matplotlib (Agg backend) run by Debian's
// /usr/bin/python3 on a script and a JSON file written to a temporary folder: no data or label
// ever goes through a command line or into generated code. The PNG is written atomically (a
// temporary name in the same folder, then renamed). Write the data table first: a missing
// matplotlib throws, and the table should exist regardless.
#include <filesystem>
#include <string>
#include <vector>

namespace ejecta::core {

enum class AxisScale {
  linear,
  log,     // points <= 0 are left out (matplotlib masks them)
  symlog,  // logarithmic for |v| > linthresh, linear within; shows zeros and negative values
};

struct LineSeries {
  std::string label;      // legend text, taken literally ('$' is not mathtext); "" for no entry
  std::vector<double> x, y;  // equal lengths; a NaN leaves a gap in the line
  bool markers = false;   // draw a marker at each point as well
  std::string linestyle;  // matplotlib's: "" or "-" solid, "--" dashed, ":" dotted, "-." dash-dot,
                          // "none" no line (a scatter: markers only)
  std::string color;      // a matplotlib colour ("0.5" grey, "tab:red", "#1f77b4"); "": automatic
  std::string marker;     // with markers: a matplotlib marker ("o", "s", "D", "*", "^"); "": "o"
  double marker_size = 0.0;  // with markers: in points; 0: 3
  // Empty, or one text per point, written beside it (small, in the series' colour; "" for none),
  // taken literally like the labels: the settings of the marked points of a Pareto plot.
  std::vector<std::string> point_labels;
};

struct PlotSpec {
  std::string title, xlabel, ylabel;  // taken literally, like the labels
  AxisScale xscale = AxisScale::linear, yscale = AxisScale::linear;
  double x_linthresh = 0.0, y_linthresh = 0.0;  // for symlog; 0: chosen from the data
  std::vector<LineSeries> series;
  std::string colormap;  // "": matplotlib's colour cycle; a colormap name ("viridis") samples it
                         // across the series, for lines ordered by a parameter
  int width_px = 1200, height_px = 800;  // at 100 dpi
};

// Renders `spec` to `png`. Throws sdk::RuntimeError when python3 or matplotlib is missing
// ("PNG plots need python3-matplotlib: apt-get install python3-matplotlib") or the script fails
// (its error output is quoted), and sdk::InputError for a malformed spec (x and y lengths
// differ, or point_labels is neither empty nor one per point). The interpreter is /usr/bin/python3, run isolated (-I) so that a PYTHONPATH or a
// user site cannot swap matplotlib; $EJECTA_PLOT_PYTHON names another one (a path, or a
// name looked up on $PATH).
void write_line_plot(const std::filesystem::path& png, const PlotSpec& spec);

// The symlog linear threshold write_line_plot picks when none is given: the smallest nonzero
// |v| of the data, but at least 1e-6 of the largest (so about six decades at most are drawn
// log), rounded down to a power of ten; 1 when every value is 0 or not finite. An axis side
// without data is clipped at 0 (symlog would mirror it).
double auto_linthresh(const std::vector<LineSeries>& series, bool for_y);

}  // namespace ejecta::core
