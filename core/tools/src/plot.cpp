// Line plots through matplotlib: the spec goes into a JSON file, a fixed script reads it and
// draws with the Agg backend, and the PNG is renamed into place. Nothing the caller provides is
// ever put on a command line or into code, so labels need no quoting.
#include "ejecta/tools/plot.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string_view>

#include "ejecta/core/io/atomic_file.hpp"
#include "ejecta/tools/process.hpp"
#include "ejecta/sdk/error.hpp"

extern char** environ;

namespace ejecta::core {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

constexpr const char* kInstallHint = "PNG plots need python3-matplotlib: apt-get install python3-matplotlib";
constexpr int kNoMatplotlib = 3;  // the script's exit status when the import fails

// Reads spec.json (argv[1]), writes the PNG to argv[2]. Text is literal: '$' is escaped so
// that matplotlib never reads it as mathtext, and a leading '_' (matplotlib's "no legend
// entry") is kept visible.
constexpr const char* kScript = R"PY(
import json, math, sys
try:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
except ImportError as e:
    sys.stderr.write("cannot import matplotlib: %s\n" % e)
    sys.exit(3)

def lit(s):
    s = s.replace("$", r"\$")
    return "\u200b" + s if s.startswith("_") else s

def values(v):
    return [math.nan if a is None else a for a in v]

with open(sys.argv[1], encoding="utf-8") as f:
    spec = json.load(f)
fig, ax = plt.subplots(figsize=(spec["width_px"] / 100.0, spec["height_px"] / 100.0), dpi=100)
series = spec["series"]
cmap = plt.get_cmap(spec["colormap"]) if spec["colormap"] else None
n_auto = sum(1 for s in series if not s["color"])
i_auto = 0
for s in series:
    kw = {}
    if s["color"]:
        kw["color"] = s["color"]
    elif cmap is not None:
        kw["color"] = cmap(0.9 * i_auto / max(1, n_auto - 1))
        i_auto += 1
    if s["linestyle"]:
        kw["linestyle"] = s["linestyle"]
    if s["markers"]:
        kw["marker"] = s["marker"] or "o"
        kw["markersize"] = s["marker_size"] or 3
    lines = ax.plot(values(s["x"]), values(s["y"]), label=lit(s["label"]) if s["label"] else "_nolegend_", **kw)
    for k, text in enumerate(s["point_labels"]):
        x, y = values(s["x"])[k], values(s["y"])[k]
        if text and math.isfinite(x) and math.isfinite(y):
            ax.annotate(lit(text), (x, y), xytext=(6, 3 if k % 2 == 0 else -9), textcoords="offset points",
                        fontsize="small", color=lines[0].get_color())

def set_scale(setter, kind, linthresh):
    if kind == "log":
        setter("log")
    elif kind == "symlog":
        setter("symlog", linthresh=linthresh)

set_scale(ax.set_xscale, spec["xscale"], spec["x_linthresh"])
set_scale(ax.set_yscale, spec["yscale"], spec["y_linthresh"])

# symlog autoscaling mirrors the axis around 0; clip it at 0 on a side without data.
def clip_at_zero(key, set_lim):
    v = [a for s in series for a in s[key] if a is not None and math.isfinite(a)]
    if v and min(v) >= 0:
        set_lim(bottom=0) if key == "y" else set_lim(left=0)
    elif v and max(v) <= 0:
        set_lim(top=0) if key == "y" else set_lim(right=0)

if spec["xscale"] == "symlog":
    clip_at_zero("x", ax.set_xlim)
if spec["yscale"] == "symlog":
    clip_at_zero("y", ax.set_ylim)
ax.set_title(lit(spec["title"]))
ax.set_xlabel(lit(spec["xlabel"]))
ax.set_ylabel(lit(spec["ylabel"]))
ax.grid(True, which="major", alpha=0.35)
if any(s["label"] for s in series):
    ax.legend(fontsize="small")
fig.tight_layout()
fig.savefig(sys.argv[2], format="png")
)PY";

const char* scale_name(AxisScale s) {
  switch (s) {
    case AxisScale::log: return "log";
    case AxisScale::symlog: return "symlog";
    default: return "linear";
  }
}

// A private scratch folder under the system's temporary directory, removed on scope exit.
struct ScratchDir {
  fs::path path;
  ScratchDir() {
    std::string tmpl = (fs::temp_directory_path() / "ejecta-plot-XXXXXX").string();
    if (!::mkdtemp(tmpl.data()))
      throw sdk::RuntimeError("cannot make a temporary folder for a plot: " + std::string(std::strerror(errno)));
    path = tmpl;
  }
  ~ScratchDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
};

void write_file(const fs::path& p, std::string_view text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
  out.close();
  if (!out) throw sdk::RuntimeError("cannot write '" + p.string() + "'");
}

std::string read_tail(const fs::path& p, std::size_t max_chars = 2000) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string s = ss.str();
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s.size() > max_chars ? "..." + s.substr(s.size() - max_chars) : s;
}

// Runs argv with stdout and stderr into `log`, the environment plus `env_set` (which replace
// variables of the same name). Returns the exit status, or -errno when it could not start.
int run_program(const std::vector<std::string>& argv, const std::vector<std::string>& env_set, const fs::path& log) {
  std::vector<std::string> env;
  for (char** e = environ; e && *e; ++e) {
    const std::string_view var(*e);
    const bool replaced = std::any_of(env_set.begin(), env_set.end(), [&](const std::string& s) {
      return var.substr(0, var.find('=') + 1) == std::string_view(s).substr(0, s.find('=') + 1);
    });
    if (!replaced) env.emplace_back(var);
  }
  env.insert(env.end(), env_set.begin(), env_set.end());
  std::vector<char*> env_c;
  for (const auto& e : env) env_c.push_back(const_cast<char*>(e.c_str()));  // posix_spawn's signature
  env_c.push_back(nullptr);
  const pid_t pid = core::spawn_logged(argv.at(0), argv, log, env_c.data(), true);
  if (pid < 0) return pid;
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return -errno;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace

double auto_linthresh(const std::vector<LineSeries>& series, bool for_y) {
  double largest = 0.0, smallest = HUGE_VAL;
  for (const auto& s : series)
    for (double v : for_y ? s.y : s.x) {
      const double a = std::abs(v);
      if (!std::isfinite(a) || a == 0.0) continue;
      largest = std::max(largest, a);
      smallest = std::min(smallest, a);
    }
  if (largest == 0.0) return 1.0;
  return std::pow(10.0, std::floor(std::log10(std::max(smallest, 1e-6 * largest))));
}

void write_line_plot(const fs::path& png, const PlotSpec& spec) {
  json series = json::array();
  for (const auto& s : spec.series) {
    if (s.x.size() != s.y.size())
      throw sdk::InputError("plot '" + spec.title + "': series '" + s.label + "' has " + std::to_string(s.x.size()) +
                            " x values and " + std::to_string(s.y.size()) + " y values");
    if (!s.point_labels.empty() && s.point_labels.size() != s.x.size())
      throw sdk::InputError("plot '" + spec.title + "': series '" + s.label + "' has " + std::to_string(s.x.size()) +
                            " points and " + std::to_string(s.point_labels.size()) + " point labels");
    series.push_back({{"label", s.label}, {"x", s.x}, {"y", s.y}, {"markers", s.markers},
                      {"linestyle", s.linestyle}, {"color", s.color}, {"marker", s.marker},
                      {"marker_size", s.marker_size}, {"point_labels", s.point_labels}});  // NaN -> null
  }
  auto linthresh = [&](double given, bool for_y) { return given > 0 ? given : auto_linthresh(spec.series, for_y); };
  const json doc{{"title", spec.title},
                 {"xlabel", spec.xlabel},
                 {"ylabel", spec.ylabel},
                 {"xscale", scale_name(spec.xscale)},
                 {"yscale", scale_name(spec.yscale)},
                 {"x_linthresh", linthresh(spec.x_linthresh, false)},
                 {"y_linthresh", linthresh(spec.y_linthresh, true)},
                 {"colormap", spec.colormap},
                 {"width_px", std::max(100, spec.width_px)},
                 {"height_px", std::max(100, spec.height_px)},
                 {"series", series}};

  ScratchDir scratch;
  const fs::path spec_file = scratch.path / "spec.json", script = scratch.path / "plot.py",
                 log = scratch.path / "python.log";
  // Invalid UTF-8 in a label becomes U+FFFD rather than an exception.
  write_file(spec_file, doc.dump(-1, ' ', false, json::error_handler_t::replace));
  write_file(script, kScript);
  fs::create_directories(scratch.path / "mplconfig");

  const char* override_python = std::getenv("EJECTA_PLOT_PYTHON");
  const std::string python = override_python && *override_python ? override_python : "/usr/bin/python3";
  io::write_atomic(png, [&](const fs::path& tmp) {
    const int rc = run_program({python, "-I", script.string(), spec_file.string(), tmp.string()},
                               {"MPLBACKEND=Agg", "MPLCONFIGDIR=" + (scratch.path / "mplconfig").string()}, log);
    if (rc == 0) return;
    std::error_code ec;
    fs::remove(tmp, ec);
    if (rc < 0)
      throw sdk::RuntimeError(std::string(kInstallHint) + " (cannot run " + python + ": " + std::strerror(-rc) + ")");
    if (rc == kNoMatplotlib || rc == 127)
      throw sdk::RuntimeError(std::string(kInstallHint) + " (" + python + ": " + read_tail(log, 400) + ")");
    throw sdk::RuntimeError("cannot draw '" + png.string() + "': " + python + " exited with status " +
                            std::to_string(rc) + ":\n" + read_tail(log));
  });
}

}  // namespace ejecta::core
