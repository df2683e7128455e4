#include "octree_gravity.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/gravity_sums.hpp"
#include "ejecta/sdk/gravity_sums_avx512.hpp"

namespace ejecta::plugins::gravity_octree {
namespace {

constexpr const char* kLabel = "gravity.octree";
namespace gravity = sdk::gravity;

// One thread's interaction lists for the group it is walking, kept between groups and steps
// so that the walk allocates nothing once the lists have grown.
struct Lists {
  std::vector<double> px, py, pz, pm, peps, prs2;  // particles of opened leaves
  std::vector<std::uint32_t> pid;
  std::vector<std::uint32_t> accepted;                         // node indices
  std::vector<std::pair<std::uint32_t, std::uint32_t>> ranges;  // (first, count) of opened leaves
  std::vector<double> nx, ny, nz, nm, qxx, qyy, qzz, qxy, qxz, qyz;  // accepted nodes
  void clear() {
    for (auto* v : {&px, &py, &pz, &pm, &peps, &prs2, &nx, &ny, &nz, &nm, &qxx, &qyy, &qzz, &qxy, &qxz, &qyz})
      v->clear();
    pid.clear();
  }
};

// One group's targets and lists, as evaluate_group reads them.
struct GroupWork {
  const sdk::KernelTable* kernel;
  gravity::Sources src;
  gravity::Multipoles nodes;
  bool quadrupole, uniform;
  const double *x, *y, *z, *eps, *rs2;  // tree order
  std::uint32_t first, count;
  const std::uint32_t* targets;  // null: first .. first + count
};

inline gravity::Target target_of(const GroupWork& w, std::uint32_t k) {
  const std::uint32_t p = w.targets ? w.targets[k] : w.first + k;  // tree order
  gravity::Target t;
  t.x = w.x[p];
  t.y = w.y[p];
  t.z = w.z[p];
  t.eps = w.eps[p];
  t.rs2 = w.rs2[p];
  t.self = p;
  return t;
}

// Sums for every target of one group against its lists, through the loops of namespace NS
// (gravity:: or gravity::avx512::, which have the same functions). A macro, not a template: the
// AVX-512 loops may only be inlined into a function compiled for AVX-512.
#define EJECTA_SOFTENED(NS, P)                                                     \
  if (w.uniform) NS::accumulate_softened<P, true>(*w.kernel, w.src, 0, w.src.n, t, s); \
  else NS::accumulate_softened<P, false>(*w.kernel, w.src, 0, w.src.n, t, s)
#define EJECTA_EVALUATE_GROUP(NS)                                                                   \
  for (std::uint32_t k = 0; k < w.count; ++k) {                                                     \
    const gravity::Target t = target_of(w, k);                                                      \
    gravity::Sums s;                                                                                \
    switch (w.kernel->width()) {                                                                    \
      case 4: EJECTA_SOFTENED(NS, 4); break;    \
      case 6: EJECTA_SOFTENED(NS, 6); break;    \
      case 9: EJECTA_SOFTENED(NS, 9); break;    \
      default: EJECTA_SOFTENED(NS, 12); break;  \
    }                                                                                               \
    if (w.quadrupole) NS::accumulate_multipoles<true>(w.nodes, t, s);                               \
    else NS::accumulate_multipoles<false>(w.nodes, t, s);                                           \
    out[k] = s;                                                                                     \
  }

// Compiled for three x86-64 levels (EJECTA_SIMD_CLONES) like gravity.direct's pair loop.
EJECTA_SIMD_CLONES __attribute__((noinline)) void evaluate_group(const GroupWork& w, gravity::Sums* out) {
  EJECTA_EVALUATE_GROUP(gravity)
}

#ifdef EJECTA_HAVE_AVX512_SUMS
// The same on AVX-512 CPUs, with 1/r from the hardware estimate (gravity_sums_avx512.hpp).
EJECTA_AVX512 __attribute__((noinline)) void evaluate_group_avx512(const GroupWork& w, gravity::Sums* out) {
  EJECTA_EVALUATE_GROUP(gravity::avx512)
}
#endif
#undef EJECTA_EVALUATE_GROUP
#undef EJECTA_SOFTENED

// Whether this build and CPU can run evaluate_group_avx512.
bool avx512_sums() {
#ifdef EJECTA_HAVE_AVX512_SUMS
  return gravity::avx512::available();
#else
  return false;
#endif
}

void evaluate(const GroupWork& w, bool estimate, gravity::Sums* out) {
#ifdef EJECTA_HAVE_AVX512_SUMS
  if (estimate) return evaluate_group_avx512(w, out);
#endif
  (void)estimate;
  evaluate_group(w, out);
}

}  // namespace

const sdk::Declarations<OctreeOptions>& OctreeGravity::declarations() {
  static const sdk::Declarations<OctreeOptions> d = [] {
    using O = OctreeOptions;
    sdk::Declarations<O> d;
    d.include(&O::softening, sdk::softening_declarations());
    d.real("theta", &O::theta, sdk::dim::none,
           "Opening angle: a node of size l is used as a multipole when its centre of mass is farther "
           "than l / theta + delta from every point of the target group (smaller: more accurate, "
           "slower; 0.5 gives an rms force error of ~1e-4-1e-3, docs/benchmarks.md)")
        .positive()
        .max(1.5);
    d.choice("criterion", &O::criterion, {{"geometric", Criterion::geometric}, {"relative", Criterion::relative}},
             "Opening criterion: geometric (theta), or relative (GADGET: G M l^2 / d^4 <= alpha |a_old|, "
             "geometric on the first step)");
    d.real("alpha", &O::alpha, sdk::dim::none,
           "Relative criterion's tolerance on the force error per node, as a fraction of |a|")
        .positive()
        .finite();
    d.boolean("quadrupole", &O::quadrupole,
              "Quadrupole moments on the nodes (false: monopoles only, ~3x the error at equal theta)");
    d.integer("group_size", &O::group_size, "Largest number of targets sharing one tree walk").min(1).max(4096);
    d.choice("inverse_sqrt", &O::inverse_sqrt, {{"fast", InverseSqrt::fast}, {"exact", InverseSqrt::exact}},
             "1/r in the far-field sums: fast takes the AVX-512 estimate and one Newton step on CPUs "
             "that have AVX-512 (relative error < 6e-9 per pair, ~1e-9 rms, far below the tree's; "
             "~15-25 % faster, docs/benchmarks.md), exact computes 1 / sqrt(r^2) (forces equal the direct "
             "sum's to round-off where the tree opens every node)");
    d.only_with("alpha", "criterion", {"relative"});
    return d;
  }();
  return d;
}

OctreeGravity::OctreeGravity(const sdk::Parameters& p) : OctreeGravity(declarations().read(p)) {}

OctreeGravity::OctreeGravity(const OctreeOptions& options)
    : options_(options),
      softening_(options.softening, kLabel),
      estimate_(options.inverse_sqrt == InverseSqrt::fast && avx512_sums()) {}

namespace {
[[noreturn]] void refuse_plummer() {
  throw sdk::InputError(std::string(kLabel) +
                        ": Plummer softening has no compact support, so a tree node never stands "
                        "for exactly Newtonian pairs; set physics.gravity.softening_kernel to a "
                        "kernel (auto, cubic-spline, wendland-c2, ...; a cubic-spline eps of 1.4 "
                        "x a Plummer eps has the same central potential) or use solver: direct");
}
}  // namespace

void OctreeGravity::check_scene(const sdk::Parameters&, const sdk::SceneChoices& scene) {
  if (scene.softening_law == "plummer") refuse_plummer();
}

// The loader has run check_scene; bind() still refuses, for a solver made outside a scenario.
void OctreeGravity::bind(const sdk::GravityBindings& bindings) {
  if (!bindings.softening_kernel) refuse_plummer();
  kernel_ = bindings.softening_kernel;
}

void OctreeGravity::declare_fields(sdk::ParticleStore& store) { sdk::GravityFields::declare(store); }

void OctreeGravity::setup(sdk::ParticleStore& store, const sdk::SceneInfo& scene) {
  if (!kernel_) throw sdk::RuntimeError(std::string(kLabel) + ": setup() called before bind()");
  softening_.setup(kernel_, store, scene);
  set_up_ = true;
  fields_.get(store);
}

double OctreeGravity::softening_length() const { return set_up_ ? softening_.length() : 0.0; }

std::string OctreeGravity::approximations() const {
  std::string text = "Barnes-Hut tree, ";
  text += options_.quadrupole ? "quadrupole" : "monopole";
  if (options_.criterion == Criterion::geometric) text += ", theta = " + sdk::format_number(options_.theta);
  else text += ", relative criterion alpha = " + sdk::format_number(options_.alpha);
  if (estimate_) text += ", 1/r from the AVX-512 estimate and one Newton step (relative error < 6e-9)";
  return text + "; " + softening_.describe(kernel_);
}

void OctreeGravity::compute_moments() {
  const sdk::Octree& t = *tree_in_use_;
  const std::size_t nn = t.nodes();
  for (auto* v : {&mass_, &cx_, &cy_, &cz_, &qxx_, &qyy_, &qzz_, &qxy_, &qxz_, &qyz_, &eps_max_,
                  &b_max_})
    v->assign(nn, 0.0);
  const double* x = t.x();
  const double* y = t.y();
  const double* z = t.z();
  auto store = [&](std::size_t nd, double M, const double c[3], const double q[6], double em, double bm) {
    mass_[nd] = M;
    cx_[nd] = c[0];
    cy_[nd] = c[1];
    cz_[nd] = c[2];
    qxx_[nd] = q[0];
    qyy_[nd] = q[1];
    qzz_[nd] = q[2];
    qxy_[nd] = q[3];
    qxz_[nd] = q[4];
    qyz_[nd] = q[5];
    eps_max_[nd] = em;
    b_max_[nd] = bm;
  };

  // Leaves from their particles: mass, centre of mass, then the quadrupole about it.
#pragma omp parallel for schedule(dynamic, 64)
  for (std::size_t nd = 0; nd < nn; ++nd) {
    if (!t.is_leaf(nd)) continue;
    const std::uint32_t b = t.first(nd), e = b + t.count(nd);
    double M = 0, sx = 0, sy = 0, sz = 0, em = 0;
    for (std::uint32_t p = b; p < e; ++p) {
      M += m_[p];
      sx += m_[p] * x[p];
      sy += m_[p] * y[p];
      sz += m_[p] * z[p];
      em = std::max(em, eps_[p]);
    }
    const double inv = M > 0 ? 1.0 / M : 0.0;
    const double c[3] = {M > 0 ? sx * inv : x[b], M > 0 ? sy * inv : y[b], M > 0 ? sz * inv : z[b]};
    double q[6] = {0, 0, 0, 0, 0, 0}, bm = 0;
    for (std::uint32_t p = b; p < e; ++p) {
      const double dx = x[p] - c[0], dy = y[p] - c[1], dz = z[p] - c[2];
      const double s2 = dx * dx + dy * dy + dz * dz;
      q[0] += m_[p] * (3 * dx * dx - s2);
      q[1] += m_[p] * (3 * dy * dy - s2);
      q[2] += m_[p] * (3 * dz * dz - s2);
      q[3] += m_[p] * 3 * dx * dy;
      q[4] += m_[p] * 3 * dx * dz;
      q[5] += m_[p] * 3 * dy * dz;
      bm = std::max(bm, s2);
    }
    store(nd, M, c, q, em, std::sqrt(bm));
  }
  // Every other node from its children, deepest first (children follow their parent, so a
  // reverse sweep sees them first): the parallel-axis theorem shifts each child's quadrupole to
  // the parent's centre of mass, Q += M_c (3 s s^T - s^2 I), s = com_c - com.
  for (std::size_t nd = nn; nd-- > 0;) {
    if (t.is_leaf(nd)) continue;
    double M = 0, sx = 0, sy = 0, sz = 0, em = 0;
    for (std::uint32_t ch = static_cast<std::uint32_t>(nd) + 1; ch < t.next(nd); ch = t.next(ch)) {
      M += mass_[ch];
      sx += mass_[ch] * cx_[ch];
      sy += mass_[ch] * cy_[ch];
      sz += mass_[ch] * cz_[ch];
      em = std::max(em, eps_max_[ch]);
    }
    const double* lo = t.box_lo(nd);
    const double* hi = t.box_hi(nd);
    const double c[3] = {M > 0 ? sx / M : 0.5 * (lo[0] + hi[0]), M > 0 ? sy / M : 0.5 * (lo[1] + hi[1]),
                         M > 0 ? sz / M : 0.5 * (lo[2] + hi[2])};
    double q[6] = {0, 0, 0, 0, 0, 0}, bm = 0;
    for (std::uint32_t ch = static_cast<std::uint32_t>(nd) + 1; ch < t.next(nd); ch = t.next(ch)) {
      const double dx = cx_[ch] - c[0], dy = cy_[ch] - c[1], dz = cz_[ch] - c[2];
      const double s2 = dx * dx + dy * dy + dz * dz;
      const double mc = mass_[ch];
      q[0] += qxx_[ch] + mc * (3 * dx * dx - s2);
      q[1] += qyy_[ch] + mc * (3 * dy * dy - s2);
      q[2] += qzz_[ch] + mc * (3 * dz * dz - s2);
      q[3] += qxy_[ch] + mc * 3 * dx * dy;
      q[4] += qxz_[ch] + mc * 3 * dx * dz;
      q[5] += qyz_[ch] + mc * 3 * dy * dz;
      bm = std::max(bm, std::sqrt(s2) + b_max_[ch]);
    }
    // The farthest corner of the box bounds b_max too; keep the tighter bound.
    double corner = 0;
    for (int k = 0; k < 3; ++k) {
      const double d = std::max(c[k] - lo[k], hi[k] - c[k]);
      corner += d * d;
    }
    store(nd, M, c, q, em, std::min(bm, std::sqrt(corner)));
  }
}

void OctreeGravity::compute(sdk::ParticleStore& store, const sdk::StepInfo& step) {
  if (!set_up_) throw sdk::RuntimeError(std::string(kLabel) + ": compute() called before setup()");
  const std::size_t n = store.size();
  const sdk::GravityFields& f = fields_.get(store);  // resolved once per layout
  const sdk::ConstVec3Span pos = f.position;
  const std::span<const double> mass = f.mass;
  const sdk::Vec3Span acc = f.acceleration;
  const sdk::Vec3Span grav = f.gravity_acceleration;
  const std::span<double> potential = f.potential;

  stats_ = {};
  if (step.tree && step.tree->size() == n) {
    // The simulation's one index, built or refitted by the core for this step.
    tree_in_use_ = step.tree;
    stats_.shared = true;
  } else {
    // No index given (outside a run): a tree of its own, rebuilt on steps that are multiples of
    // rebuild_every (by step number, so a run and its restart agree) and whenever it does not
    // match the store.
    if (own_tree_.size() != n || step.step % options_.rebuild_every == 0) own_tree_.build(pos, options_.leaf_size);
    else own_tree_.refit(pos);
    tree_in_use_ = &own_tree_;
  }
  const sdk::Octree& tree = *tree_in_use_;
  stats_.rebuilt = tree.build_id() != groups_build_;
  if (stats_.rebuilt) {
    groups_ = tree.groups(options_.group_size);
    groups_build_ = tree.build_id();
  }
  stats_.nodes = static_cast<std::int64_t>(tree.nodes());
  stats_.groups = static_cast<std::int64_t>(groups_.size());
  if (n == 0) return;

  eps_by_particle_.resize(n);
  softening_.fill(f.smoothing_length, eps_by_particle_);
  m_.resize(n);
  eps_.resize(n);
  rs2_.resize(n);
  ids_.resize(n);
  const double support = kernel_->support();
  const auto order = tree.order();
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint32_t i = order[k];
    m_[k] = mass[i];
    eps_[k] = eps_by_particle_[i];
    rs2_[k] = (support * eps_[k]) * (support * eps_[k]);
    ids_[k] = static_cast<std::uint32_t>(k);
  }
  compute_moments();
  // Individual time steps: which places in tree order are targets now.
  const bool all = step.all_active();
  if (!all) {
    active_.assign(n, 0);
    const auto rank = tree.rank();
    for (const std::uint32_t i : step.active) active_[rank[i]] = 1;
  }

  // The relative criterion needs last step's |a|; on the first step (all zero) it falls back to
  // the geometric one. Read from the store, so a restart from a checkpoint continues exactly.
  const bool relative = options_.criterion == Criterion::relative;
  const double G = softening_.G();
  const double alpha = options_.alpha;
  const bool quadrupole = options_.quadrupole;
  const bool uniform = !softening_.from_smoothing_length();
  const double* tx = tree.x();
  const double* ty = tree.y();
  const double* tz = tree.z();
  const std::size_t nn = tree.nodes();
  const std::int64_t ngroups = static_cast<std::int64_t>(groups_.size());

  // Packed node data for the walk, with the node's size l = max(cell side, box extent) (the box
  // outgrows the cell when particles drift between rebuilds) and the geometric opening radius
  // l / theta + delta, delta = |com - cell centre|.
  walk_.resize(nn);
#pragma omp parallel for schedule(static)
  for (std::size_t nd = 0; nd < nn; ++nd) {
    WalkNode& w = walk_[nd];
    const double* lo = tree.box_lo(nd);
    const double* hi = tree.box_hi(nd);
    const double* cc = tree.cell_centre(nd);
    for (int k = 0; k < 3; ++k) {
      w.lo[k] = lo[k];
      w.hi[k] = hi[k];
    }
    w.com[0] = cx_[nd];
    w.com[1] = cy_[nd];
    w.com[2] = cz_[nd];
    const double l = std::max({tree.cell_side(nd), hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    const double dx = cx_[nd] - cc[0], dy = cy_[nd] - cc[1], dz = cz_[nd] - cc[2];
    const double r_open = l / options_.theta + std::sqrt(dx * dx + dy * dy + dz * dz);
    w.r_open2 = r_open * r_open;
    w.b_max2 = b_max_[nd] * b_max_[nd];
    w.soft = support * eps_max_[nd];
    w.mass_l2 = mass_[nd] * l * l;
    w.next = tree.next(nd);
  }
  const WalkNode* walk = walk_.data();

  static thread_local Lists lists;
  static thread_local std::vector<gravity::Sums> sums;
  static thread_local std::vector<std::uint32_t> targets;
  std::int64_t pp = 0, pn = 0, walked = 0, computed = 0;
#pragma omp parallel for schedule(dynamic, 1) reduction(+ : pp, pn, walked, computed)
  for (std::int64_t gi = 0; gi < ngroups; ++gi) {
    const sdk::Octree::Group& group = groups_[static_cast<std::size_t>(gi)];
    const std::uint32_t first = group.first;
    // With a subset active, the group's active members (tree order). The walk then serves
    // their box alone: a few active particles in a group open fewer nodes than the whole group
    // would, and every node accepted for their box passes the criteria for each of them.
    targets.clear();
    if (!all) {
      for (std::uint32_t p = first; p < first + group.count; ++p)
        if (active_[p]) targets.push_back(p);
      if (targets.empty()) continue;
    }
    const std::uint32_t count = all ? group.count : static_cast<std::uint32_t>(targets.size());
    ++walked;
    computed += count;
    // The group's box and largest softening: those of its sibling nodes together.
    double glo[3], ghi[3], gsoft = 0.0;
    for (int k = 0; k < 3; ++k) {
      glo[k] = std::numeric_limits<double>::infinity();
      ghi[k] = -glo[k];
    }
    for (std::uint32_t g = group.first_node;; g = tree.next(g)) {
      for (int k = 0; k < 3; ++k) {
        glo[k] = std::min(glo[k], tree.box_lo(g)[k]);
        ghi[k] = std::max(ghi[k], tree.box_hi(g)[k]);
      }
      gsoft = std::max(gsoft, support * eps_max_[g]);
      if (g == group.last_node) break;
    }
    if (!all) {
      const double* tp[3] = {tree.x(), tree.y(), tree.z()};
      gsoft = 0.0;
      for (int k = 0; k < 3; ++k) {
        glo[k] = std::numeric_limits<double>::infinity();
        ghi[k] = -glo[k];
      }
      for (const std::uint32_t p : targets) {
        for (int k = 0; k < 3; ++k) {
          glo[k] = std::min(glo[k], tp[k][p]);
          ghi[k] = std::max(ghi[k], tp[k][p]);
        }
        gsoft = std::max(gsoft, support * eps_[p]);
      }
    }
    double amin = 0.0;
    if (relative) {
      amin = std::numeric_limits<double>::infinity();
      for (std::uint32_t t = 0; t < count; ++t) {
        const std::uint32_t i = order[all ? first + t : targets[t]];
        amin = std::min(amin, std::sqrt(grav.x[i] * grav.x[i] + grav.y[i] * grav.y[i] + grav.z[i] * grav.z[i]));
      }
    }
    const bool use_relative = relative && amin > 0.0 && std::isfinite(amin);

    // The walk only records what it accepts (node indices, leaf particle ranges); the lists
    // are gathered into arrays afterwards in tight loops.
    lists.clear();
    lists.accepted.clear();
    lists.ranges.clear();
    for (std::uint32_t nd = 0; nd < nn;) {
      const WalkNode& w = walk[nd];
      // Cheapest test first: the distance from the centre of mass to the group's box.
      double d2 = 0;
      for (int k = 0; k < 3; ++k) {
        const double d = std::max({0.0, glo[k] - w.com[k], w.com[k] - ghi[k]});
        d2 += d * d;
      }
      bool accept = d2 > w.b_max2 && (use_relative ? G * w.mass_l2 <= alpha * amin * d2 * d2 : d2 > w.r_open2);
      if (accept) {  // then every pair it stands for must be beyond the softening
        double gap2 = 0;
        for (int k = 0; k < 3; ++k) {
          const double gap = std::max({0.0, w.lo[k] - ghi[k], glo[k] - w.hi[k]});
          gap2 += gap * gap;
        }
        const double soft = std::max(w.soft, gsoft);
        accept = gap2 > 0.0 && gap2 > soft * soft;
      }
      if (accept) {
        lists.accepted.push_back(nd);
        nd = w.next;
      } else if (w.next == nd + 1) {  // a leaf
        lists.ranges.push_back({tree.first(nd), tree.count(nd)});
        nd = w.next;
      } else {
        ++nd;
      }
    }
    for (const auto& [b, c] : lists.ranges) {
      lists.px.insert(lists.px.end(), tx + b, tx + b + c);
      lists.py.insert(lists.py.end(), ty + b, ty + b + c);
      lists.pz.insert(lists.pz.end(), tz + b, tz + b + c);
      lists.pm.insert(lists.pm.end(), m_.data() + b, m_.data() + b + c);
      lists.peps.insert(lists.peps.end(), eps_.data() + b, eps_.data() + b + c);
      lists.prs2.insert(lists.prs2.end(), rs2_.data() + b, rs2_.data() + b + c);
      lists.pid.insert(lists.pid.end(), ids_.data() + b, ids_.data() + b + c);
    }
    const std::size_t na = lists.accepted.size();
    for (auto* v : {&lists.nx, &lists.ny, &lists.nz, &lists.nm, &lists.qxx, &lists.qyy, &lists.qzz, &lists.qxy,
                    &lists.qxz, &lists.qyz})
      v->resize(na);
    for (std::size_t a = 0; a < na; ++a) {
      const std::uint32_t nd = lists.accepted[a];
      lists.nx[a] = cx_[nd];
      lists.ny[a] = cy_[nd];
      lists.nz[a] = cz_[nd];
      lists.nm[a] = mass_[nd];
      lists.qxx[a] = qxx_[nd];
      lists.qyy[a] = qyy_[nd];
      lists.qzz[a] = qzz_[nd];
      lists.qxy[a] = qxy_[nd];
      lists.qxz[a] = qxz_[nd];
      lists.qyz[a] = qyz_[nd];
    }

    gravity::Sources src;
    src.x = lists.px.data();
    src.y = lists.py.data();
    src.z = lists.pz.data();
    src.m = lists.pm.data();
    src.eps = lists.peps.data();
    src.rs2 = lists.prs2.data();
    src.ids = lists.pid.data();
    src.n = static_cast<std::int64_t>(lists.px.size());
    gravity::Multipoles nodes;
    nodes.x = lists.nx.data();
    nodes.y = lists.ny.data();
    nodes.z = lists.nz.data();
    nodes.m = lists.nm.data();
    nodes.qxx = lists.qxx.data();
    nodes.qyy = lists.qyy.data();
    nodes.qzz = lists.qzz.data();
    nodes.qxy = lists.qxy.data();
    nodes.qxz = lists.qxz.data();
    nodes.qyz = lists.qyz.data();
    nodes.n = static_cast<std::int64_t>(lists.nx.size());
    sums.resize(count);
    evaluate({&*kernel_, src, nodes, quadrupole, uniform, tx, ty, tz, eps_.data(), rs2_.data(), first, count,
              all ? nullptr : targets.data()},
             estimate_, sums.data());
    pp += static_cast<std::int64_t>(count) * (src.n - 1);
    pn += static_cast<std::int64_t>(count) * nodes.n;
    for (std::uint32_t k = 0; k < count; ++k)
      gravity::store_result(sums[k], G, order[all ? first + k : targets[k]], grav, acc, potential.data());
  }
  stats_.particle_interactions = pp;
  stats_.node_interactions = pn;
  stats_.groups = walked;
  stats_.targets = computed;
}

}  // namespace ejecta::plugins::gravity_octree
