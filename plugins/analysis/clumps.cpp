#include "clumps.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/octree.hpp"

namespace ejecta::plugins::analysis {

namespace {

const sdk::Field<std::int64_t> clump_field{"clump", sdk::dim::none, "ClumpIDs",
                                           "Rank of the particle's friends-of-friends clump by mass (0: the largest; -1: "
                                           "below min_members) (analysis clumps)"};

// Union-find with path halving; the root is the smallest index of the set.
struct DisjointSets {
  std::vector<std::uint32_t> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void join(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a < b) parent[b] = a;
    else if (b < a) parent[a] = b;
  }
};

}  // namespace

std::vector<std::uint32_t> friends_of_friends(const sdk::ConstVec3Span& x, double b, const sdk::Octree* shared) {
  const std::size_t n = x.size();
  DisjointSets sets(n);
  if (n == 0) return {};
  sdk::Octree own;
  if (!shared || shared->size() != n) own.build(x, 16);
  const sdk::Octree& tree = shared && shared->size() == n ? *shared : own;
  const auto order = tree.order();
  const double b2 = b * b;
  const double* tx = tree.x();
  const double* ty = tree.y();
  const double* tz = tree.z();
  // For each particle (in tree order, so consecutive walks touch the same nodes), every node
  // whose box is within b; pairs are linked once, from the lower tree place.
  for (std::size_t p = 0; p < n; ++p) {
    const double xi = tx[p], yi = ty[p], zi = tz[p];
    std::size_t a = 0;
    while (a < tree.nodes()) {
      const std::size_t first = tree.first(a), end = first + tree.count(a);
      const double* lo = tree.box_lo(a);
      const double* hi = tree.box_hi(a);
      const double dx = std::max({lo[0] - xi, 0.0, xi - hi[0]});
      const double dy = std::max({lo[1] - yi, 0.0, yi - hi[1]});
      const double dz = std::max({lo[2] - zi, 0.0, zi - hi[2]});
      if (end <= p + 1 || dx * dx + dy * dy + dz * dz > b2) {
        a = tree.next(a);  // nothing after p (linked from there) or out of reach
      } else if (tree.is_leaf(a)) {
        for (std::size_t q = std::max(first, p + 1); q < end; ++q) {
          const double ex = tx[q] - xi, ey = ty[q] - yi, ez = tz[q] - zi;
          if (ex * ex + ey * ey + ez * ez <= b2) sets.join(order[p], order[q]);
        }
        a = tree.next(a);
      } else {
        ++a;
      }
    }
  }
  std::vector<std::uint32_t> group(n);
  for (std::size_t i = 0; i < n; ++i) group[i] = sets.find(static_cast<std::uint32_t>(i));
  return group;
}

const sdk::Declarations<ClumpsOptions>& Clumps::declarations() {
  static const sdk::Declarations<ClumpsOptions> d = [] {
    using O = ClumpsOptions;
    sdk::Declarations<O> d;
    d.real("linking_length", &O::linking_length, sdk::dim::length,
           "Friends-of-friends linking length b; unset: linking_factor x spacing")
        .no_default()
        .positive();
    d.real("linking_factor", &O::linking_factor, sdk::dim::none,
           "b in units of the scene's initial node spacing, when linking_length is unset")
        .positive();
    d.integer("min_members", &O::min_members, "Smallest clump counted and listed (smaller ones are debris: clump field -1)")
        .min(1);
    return d;
  }();
  return d;
}

Clumps::Clumps(const sdk::Parameters& p) : options_(declarations().read(p)) {}

void Clumps::declare_fields(sdk::ParticleStore& store) { store.declare(clump_field); }

std::vector<std::string> Clumps::value_names() const {
  return {"clumps", "linking_length", "largest_mass", "largest_fraction", "largest_members", "second_mass", "second_fraction"};
}

sdk::AnalysisResult Clumps::analyse(sdk::ParticleStore& store, const sdk::AnalysisContext& context) {
  const double b = options_.linking_length > 0 ? options_.linking_length : options_.linking_factor * context.scene.spacing;
  if (!(b > 0))
    throw sdk::InputError("analysis.clumps: the scene gives no node spacing for linking_factor (spacing = " +
                          sdk::format_number(context.scene.spacing) + " m): set analysis.clumps.linking_length");
  const PassFields& f = fields_.get(store);  // resolved once per store layout
  const auto x = f.x;
  const auto v = f.v;
  const auto m = f.m;
  const std::vector<std::uint32_t> group = friends_of_friends(x, b, context.step.tree);
  const std::size_t n = group.size();

  struct Clump {
    std::uint32_t root = 0;
    std::size_t members = 0;
    double mass = 0;
    Eigen::Vector3d mx{0, 0, 0}, mv{0, 0, 0};
  };
  std::vector<std::int64_t> slot(n, -1);  // root -> index into clumps
  std::vector<Clump> clumps;
  for (std::size_t i = 0; i < n; ++i) {
    auto& k = slot[group[i]];
    if (k < 0) {
      k = static_cast<std::int64_t>(clumps.size());
      clumps.push_back({group[i]});
    }
    Clump& c = clumps[static_cast<std::size_t>(k)];
    ++c.members;
    c.mass += m[i];
    c.mx += m[i] * x[i];
    c.mv += m[i] * v[i];
  }
  double total = 0;
  for (const auto& c : clumps) total += c.mass;
  // Largest first; ties by the smallest member index, so the ranking is deterministic.
  std::vector<std::size_t> rank(clumps.size());
  std::iota(rank.begin(), rank.end(), std::size_t{0});
  std::sort(rank.begin(), rank.end(), [&](std::size_t a, std::size_t c) {
    return clumps[a].mass != clumps[c].mass ? clumps[a].mass > clumps[c].mass : clumps[a].root < clumps[c].root;
  });
  std::vector<std::int64_t> rank_of(clumps.size(), -1);
  sdk::AnalysisTable table{"fragments",
                           {"rank", "members", "mass", "fraction", "cumulative_fraction", "x", "y", "z", "vx", "vy", "vz"},
                           {sdk::dim::none, sdk::dim::none, sdk::dim::mass, sdk::dim::none, sdk::dim::none, sdk::dim::length,
                            sdk::dim::length, sdk::dim::length, sdk::dim::speed, sdk::dim::speed, sdk::dim::speed},
                           {}};
  double cumulative = 0;
  std::int64_t listed = 0;
  for (std::size_t r = 0; r < rank.size(); ++r) {
    const Clump& c = clumps[rank[r]];
    if (static_cast<std::int64_t>(c.members) < options_.min_members) continue;
    rank_of[rank[r]] = listed;
    cumulative += c.mass;
    const Eigen::Vector3d centre = c.mx / c.mass, vel = c.mv / c.mass;
    table.rows.push_back({static_cast<double>(listed), static_cast<double>(c.members), c.mass, c.mass / total,
                          cumulative / total, centre.x(), centre.y(), centre.z(), vel.x(), vel.y(), vel.z()});
    ++listed;
  }
  const auto ids = rank_.get(store, clump_field).values;
  for (std::size_t i = 0; i < n; ++i) ids[i] = rank_of[static_cast<std::size_t>(slot[group[i]])];

  auto row = [&](std::size_t r, std::size_t col) { return r < table.rows.size() ? table.rows[r][col] : 0.0; };
  sdk::AnalysisResult res;
  res.values = {{"clumps", static_cast<double>(listed), sdk::dim::none},
                {"linking_length", b, sdk::dim::length},
                {"largest_mass", row(0, 2), sdk::dim::mass},
                {"largest_fraction", row(0, 3), sdk::dim::none},
                {"largest_members", row(0, 1), sdk::dim::none},
                {"second_mass", row(1, 2), sdk::dim::mass},
                {"second_fraction", row(1, 3), sdk::dim::none}};
  res.tables.push_back(std::move(table));
  return res;
}

}  // namespace ejecta::plugins::analysis
