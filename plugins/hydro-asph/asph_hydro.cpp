#include "asph_hydro.hpp"

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/fields.hpp"
#include "ejecta/sdk/format.hpp"
#include "ejecta/sdk/log.hpp"
#include "ejecta/sdk/smoothing_limits.hpp"

namespace ejecta::plugins::asph {

const sdk::FieldSpec smoothing_tensor{
    "smoothing_tensor", sdk::FieldType::symtensor, sdk::dim::none / sdk::dim::length, "SmoothingTensors",
    "ASPH smoothing tensor H (xx, xy, xz, yy, yz, zz): kernel W_i(r) = det(H_i) W(|H_i r|), axes 1 / eigenvalues"};
const sdk::FieldSpec smoothing_tensor_rate{"smoothing_tensor_rate", sdk::FieldType::symtensor,
                                           sdk::dim::none / (sdk::dim::length * sdk::dim::time), "",
                                           "dH/dt from the velocity gradient (the kernel's metric follows the flow)"};
const sdk::FieldSpec kernel_ellipsoid{
    "kernel_ellipsoid", sdk::FieldType::symtensor, sdk::dim::length, "SmoothingEllipsoids",
    "H^-1 (xx, xy, xz, yy, yz, zz): eigenvectors the kernel's axes, eigenvalues their lengths in h (ParaView's "
    "Tensor Glyph draws the kernel from it; the kernel reaches support x these)"};
const sdk::Field<double> longest_smoothing_axis{
    "longest_smoothing_axis", sdk::dim::length, "SmoothingLongestAxes",
    "Longest axis 1/lambda_min(H) of the ASPH kernel (with SmoothingShortestAxes: its aspect in a viewer)"};

namespace {

constexpr const char* kLabel = "hydro.asph";
namespace field = sdk::field;
using Mat = Eigen::Matrix3d;
using Vec = Eigen::Vector3d;
using Solver = Eigen::SelfAdjointEigenSolver<Mat>;

const sdk::Field<sdk::Vec3> xsph_field{"xsph_velocity", sdk::dim::speed, "",
                                       "XSPH correction added to the velocity in the drift"};

// The ideal H's bounds: the shape's eigenvalues are floored at kShapeFloor x the largest before
// the aspect-ratio limit (SPHERAL's 0.01), and the size factor s at [1 / kSizeChange,
// kSizeChange] (h changes by at most 2x per update; SPHERAL allows 4x).
constexpr double kShapeFloor = 0.01;
constexpr double kSizeChange = 2.0;

Mat load(const std::span<double> (&c)[6], std::size_t i) {
  Mat H;
  H << c[0][i], c[1][i], c[2][i], c[1][i], c[3][i], c[4][i], c[2][i], c[4][i], c[5][i];
  return H;
}
void store_to(const std::span<double> (&c)[6], std::size_t i, const Mat& H) {
  c[0][i] = H(0, 0), c[1][i] = H(0, 1), c[2][i] = H(0, 2);
  c[3][i] = H(1, 1), c[4][i] = H(1, 2), c[5][i] = H(2, 2);
}
Mat load6(const double* c) {
  Mat H;
  H << c[0], c[1], c[2], c[1], c[3], c[4], c[2], c[4], c[5];
  return H;
}
void store6(double* c, const Mat& H) {
  c[0] = H(0, 0), c[1] = H(0, 1), c[2] = H(0, 2), c[3] = H(1, 1), c[4] = H(1, 2), c[5] = H(2, 2);
}

// Q f(l) Q^T of a symmetric matrix from its eigen decomposition.
template <class F>
Mat rebuild(const Solver& es, F f) {
  Vec l = es.eigenvalues();
  for (int k = 0; k < 3; ++k) l[k] = f(l[k]);
  return es.eigenvectors() * l.asDiagonal() * es.eigenvectors().transpose();
}

// H with its eigenvalues in [lo, hi] and none above (the smallest) / ratio: the short axes are
// lengthened to meet the aspect-ratio floor, as SPHERAL does. H is rebuilt only when a limit
// bites (an H within them is left bit for bit). Returns the eigenvalues after limiting, ascending.
// With `inverse`, also H^-1 (the kernel's ellipsoid, for output).
Vec limit(Mat& H, double lo, double hi, double ratio, Mat* inverse = nullptr) {
  // Eigenvalues alone in the common case (every particle, every sub-step): the eigenvectors
  // are wanted only where a limit bites.
  Solver es;
  es.computeDirect(H, Eigen::EigenvaluesOnly);
  const Vec l = es.eigenvalues();  // ascending
  if (!l.allFinite()) {
    if (inverse) inverse->setConstant(std::numeric_limits<double>::quiet_NaN());
    return Vec::Constant(std::numeric_limits<double>::quiet_NaN());
  }
  Vec c;
  for (int k = 0; k < 3; ++k) c[k] = std::clamp(l[k], lo, hi);
  const double cap = c[0] / ratio;
  for (int k = 0; k < 3; ++k) c[k] = std::min(c[k], cap);
  if (c != l) {
    // A limit bites (rare): rebuild from the iterative solver's eigenvectors. The closed form's
    // lose orthogonality where eigenvalues nearly coincide, the common case here (1e-8 in
    // bench_asph; an inverse built from them was 2e-5 off on a Sedov lattice).
    Solver accurate(H);
    const Vec la = accurate.eigenvalues();
    for (int k = 0; k < 3; ++k) c[k] = std::clamp(la[k], lo, hi);
    const double cap_a = c[0] / ratio;
    for (int k = 0; k < 3; ++k) c[k] = std::min(c[k], cap_a);
    H = accurate.eigenvectors() * c.asDiagonal() * accurate.eigenvectors().transpose();
  }
  if (inverse) *inverse = H.inverse();  // the cofactor formula: accurate however H is shaped
  return c;  // clamping and the cap keep the order
}

// dH/dt for the velocity gradient L (L_ab = d v_a / d x_b): the symmetric rate under which the
// metric G = H H obeys dG/dt = -(L^T G + G L), so |H r| stays constant for every separation r
// carried by a linear flow (dr/dt = L r). In the eigenbasis of H (eigenvalues l_a) this is the
// Sylvester solution dH_ab/dt = -(l_a^2 L_ab + l_b^2 L_ba) / (l_a + l_b): -l (L + L^T) / 2 for
// an isotropic H (d det H / dt = -det H div v, as rho), and H turning with the flow under a
// rotation (L antisymmetric: dH/dt = L H - H L).
Mat rate_of(const Mat& H, const Mat& L) {
  Solver es;
  es.computeDirect(H);
  const Mat& Q = es.eigenvectors();
  const Vec l = es.eigenvalues();
  const Mat Lp = Q.transpose() * L * Q;
  Mat D;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) D(a, b) = -(l[a] * l[a] * Lp(a, b) + l[b] * l[b] * Lp(b, a)) / (l[a] + l[b]);
  return Q * D * Q.transpose();
}

// The ideal H (Owen 2010; SPHERAL's ASPHClassicSmoothingScale, with the moment's power p as a
// parameter; docs/asph.md):
//   shape: T = M^(1/(2p)), M = sum_j w(eta_ij)^2 r r^T / r^(2+2p) over i's own neighbours (its
//          eigenvalues measure 1 / spacing^2p along each axis), eigenvalues floored at 0.01 x the
//          largest (a singular M, from collinear or coplanar neighbours, stays finite) and
//          normalised to unit determinant. The shape comes from the neighbours alone (H enters
//          only through the weights), which keeps it stable at free surfaces; p = 1 is SPHERAL's
//          and is biased toward isotropy on a lattice (the off-axis neighbours), larger p weights
//          the nearest neighbour along each direction more.
//   size:  the nodes per h now, n = (w(0) + Z)^(1/3) (the continuum estimate: a uniform
//          distribution of n nodes per h gives sum_j w(eta_j) = n^3, self included), against
//          nodes_per_h: H' = s det(H)^(1/3) T, s = n / nodes_per_h within [1/2, 2].
// No neighbours: M = 0 keeps the shape and n = w(0)^(1/3) grows h (toward h_max).
Mat ideal_of(const Mat& H, double Z, const Mat& M, double w0, double nodes_per_h, int power) {
  const double n_now = std::cbrt(Z + w0);
  const double s = std::clamp(n_now / nodes_per_h, 1.0 / kSizeChange, kSizeChange);
  const double size = std::cbrt(H.determinant());
  if (!(M.trace() > 0)) return s * H;
  Solver es;
  es.computeDirect(M);
  Vec l = es.eigenvalues();
  const double root = 0.5 / power;
  for (int k = 0; k < 3; ++k) l[k] = std::pow(std::max(l[k], 0.0), root);
  const double top = l.maxCoeff();
  for (int k = 0; k < 3; ++k) l[k] = std::max(l[k], kShapeFloor * top);
  l /= std::cbrt(l[0] * l[1] * l[2]);
  return (s * size) * (es.eigenvectors() * l.asDiagonal() * es.eigenvectors().transpose());
}

}  // namespace

void AsphFields::bind(sdk::ParticleStore& store, const AsphOptions& options) {
  x = store.get(field::position), v = store.get(field::velocity);
  m = store.get(field::mass), material = store.get(field::material);
  rho = store.get(field::density), u = store.get(field::internal_energy), h = store.get(field::smoothing_length);
  shortest = store.get(field::shortest_smoothing_axis), longest = store.get(longest_smoothing_axis);
  P = store.get(field::pressure), c = store.get(field::sound_speed);
  acceleration = store.get(field::acceleration), du = store.get(field::internal_energy_rate);
  vsig = store.get(field::signal_speed);
  if (!options.summation) drho = store.get(field::density_rate);
  if (options.balsara) {
    balsara = store.get(field::balsara);
    divv = store.get(field::velocity_divergence);
  }
  if (options.xsph > 0) xsph = store.get(xsph_field);
  for (int k = 0; k < 6; ++k) {
    H[k] = store.component(smoothing_tensor.name, k);
    dH[k] = store.component(smoothing_tensor_rate.name, k);
    ellipsoid[k] = store.component(kernel_ellipsoid.name, k);
  }
}

const sdk::Declarations<AsphOptions>& AsphHydro::declarations() {
  static const sdk::Declarations<AsphOptions> d = [] {
    using O = AsphOptions;
    namespace dim = sdk::dim;
    sdk::Declarations<O> d;
    d.choice("density", &O::summation, {{"continuity", false}, {"summation", true}},
             "How density is found: integrating the continuity equation (the seed's choice, Appendix A) "
             "or by kernel summation over the neighbours with each particle's tensor kernel");
    d.real("nodes_per_h", &O::nodes_per_h, dim::none,
           "Target nodes per smoothing scale of the ideal H, h / (m / rho)^(1/3) along each axis (SPHERAL's nPerh; "
           "2.01 is its default): about 4 pi / 3 (support x nodes_per_h)^3 neighbours, 272 for the 2h-support kernels "
           "(cubic spline, Wendland), 918 for the quintic spline; 1.2 gives sph's 58 with the cubic spline")
        .positive()
        .max(6.0);
    d.integer("moment_power", &O::moment_power,
              "Power p of the ideal H's second moment, M = sum_j W(eta_ij)^2 r r^T / r^(2+2p), shape M^(1/(2p)): 1 is "
              "SPHERAL's classic ASPH, which is biased toward isotropy (a lattice stretched 4x along one axis gives an "
              "aspect ratio of 2.83 at nodes_per_h 2.01); larger p weights the nearest neighbour along each direction "
              "more (8: 3.8, with slightly noisier shapes in disordered node sets)")
        .min(1)
        .max(12);
    d.choice("h_evolution", &O::ideal, {{"ideal", true}, {"integrate", false}},
             "ideal: H follows the flow through each step (dH/dt from the velocity gradient) and is replaced by the "
             "ideal H of its neighbours' second moment at the step's end (SPHERAL's IdealH); integrate: dH/dt only");
    d.real("h_max", &O::h_max, dim::length,
           "Largest axis of H (eigenvalues >= 1 / h_max); sets the density floor rho_min = m / h_max^3 (seed A4); "
           "unset: h_max_factor x the initial node spacing")
        .no_default()
        .positive();
    d.real("h_max_factor", &O::h_max_factor, dim::none,
           "h_max in units of the smallest initial node spacing, when h_max is unset (seed: 'a few times')")
        .positive();
    d.real("h_min", &O::h_min, dim::length, "Smallest axis of H (eigenvalues <= 1 / h_min); 0: no limit").min(0.0);
    d.real("h_min_ratio", &O::h_min_ratio, dim::none,
           "Aspect-ratio floor: the smallest eigenvalue of H is at least this fraction of the largest (SPHERAL's "
           "hminratio); the short axes are lengthened to meet it")
        .positive()
        .max(1.0);
    d.integer("start_iterations", &O::start_iterations,
              "Ideal-H iterations on the initial positions of a fresh start (SPHERAL's iterateIdealH), stopping early "
              "when no H changes by more than 1e-3; 0: start from the isotropic H = I / h, h = nodes_per_h (m / rho)^(1/3)")
        .min(0)
        .max(1000);
    d.real("alpha", &O::alpha, dim::none, "Linear (bulk) artificial viscosity coefficient (Monaghan 1992)").min(0.0);
    d.real("beta", &O::beta, dim::none, "Quadratic (von Neumann-Richtmyer) artificial viscosity coefficient").min(0.0);
    d.boolean("balsara", &O::balsara,
              "Scale the viscosity by the Balsara (1995) factor |div v| / (|div v| + |curl v|) to spare shear flows");
    d.real("xsph", &O::xsph, dim::none,
           "XSPH coefficient eps (Monaghan 1989): particles drift with the velocity smoothed by this fraction; 0: off")
        .range(0.0, 1.0);
    return d;
  }();
  return d;
}

AsphHydro::AsphHydro(const sdk::Parameters& parameters) : AsphHydro(declarations().read(parameters)) {}

AsphHydro::AsphHydro(const AsphOptions& options) : options_(options) {
  if (options_.h_max > 0 && options_.h_min > options_.h_max)
    throw sdk::InputError(std::string(kLabel) + ": h_min (" + sdk::format_number(options_.h_min) +
                          " m) is above h_max (" + sdk::format_number(options_.h_max) + " m)");
}

void AsphHydro::bind(sdk::HydroBindings bindings) {
  if (bindings.eos.empty())
    throw sdk::InputError(std::string(kLabel) + ": the scene defines no materials; hydro needs an EOS for every body");
  for (std::size_t k = 0; k < bindings.eos.size(); ++k)
    if (!bindings.eos[k])
      throw sdk::InputError(std::string(kLabel) + ": material '" + bindings.material_names[k] + "' has no EOS");
  bindings_ = std::move(bindings);
}

std::vector<sdk::EvolvedField> AsphHydro::evolved_fields() const {
  std::vector<sdk::EvolvedField> out{{field::internal_energy.name, field::internal_energy_rate.name}};
  if (!options_.summation) out.push_back({field::density.name, field::density_rate.name});
  out.push_back({smoothing_tensor.name, smoothing_tensor_rate.name});
  return out;
}

void AsphHydro::declare_fields(sdk::ParticleStore& store) {
  for (const sdk::FieldSpec* f : std::initializer_list<const sdk::FieldSpec*>{
           &field::density, &field::internal_energy, &field::pressure, &field::sound_speed, &field::smoothing_length,
           &field::internal_energy_rate, &field::signal_speed, &field::material, &smoothing_tensor,
           &smoothing_tensor_rate, &kernel_ellipsoid, &field::shortest_smoothing_axis, &longest_smoothing_axis})
    store.declare(*f);
  if (!options_.summation) store.declare(field::density_rate);
  if (options_.balsara) {
    store.declare(field::balsara);
    store.declare(field::velocity_divergence);
  }
  if (options_.xsph > 0) store.declare(xsph_field);
}

void AsphHydro::setup(sdk::ParticleStore& store, const sdk::SceneInfo& scene) {
  domain_ = scene.domain;
  h_max_ = sdk::resolve_h_max(kLabel, options_.h_max, options_.h_max_factor, options_.h_min, scene,
                              bindings_.kernel.support());
  pending_ = false;
  const AsphFields& f = fields_.get(store, options_);
  const std::size_t n = f.m.size();
  bool fresh = true;  // a restart (a checkpoint) brings its H along
  for (int k = 0; k < 6 && fresh; ++k)
    for (double v : f.H[k])
      if (v != 0) {
        fresh = false;
        break;
      }
  if (fresh) {
    for (std::size_t i = 0; i < n; ++i) {
      const double h = std::clamp(options_.nodes_per_h * std::cbrt(f.m[i] / f.rho[i]), options_.h_min, h_max_);
      store_to(f.H, i, Mat::Identity() / h);
    }
  }
  limit_all(f);
  if (fresh && options_.start_iterations > 0 && n > 0) {
    const int rounds = iterate_ideal_h(store, options_.start_iterations, 1e-3);
    sdk::log::debug(std::string(kLabel) + ": initial H from " + std::to_string(rounds) + " ideal-H iterations");
  }
}

const sdk::Octree& AsphHydro::tree_for(const sdk::StepInfo& step, sdk::ConstVec3Span x) {
  if (step.tree && step.tree->size() == x.n) return *step.tree;
  own_tree_.build(x, 32);
  return own_tree_;
}

void AsphHydro::prepare(const AsphFields& f) {
  const std::size_t n = f.m.size();
  radius_.resize(n);
  det_.resize(n);
  for (auto& g : g_) g.resize(n);
  const double support = bindings_.kernel.support();
#pragma omp parallel for schedule(static) if (n >= 4096)
  for (std::size_t i = 0; i < n; ++i) {
    const Mat H = load(f.H, i);
    const Mat G = H * H;
    g_[0][i] = G(0, 0), g_[1][i] = G(0, 1), g_[2][i] = G(0, 2);
    g_[3][i] = G(1, 1), g_[4][i] = G(1, 2), g_[5][i] = G(2, 2);
    det_[i] = H.determinant();
    Solver es;
    es.computeDirect(H, Eigen::EigenvaluesOnly);
    const double lmin = es.eigenvalues()[0];
    // The longest axis reaches support / lmin; limits keep lmin >= 1 / h_max (a bad H searches to h_max).
    radius_[i] = lmin > 0 && std::isfinite(lmin) ? support / lmin : support * h_max_;
  }
}

AsphArrays AsphHydro::arrays(const AsphFields& f) {
  AsphArrays a;
  a.n = f.m.size();
  a.x = f.x.x, a.y = f.x.y, a.z = f.x.z;
  a.vx = f.v.x, a.vy = f.v.y, a.vz = f.v.z;
  a.m = f.m.data(), a.rho = f.rho.data(), a.P = f.P.data(), a.c = f.c.data(), a.h = f.h.data();
  a.gxx = g_[0].data(), a.gxy = g_[1].data(), a.gxz = g_[2].data();
  a.gyy = g_[3].data(), a.gyz = g_[4].data(), a.gzz = g_[5].data();
  a.det = det_.data();
  a.power = options_.moment_power;
  if (options_.balsara) a.balsara = f.balsara.data();
  a.ax = f.acceleration.x, a.ay = f.acceleration.y, a.az = f.acceleration.z;
  a.du = f.du.data();
  if (!options_.summation) a.drho = f.drho.data();
  a.vsig = f.vsig.data();
  if (options_.xsph > 0) a.xsph_x = f.xsph.x, a.xsph_y = f.xsph.y, a.xsph_z = f.xsph.z;
  dvdx_.resize(9 * a.n);
  zeroth_.resize(a.n);
  second_.resize(6 * a.n);
  a.dvdx = dvdx_.data(), a.zeroth = zeroth_.data(), a.second = second_.data();
  return a;
}

void AsphHydro::limit_all(const AsphFields& f) {
  const std::size_t n = f.m.size();
  const double lo = 1.0 / h_max_, hi = options_.h_min > 0 ? 1.0 / options_.h_min : std::numeric_limits<double>::infinity();
  const double ratio = options_.h_min_ratio, hmax3 = h_max_ * h_max_ * h_max_;
  const bool floor_rho = !options_.summation;  // summation applies it where it sums
  double shortest = std::numeric_limits<double>::infinity();
#pragma omp parallel for schedule(static) reduction(min : shortest) if (n >= 4096)
  for (std::size_t i = 0; i < n; ++i) {
    Mat H = load(f.H, i);
    Mat ellipsoid;
    const Vec l = limit(H, lo, hi, ratio, &ellipsoid);
    const double top = l[2];
    store_to(f.H, i, H);
    store_to(f.ellipsoid, i, ellipsoid);
    f.h[i] = 1.0 / std::cbrt(H.determinant());
    f.shortest[i] = 1.0 / top;  // the Courant step's length (timestep.courant)
    f.longest[i] = 1.0 / l[0];
    if (floor_rho) f.rho[i] = std::max(f.rho[i], f.m[i] / hmax3);  // seed A4
    shortest = std::min(shortest, 1.0 / top);
  }
  min_h_ = n ? shortest : 0.0;
}

void AsphHydro::constrain(sdk::ParticleStore& store) {
  const AsphFields& f = fields_.get(store, options_);
  if (pending_) {
    // The step's end: H becomes the ideal H measured by the last compute(), for each particle
    // still where that compute() saw it (after the closing kick; not after a drift or a re-sort
    // of the store, which the initial compute() of a run may meet first).
    const std::size_t rows = pending_all_ ? f.m.size() : pending_rows_.size();
    if (pending_x_.size() == 3 * rows && rows <= f.m.size())
      for (std::size_t k = 0; k < rows; ++k) {
        const std::size_t i = pending_all_ ? k : pending_rows_[k];
        if (f.x.x[i] == pending_x_[3 * k] && f.x.y[i] == pending_x_[3 * k + 1] && f.x.z[i] == pending_x_[3 * k + 2])
          store_to(f.H, i, load6(ideal_.data() + 6 * i));
      }
    pending_ = false;
  }
  limit_all(f);
}

int AsphHydro::iterate_ideal_h(sdk::ParticleStore& store, int rounds, double tolerance) {
  const AsphFields& f = fields_.get(store, options_);
  const std::size_t n = f.m.size();
  if (n == 0) return 0;
  own_tree_.build(f.x, 32);
  const sdk::KernelTable& kernel = bindings_.kernel;
  const double w0 = kernel.w_q(0.0), nph = options_.nodes_per_h;
  const double lo = 1.0 / h_max_, hi = options_.h_min > 0 ? 1.0 / options_.h_min : std::numeric_limits<double>::infinity();
  int taken = 0;
  for (; taken < rounds;) {
    prepare(f);
    search_.gather(own_tree_, radius_, {}, list_, domain_);
    AsphArrays a = arrays(f);
    const bool periodic = domain_.any_periodic();
    kernel.dispatch([&](auto p) {
      constexpr int P = decltype(p)::value;
      if (periodic) moments<P, true>(kernel, domain_, list_, a);
      else moments<P, false>(kernel, domain_, list_, a);
    });
    ++taken;
    double change = 0;
#pragma omp parallel for schedule(static) reduction(max : change) if (n >= 4096)
    for (std::size_t i = 0; i < n; ++i) {
      const Mat H = load(f.H, i);
      Mat Hn = ideal_of(H, zeroth_[i], load6(second_.data() + 6 * i), w0, nph, options_.moment_power);
      limit(Hn, lo, hi, options_.h_min_ratio);
      change = std::max(change, (Hn - H).norm() / H.norm());
      store_to(f.H, i, Hn);
    }
    if (change <= tolerance) break;
  }
  limit_all(f);
  return taken;
}

void AsphHydro::compute(sdk::ParticleStore& store, const sdk::StepInfo& step) {
  const AsphFields& f = fields_.get(store, options_);
  const std::size_t n = f.m.size();
  if (n == 0) return;
  const sdk::Octree& tree = tree_for(step, f.x);
  prepare(f);
  // The symmetric list (i sees j when either kernel reaches the other) serves the density sum,
  // the forces and the moments (each row then filters its own kernel's neighbours).
  search_.symmetric(tree, radius_, step.active, list_, domain_);
  AsphArrays a = arrays(f);
  if (!step.all_active()) a.rows = step.active.data();
  const sdk::KernelTable& kernel = bindings_.kernel;
  const bool periodic = domain_.any_periodic();
  if (options_.summation) {
    kernel.dispatch([&](auto p) {
      constexpr int P = decltype(p)::value;
      if (periodic) density_summation<P, true>(kernel, domain_, list_, a, f.rho.data());
      else density_summation<P, false>(kernel, domain_, list_, a, f.rho.data());
    });
    const double hmax3 = h_max_ * h_max_ * h_max_;
    for (std::size_t k = 0; k < list_.size(); ++k) {
      const std::size_t i = a.row(k);
      f.rho[i] = std::max(f.rho[i], f.m[i] / hmax3);  // seed A4
    }
  }
  evaluate_eos_by_material(bindings_.eos, f.material, f.rho, f.u, f.P, f.c, eos_scratch_);
  const AsphCoefficients k{options_.alpha, options_.beta, options_.xsph};
  kernel.dispatch([&](auto p) {
    constexpr int P = decltype(p)::value;
    if (options_.balsara) {
      if (periodic) balsara_factors<P, true>(kernel, domain_, list_, a, f.divv.data(), f.balsara.data());
      else balsara_factors<P, false>(kernel, domain_, list_, a, f.divv.data(), f.balsara.data());
    }
    if (periodic) forces<P, true>(kernel, domain_, list_, a, k);
    else forces<P, false>(kernel, domain_, list_, a, k);
  });
  // dH/dt and the ideal H of each row.
  const std::size_t rows = list_.size();
  const double w0 = kernel.w_q(0.0), nph = options_.nodes_per_h;
  const double lo = 1.0 / h_max_, hi = options_.h_min > 0 ? 1.0 / options_.h_min : std::numeric_limits<double>::infinity();
  const bool ideal = options_.ideal;
  if (ideal) ideal_.resize(6 * n);
#pragma omp parallel for schedule(static) if (rows >= 4096)
  for (std::size_t r = 0; r < rows; ++r) {
    const std::size_t i = a.row(r);
    const Mat H = load(f.H, i);
    Mat L;
    const double* d = dvdx_.data() + 9 * i;
    L << d[0], d[1], d[2], d[3], d[4], d[5], d[6], d[7], d[8];
    store_to(f.dH, i, rate_of(H, L));
    if (ideal) {
      Mat Hn = ideal_of(H, zeroth_[i], load6(second_.data() + 6 * i), w0, nph, options_.moment_power);
      limit(Hn, lo, hi, options_.h_min_ratio);
      store6(ideal_.data() + 6 * i, Hn);
    }
  }
  if (ideal) {
    pending_ = true;
    pending_all_ = step.all_active();
    pending_rows_.assign(step.active.begin(), step.active.end());
    pending_x_.resize(3 * rows);
    for (std::size_t r = 0; r < rows; ++r) {
      const std::size_t i = a.row(r);
      pending_x_[3 * r] = f.x.x[i], pending_x_[3 * r + 1] = f.x.y[i], pending_x_[3 * r + 2] = f.x.z[i];
    }
  }
}

std::string AsphHydro::drift_velocity() const { return options_.xsph > 0 ? xsph_field.name : std::string{}; }

std::string AsphHydro::approximations() const {
  std::string s = options_.ideal
                      ? "ASPH: H replaced each step by the ideal H of its neighbours' second moment (nodes_per_h = " +
                            sdk::format_number(options_.nodes_per_h) +
                            ", moment power " + std::to_string(options_.moment_power) + ", size change <= 2x per update), within [1/h_max, 1/h_min] and aspect >= " +
                            sdk::format_number(options_.h_min_ratio)
                      : "ASPH: H integrated from the velocity gradient only (no ideal-H update), within [1/h_max, 1/h_min] "
                        "and aspect >= " + sdk::format_number(options_.h_min_ratio);
  s += "; the Courant step is taken over the kernel's shortest axis 1/lambda_max(H), gravity softening and the "
       "other criteria see the volume-equivalent h = det(H)^(-1/3)";
  if (options_.xsph > 0)
    s += "; XSPH drift with eps = " + sdk::format_number(options_.xsph) + " (positions move with a smoothed velocity)";
  return s;
}

}  // namespace ejecta::plugins::asph
