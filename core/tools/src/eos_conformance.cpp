// The EOS conformance tester (see eos_conformance.hpp for the data file and the checks).
#include "ejecta/tools/eos_conformance.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>

#include "ejecta/core/problems.hpp"
#include "ejecta/core/scenario.hpp"
#include "ejecta/core/suggest.hpp"
#include "ejecta/sdk/eos.hpp"
#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/units.hpp"

namespace ejecta::core {

namespace fs = std::filesystem;

namespace {

struct Ctx {
  std::string file;
  ProblemList problems;
  sdk::UnitTable units;

  void error(const YAML::Node& n, std::string msg) {
    // A key that is absent gives an invalid node, which has no place in the file.
    const YAML::Mark m = n.IsDefined() ? n.Mark() : YAML::Mark::null_mark();
    problems.add({file, m.line < 0 ? 0 : m.line + 1, m.line < 0 ? 0 : m.column + 1, {}}, std::move(msg));
  }
};

// Bare SI numbers as in scenarios, and NaN too: a reference state may check the NaN error.
std::optional<double> plain_number(const std::string& s) {
  if (s == ".nan" || s == ".NaN" || s == "nan") return std::numeric_limits<double>::quiet_NaN();
  return parse_plain_number(s);
}


// A number (SI) or a quantity with units of dimension `d`.
std::optional<double> real_value(Ctx& c, const YAML::Node& n, const std::string& path, const sdk::Dimension& d) {
  if (!n.IsDefined() || !n.IsScalar()) {
    c.error(n, path + ": expected " + describe_dimension(d) + (n.IsDefined() ? ", got a collection" : ""));
    return std::nullopt;
  }
  const std::string text = n.Scalar();
  if (auto v = plain_number(text)) return v;
  try {
    const sdk::Quantity q = sdk::parse_quantity(text, &c.units);
    if (q.dimension != d) {
      c.error(n, path + ": expected " + describe_dimension(d) + ", got '" + text + "' (" + describe_dimension(q.dimension) + ")");
      return std::nullopt;
    }
    return q.value;
  } catch (const sdk::InputError& e) {
    c.error(n, path + ": " + e.what());
    return std::nullopt;
  }
}

void check_keys(Ctx& c, const YAML::Node& map, const std::string& where, const std::vector<std::string>& allowed) {
  if (!map.IsDefined() || !map.IsMap()) return;
  for (auto it = map.begin(); it != map.end(); ++it) {
    const std::string key = it->first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string msg = "unknown key '" + key + "' in " + where;
    if (auto m = closest_match(key, allowed); !m.empty()) msg += "; did you mean '" + m + "'?";
    msg += " (allowed: " + join(allowed) + ")";
    c.error(it->first, msg);
  }
}

struct ReferenceState {
  double rho = 0, u = 0;
  std::optional<double> pressure, sound_speed;
  std::optional<std::string> regime;
  double rel_tol = 1e-10, abs_tol = 0.0;
};

struct Grid {
  std::vector<double> rho, u;
};

std::optional<std::vector<double>> axis(Ctx& c, const YAML::Node& n, const std::string& path, const sdk::Dimension& d) {
  if (!n.IsDefined() || !n.IsSequence() || n.size() < 3 || n.size() > 4) {
    c.error(n, path + ": expected [lo, hi, n] or [lo, hi, n, log]");
    return std::nullopt;
  }
  auto lo = real_value(c, n[0], path + "[0]", d);
  auto hi = real_value(c, n[1], path + "[1]", d);
  double count = 0;  // stays 0 (refused below) unless n[2] is a number
  if (n[2].IsScalar())
    if (auto v = plain_number(n[2].Scalar())) count = *v;
  bool log = false;
  if (n.size() == 4) {
    const std::string s = n[3].IsScalar() ? n[3].Scalar() : "";
    if (s == "log") log = true;
    else if (s != "linear") c.error(n[3], path + "[3]: expected log or linear, got '" + s + "'");
  }
  if (!(count >= 2) || std::floor(count) != count || count > 1e6) {
    c.error(n[2], path + "[2]: expected a whole number of points, 2 to 1e6");
    return std::nullopt;
  }
  if (!lo || !hi) return std::nullopt;
  if (!(std::isfinite(*lo) && std::isfinite(*hi) && *lo < *hi)) {
    c.error(n, path + ": expected finite lo < hi, got " + sdk::format_number(*lo, 10) + " and " +
                   sdk::format_number(*hi, 10));
    return std::nullopt;
  }
  if (log && !(*lo > 0)) {
    c.error(n, path + ": a log axis needs lo > 0, got " + sdk::format_number(*lo, 10));
    return std::nullopt;
  }
  const auto m = static_cast<std::size_t>(count);
  std::vector<double> v(m);
  for (std::size_t i = 0; i < m; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(m - 1);
    v[i] = log ? *lo * std::pow(*hi / *lo, t) : *lo + (*hi - *lo) * t;
  }
  v.front() = *lo;
  v.back() = *hi;
  return v;
}

std::vector<Grid> grids(Ctx& c, const YAML::Node& n, const std::string& path) {
  std::vector<Grid> out;
  auto one = [&](const YAML::Node& g, const std::string& p) {
    if (!g.IsMap()) {
      c.error(g, p + ": expected a grid {rho: [lo, hi, n], u: [lo, hi, n]}");
      return;
    }
    check_keys(c, g, p, {"rho", "u"});
    auto r = axis(c, g["rho"], p + ".rho", sdk::dim::density);
    auto u = axis(c, g["u"], p + ".u", sdk::dim::specific_energy);
    if (r && u) out.push_back({*r, *u});
  };
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i) one(n[i], path + "[" + std::to_string(i) + "]");
  } else {
    one(n, path);
  }
  return out;
}

std::optional<bool> flag(const YAML::Node& n) {
  if (!n.IsScalar()) return std::nullopt;
  const std::string t = n.Scalar();
  if (t == "true" || t == "True") return true;
  if (t == "false" || t == "False") return false;
  return std::nullopt;
}

// ---- the checks ----------------------------------------------------------------------------

struct Evaluated {
  double p = 0, c = 0;
};

Evaluated at(const sdk::Eos& eos, double rho, double u) {
  Evaluated e;
  eos.evaluate_one(rho, u, e.p, e.c);
  return e;
}

std::string state_text(double rho, double u) {
  return "rho = " + sdk::format_number(rho, 10) + " kg/m^3, u = " + sdk::format_number(u, 10) + " J/kg";
}

ConformanceCheck check_reference_state(const sdk::Eos& eos, const ReferenceState& s, std::size_t i) {
  ConformanceCheck r{"reference_states[" + std::to_string(i) + "]", true, 0.0, state_text(s.rho, s.u)};
  Evaluated e;
  try {
    e = at(eos, s.rho, s.u);
  } catch (const std::exception& ex) {
    r.passed = false;
    r.detail += std::string(": evaluation failed: ") + ex.what();
    return r;
  }
  auto compare = [&](const char* what, const char* unit, double got, double want, double abs_tol) {
    const double err = std::abs(got - want);
    const double tol = std::max(s.rel_tol * std::abs(want), abs_tol);
    const double rel = want != 0.0 ? err / std::abs(want) : err;
    const bool ok = std::isfinite(got) && err <= tol;
    r.passed &= ok;
    r.worst = std::max(r.worst, std::isfinite(rel) ? rel : HUGE_VAL);
    char buf[256];
    std::snprintf(buf, sizeof buf, "; %s = %.12g %s (expected %.12g, %s error %.3g, tolerance %.3g)%s", what, got, unit,
                  want, want != 0.0 ? "relative" : "absolute", rel, want != 0.0 ? tol / std::abs(want) : tol,
                  ok ? "" : " <- wrong");
    r.detail += buf;
  };
  if (s.pressure) compare("P", "Pa", e.p, *s.pressure, s.abs_tol);
  if (s.sound_speed) compare("c_s", "m/s", e.c, *s.sound_speed, 0.0);
  if (!s.pressure && !s.sound_speed)
    r.detail += "; P = " + sdk::format_number(e.p, 10) + " Pa, c_s = " + sdk::format_number(e.c, 10) + " m/s";
  if (s.regime) {
    const std::string got = eos.regime(s.rho, s.u);
    const bool ok = got == *s.regime;
    r.passed &= ok;
    r.detail += "; regime '" + got + "'" + (ok ? "" : " (expected '" + *s.regime + "') <- wrong");
  }
  return r;
}

ConformanceCheck check_zero_pressure(const sdk::Eos& eos, std::optional<double> abs_tol) {
  const double rho0 = eos.reference_density();
  ConformanceCheck r{"zero_pressure_at_reference", false, 0.0, ""};
  try {
    const Evaluated e = at(eos, rho0, 0.0);
    const double tol = abs_tol ? *abs_tol : 1e-12 * rho0 * e.c * e.c;
    r.worst = std::abs(e.p);
    r.passed = std::isfinite(e.p) && std::abs(e.p) <= tol;
    r.detail = "P(rho0 = " + sdk::format_number(rho0, 10) + " kg/m^3, u = 0) = " + sdk::format_number(e.p, 10) +
               " Pa (tolerance " + sdk::format_number(tol, 10) + " Pa)";
  } catch (const std::exception& ex) {
    r.detail = std::string("evaluation failed: ") + ex.what();
  }
  return r;
}

// Whole grids go through evaluate() in one batch, as a hydro component would call it.
struct GridValues {
  std::vector<double> rho, u, p, c;  // row-major: index = j * n_rho + i (u_j, rho_i)
};

GridValues evaluate_grid(const sdk::Eos& eos, const Grid& g) {
  GridValues v;
  const std::size_t n = g.rho.size() * g.u.size();
  v.rho.reserve(n);
  v.u.reserve(n);
  for (double u : g.u)
    for (double rho : g.rho) {
      v.rho.push_back(rho);
      v.u.push_back(u);
    }
  v.p.assign(n, 0.0);
  v.c.assign(n, 0.0);
  eos.evaluate(v.rho, v.u, v.p, v.c);
  return v;
}

ConformanceCheck check_sound_speed(const sdk::Eos& eos, const std::vector<Grid>& gs) {
  ConformanceCheck r{"positive_sound_speed_squared", true, HUGE_VAL, ""};
  std::size_t count = 0, bad = 0;
  double worst_rho = 0, worst_u = 0;
  std::string first_bad;
  try {
    for (const auto& g : gs) {
      const GridValues v = evaluate_grid(eos, g);
      for (std::size_t k = 0; k < v.p.size(); ++k) {
        ++count;
        const double c2 = v.c[k] * v.c[k];
        const bool ok = std::isfinite(v.p[k]) && std::isfinite(v.c[k]) && c2 > 0.0;
        if (!ok && bad++ == 0)
          first_bad = "; first failure at " + state_text(v.rho[k], v.u[k]) + ": P = " + sdk::format_number(v.p[k], 10) +
                      " Pa, c_s = " + sdk::format_number(v.c[k], 10) + " m/s";
        if (!(c2 >= r.worst)) {
          r.worst = c2;
          worst_rho = v.rho[k];
          worst_u = v.u[k];
        }
      }
    }
  } catch (const std::exception& ex) {
    r.passed = false;
    r.detail = std::string("evaluation failed: ") + ex.what();
    return r;
  }
  r.passed = bad == 0 && count > 0;
  r.detail = std::to_string(count) + " states, " + std::to_string(bad) +
             " with c_s^2 <= 0 or non-finite output; smallest c_s^2 = " + sdk::format_number(r.worst, 10) +
             " m^2/s^2 at " + state_text(worst_rho, worst_u) + first_bad;
  return r;
}

ConformanceCheck check_continuity(const sdk::Eos& eos, const std::vector<Grid>& gs, double rel_tol) {
  ConformanceCheck r{"continuity_at_regime_switches", true, 0.0, ""};
  constexpr double eps = 1e-9;
  std::size_t switches = 0;
  std::string worst_where = "", first_bad;
  std::vector<std::string> kinds;

  // The ratio of a jump to what continuity allows there (<= 1 passes).
  auto ratio = [&](double m3, double m1, double p1, double p3) {
    const double jump = std::abs(p1 - m1);
    const double local = std::max(std::abs(p3 - p1), std::abs(m1 - m3));
    const double allowed = rel_tol * std::max(std::abs(m1), std::abs(p1)) + 4.0 * local;
    if (!std::isfinite(jump)) return HUGE_VAL;
    if (allowed == 0.0) return jump == 0.0 ? 0.0 : HUGE_VAL;
    return jump / allowed;
  };
  // A switch between x_lo (regime a) and x_hi (regime b) along rho (vary_rho) or along u.
  auto examine = [&](double lo, double hi, double fixed, bool vary_rho, const std::string& a) {
    auto regime_at = [&](double x) { return vary_rho ? eos.regime(x, fixed) : eos.regime(fixed, x); };
    for (int it = 0; it < 200 && (hi - lo) > 1e-15 * std::abs(hi); ++it) {
      const double mid = 0.5 * (lo + hi);
      if (regime_at(mid) == a) lo = mid;
      else hi = mid;
    }
    const double x = 0.5 * (lo + hi);
    auto eval = [&](double f) { return vary_rho ? at(eos, x * f, fixed) : at(eos, fixed, x * f); };
    const Evaluated m3 = eval(1 - 3 * eps), m1 = eval(1 - eps), p1 = eval(1 + eps), p3 = eval(1 + 3 * eps);
    const double rp = ratio(m3.p, m1.p, p1.p, p3.p), rc = ratio(m3.c, m1.c, p1.c, p3.c);
    const std::string b = regime_at(hi);
    const std::string kind = a + " | " + b + (vary_rho ? " (in rho)" : " (in u)");
    if (std::find(kinds.begin(), kinds.end(), kind) == kinds.end()) kinds.push_back(kind);
    ++switches;
    const std::string where = (vary_rho ? state_text(x, fixed) : state_text(fixed, x)) + " (" + a + " | " + b +
                              "): P " + sdk::format_number(m1.p, 10) + " | " + sdk::format_number(p1.p, 10) +
                              " Pa, c_s " + sdk::format_number(m1.c, 10) + " | " + sdk::format_number(p1.c, 10) +
                              " m/s";
    const double worst = std::max(rp, rc);
    if (worst > 1.0 && first_bad.empty()) first_bad = "; first jump at " + where;
    if (worst > r.worst || worst_where.empty()) {
      r.worst = std::max(r.worst, worst);
      worst_where = where;
    }
    if (worst > 1.0) r.passed = false;
  };
  try {
    for (const auto& g : gs) {
      for (double u : g.u) {
        std::string prev = eos.regime(g.rho[0], u);
        for (std::size_t i = 1; i < g.rho.size(); ++i) {
          const std::string cur = eos.regime(g.rho[i], u);
          if (cur != prev) examine(g.rho[i - 1], g.rho[i], u, true, prev);
          prev = cur;
        }
      }
      for (double rho : g.rho) {
        std::string prev = eos.regime(rho, g.u[0]);
        for (std::size_t j = 1; j < g.u.size(); ++j) {
          const std::string cur = eos.regime(rho, g.u[j]);
          if (cur != prev) examine(g.u[j - 1], g.u[j], rho, false, prev);
          prev = cur;
        }
      }
    }
  } catch (const std::exception& ex) {
    r.passed = false;
    r.detail = std::string("evaluation failed: ") + ex.what();
    return r;
  }
  if (switches == 0) {
    r.detail = "no regime switches on the grid (the EOS reports a single regime there)";
    return r;
  }
  r.detail = std::to_string(switches) + " switches (" + join(kinds, "; ") + "); worst jump " +
             sdk::format_number(r.worst, 10) + " of the allowed (rel_tol " + sdk::format_number(rel_tol, 10) +
             " + 4x the local change) at " + worst_where + first_bad;
  return r;
}

ConformanceCheck check_monotone(const sdk::Eos& eos, const std::vector<Grid>& gs) {
  const double rho0 = eos.reference_density();
  ConformanceCheck r{"monotone_in_density_compressed", true, HUGE_VAL, ""};
  std::size_t pairs = 0, bad = 0;
  std::string worst_where, first_bad;
  try {
    for (const auto& g : gs) {
      const GridValues v = evaluate_grid(eos, g);
      const std::size_t nr = g.rho.size();
      for (std::size_t j = 0; j < g.u.size(); ++j)
        for (std::size_t i = 0; i + 1 < nr; ++i) {
          const std::size_t k = j * nr + i;
          if (v.rho[k] < rho0) continue;
          ++pairs;
          const double dp = v.p[k + 1] - v.p[k];
          const double slope = dp / (v.rho[k + 1] - v.rho[k]);
          const double tol = 1e-12 * std::max(std::abs(v.p[k]), std::abs(v.p[k + 1]));
          const bool ok = std::isfinite(dp) && dp >= -tol;
          if (!ok && bad++ == 0)
            first_bad = "; first decrease at u = " + sdk::format_number(v.u[k], 10) + " J/kg, rho " +
                        sdk::format_number(v.rho[k], 10) + " -> " + sdk::format_number(v.rho[k + 1], 10) +
                        " kg/m^3: P " + sdk::format_number(v.p[k], 10) + " -> " + sdk::format_number(v.p[k + 1], 10) +
                        " Pa";
          if (!(slope >= r.worst)) {
            r.worst = slope;
            worst_where = state_text(v.rho[k], v.u[k]);
          }
        }
    }
  } catch (const std::exception& ex) {
    r.passed = false;
    r.detail = std::string("evaluation failed: ") + ex.what();
    return r;
  }
  r.passed = bad == 0;
  if (pairs == 0) {
    r.passed = false;
    r.detail = "no grid states with rho >= rho0 = " + sdk::format_number(rho0, 10) + " kg/m^3: extend the grid";
    return r;
  }
  r.detail = std::to_string(pairs) + " neighbouring pairs with rho >= rho0 = " + sdk::format_number(rho0, 10) +
             " kg/m^3, " + std::to_string(bad) + " decreasing; smallest dP/drho = " + sdk::format_number(r.worst, 10) +
             " m^2/s^2 at " + worst_where + first_bad;
  return r;
}

}  // namespace

ConformanceReport run_eos_conformance(const fs::path& data_file, PluginLoader& loader) {
  std::ifstream in(data_file, std::ios::binary);
  if (!in) throw sdk::InputError(data_file.string() + ": cannot read the EOS conformance data file");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

  Ctx c;
  c.file = data_file.string();
  c.problems.add_source(c.file, text);
  YAML::Node loaded;
  try {
    loaded = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    c.problems.add({c.file, e.mark.line + 1, e.mark.column + 1, {}}, "invalid YAML: " + e.msg);
    throw ScenarioError(c.problems);
  }
  const YAML::Node& root = loaded;  // const: looking a key up never inserts it
  if (!root.IsMap()) {
    c.problems.add({c.file, 1, 1, {}}, "expected a map with keys eos, parameters, reference_states, checks");
    throw ScenarioError(c.problems);
  }
  check_keys(c, root, "the EOS conformance file",
             {"eos", "plugin_paths", "parameters", "units", "reference_states", "grid", "checks"});

  // plugin_paths: extra plugin folders, relative to the data file, searched first (as in a
  // scenario), so an out-of-tree EOS's data file finds the EOS's build folder by itself.
  if (const YAML::Node dirs = root["plugin_paths"]; dirs.IsDefined()) {
    if (!dirs.IsSequence()) c.error(dirs, "plugin_paths: expected a list of folders, such as [build]");
    else
      for (std::size_t i = dirs.size(); i-- > 0;) {
        if (!dirs[i].IsScalar()) {
          c.error(dirs[i], "plugin_paths[" + std::to_string(i) + "]: expected a folder name");
          continue;
        }
        const fs::path dir(dirs[i].Scalar());
        loader.add_search_path(dir.is_absolute() ? dir : data_file.parent_path() / dir, /*front=*/true);
      }
  }

  // Extra units first (parameters may use them), then the EOS.
  if (const YAML::Node units = root["units"]; units.IsDefined()) {
    if (!units.IsMap()) c.error(units, "units: expected a map of unit names to quantities");
    else
      for (auto it = units.begin(); it != units.end(); ++it) {
        const std::string name = it->first.as<std::string>();
        try {
          if (!it->second.IsScalar()) throw sdk::InputError("expected a quantity such as '3.04e6 J/kg'");
          c.units[name] = sdk::parse_quantity(it->second.Scalar(), &c.units);
        } catch (const sdk::InputError& e) {
          c.error(it->second, "units." + name + ": " + e.what());
        }
      }
  }

  ConformanceReport report;
  report.data_file = data_file;
  std::shared_ptr<sdk::Eos> eos;
  const YAML::Node eos_node = root["eos"];
  if (!eos_node.IsDefined() || !eos_node.IsScalar()) {
    c.problems.add({c.file, 1, 1, {}}, "missing required key 'eos' (the EOS component's name: `ejecta plugins` lists them)");
  } else {
    report.eos = eos_node.Scalar();
    const RegistryEntry* entry = nullptr;
    try {
      if (loader.ensure("eos", report.eos)) entry = loader.registry().find("eos", report.eos);
      else
        c.error(eos_node, "eos: " + unknown_name("eos", report.eos, loader.known_names("eos"),
                                                 "no eos components found on the plugin path"));
    } catch (const sdk::InputError& e) {
      c.error(eos_node, std::string("eos: ") + e.what());
    }
    if (entry) {
      // The parameters go through the scenario loader's own validation (units, ranges,
      // did-you-mean, defaults), so they read as they would in a scenario; its problems are
      // re-located at the `parameters` block of this file.
      const YAML::Node params_node = root["parameters"];
      const YAML::Node& at_node = params_node.IsDefined() ? params_node : eos_node;
      std::optional<sdk::Parameters> params;
      try {
        std::string params_text = "{}";
        if (params_node.IsDefined() && !params_node.IsNull()) {
          YAML::Emitter emitter;
          emitter << YAML::Flow << params_node;
          params_text = emitter.c_str();
        }
        params = resolve_parameters(entry->info.schema, params_text, c.file + " (parameters)", "parameters", &c.units);
      } catch (const ScenarioError& e) {
        for (const auto& p : e.problems()) c.error(at_node, p.message);
      }
      if (params) {
        try {
          eos = loader.registry().create<sdk::Eos>(report.eos, *params);
        } catch (const sdk::InputError& e) {
          c.error(at_node, std::string("parameters: ") + e.what());
        }
      }
    }
  }
  if (!c.problems.empty()) throw ScenarioError(c.problems);

  // rho0 is a unit from here on ("1e-6 rho0").
  if (!c.units.count("rho0")) c.units["rho0"] = {eos->reference_density(), sdk::dim::density};

  std::vector<ReferenceState> states;
  if (const YAML::Node rs = root["reference_states"]; rs.IsDefined() && !rs.IsNull()) {
    if (!rs.IsSequence()) c.error(rs, "reference_states: expected a list of {rho, u, pressure, ...}");
    else
      for (std::size_t i = 0; i < rs.size(); ++i) {
        const YAML::Node s = rs[i];
        const std::string p = "reference_states[" + std::to_string(i) + "]";
        if (!s.IsMap()) {
          c.error(s, p + ": expected a map {rho, u, pressure, sound_speed, rel_tol, abs_tol, regime}");
          continue;
        }
        check_keys(c, s, p, {"rho", "u", "pressure", "sound_speed", "rel_tol", "abs_tol", "regime"});
        ReferenceState st;
        if (!s["rho"].IsDefined()) c.error(s, p + ": missing required key 'rho'");
        else if (auto v = real_value(c, s["rho"], p + ".rho", sdk::dim::density)) st.rho = *v;
        if (!s["u"].IsDefined()) c.error(s, p + ": missing required key 'u'");
        else if (auto v = real_value(c, s["u"], p + ".u", sdk::dim::specific_energy)) st.u = *v;
        if (s["pressure"].IsDefined()) st.pressure = real_value(c, s["pressure"], p + ".pressure", sdk::dim::pressure);
        if (s["sound_speed"].IsDefined())
          st.sound_speed = real_value(c, s["sound_speed"], p + ".sound_speed", sdk::dim::speed);
        if (s["rel_tol"].IsDefined())
          if (auto v = real_value(c, s["rel_tol"], p + ".rel_tol", sdk::dim::none)) st.rel_tol = *v;
        if (s["abs_tol"].IsDefined())
          if (auto v = real_value(c, s["abs_tol"], p + ".abs_tol", sdk::dim::pressure)) st.abs_tol = *v;
        if (s["regime"].IsDefined()) st.regime = s["regime"].IsScalar() ? s["regime"].Scalar() : std::string();
        states.push_back(st);
      }
  }

  std::vector<Grid> top_grid;
  if (root["grid"].IsDefined()) top_grid = grids(c, root["grid"], "grid");

  const YAML::Node checks = root["checks"];
  if (checks.IsDefined() && !checks.IsNull() && !checks.IsMap()) c.error(checks, "checks: expected a map");
  const std::vector<std::string> check_names{"zero_pressure_at_reference", "positive_sound_speed_squared",
                                             "continuity_at_regime_switches", "monotone_in_density_compressed"};
  check_keys(c, checks, "checks", check_names);
  bool want_zero = false, want_c2 = false, want_cont = false, want_mono = false;
  std::optional<double> zero_tol;
  double cont_tol = 1e-6;
  std::vector<Grid> c2_grid;
  if (checks.IsDefined() && checks.IsMap()) {
    if (const YAML::Node n = checks["zero_pressure_at_reference"]; n.IsDefined()) {
      if (n.IsMap()) {
        check_keys(c, n, "checks.zero_pressure_at_reference", {"abs_tol"});
        want_zero = true;
        if (n["abs_tol"].IsDefined()) zero_tol = real_value(c, n["abs_tol"], "checks.zero_pressure_at_reference.abs_tol", sdk::dim::pressure);
      } else if (auto f = flag(n)) {
        want_zero = *f;
      } else {
        c.error(n, "checks.zero_pressure_at_reference: expected true, false or {abs_tol: PRESSURE}");
      }
    }
    if (const YAML::Node n = checks["positive_sound_speed_squared"]; n.IsDefined()) {
      if (auto f = flag(n)) {
        want_c2 = *f;
      } else {
        want_c2 = true;
        c2_grid = grids(c, n, "checks.positive_sound_speed_squared");
      }
    }
    if (const YAML::Node n = checks["continuity_at_regime_switches"]; n.IsDefined()) {
      if (n.IsMap()) {
        check_keys(c, n, "checks.continuity_at_regime_switches", {"rel_tol"});
        want_cont = true;
        if (n["rel_tol"].IsDefined())
          if (auto v = real_value(c, n["rel_tol"], "checks.continuity_at_regime_switches.rel_tol", sdk::dim::none)) cont_tol = *v;
      } else if (auto f = flag(n)) {
        want_cont = *f;
      } else {
        c.error(n, "checks.continuity_at_regime_switches: expected true, false or {rel_tol: X}");
      }
    }
    if (const YAML::Node n = checks["monotone_in_density_compressed"]; n.IsDefined()) {
      if (auto f = flag(n)) want_mono = *f;
      else c.error(n, "checks.monotone_in_density_compressed: expected true or false");
    }
  }
  const std::vector<Grid>& shared_grid = !top_grid.empty() ? top_grid : c2_grid;
  if (want_c2 && c2_grid.empty() && top_grid.empty() && c.problems.empty())
    c.error(checks["positive_sound_speed_squared"], "checks.positive_sound_speed_squared: needs a grid (here or as `grid`)");
  if ((want_cont || want_mono) && shared_grid.empty() && c.problems.empty())
    c.error(checks, "checks: continuity_at_regime_switches and monotone_in_density_compressed need a `grid` "
                    "(or the grid of positive_sound_speed_squared)");
  if (states.empty() && !want_zero && !want_c2 && !want_cont && !want_mono && c.problems.empty())
    c.problems.add({c.file, 1, 1, {}}, "nothing to check: give reference_states or checks");
  if (!c.problems.empty()) throw ScenarioError(c.problems);

  for (std::size_t i = 0; i < states.size(); ++i) report.checks.push_back(check_reference_state(*eos, states[i], i));
  if (want_zero) report.checks.push_back(check_zero_pressure(*eos, zero_tol));
  if (want_c2) report.checks.push_back(check_sound_speed(*eos, c2_grid.empty() ? top_grid : c2_grid));
  if (want_cont) report.checks.push_back(check_continuity(*eos, shared_grid, cont_tol));
  if (want_mono) report.checks.push_back(check_monotone(*eos, shared_grid));

  for (const auto& ch : report.checks) {
    report.ok &= ch.passed;
    report.lines.push_back(std::string(ch.passed ? "PASS " : "FAIL ") + ch.name + ": " + ch.detail);
  }
  return report;
}

}  // namespace ejecta::core
