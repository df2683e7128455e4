#include "ejecta/sdk/particles.hpp"

#include <algorithm>
#include <atomic>
#include <map>
#include <sstream>

#include "ejecta/sdk/error.hpp"

namespace ejecta::sdk {

namespace {
const char* type_name(FieldType t) {
  switch (t) {
    case FieldType::real: return "real";
    case FieldType::vec3: return "vec3";
    case FieldType::symtensor: return "symtensor";
    case FieldType::integer: return "integer";
  }
  return "?";
}

// Layout versions are drawn from one counter for the whole process, so that no two layouts of
// any stores share a number: a FieldCache that compares versions cannot mistake a new store
// (perhaps at the address of a destroyed one) for the store it bound.
std::uint64_t next_layout_version() {
  static std::atomic<std::uint64_t> last{0};
  return last.fetch_add(1, std::memory_order_relaxed) + 1;
}
}  // namespace

// One entry per declared field. Double-valued fields hold components*n values, component-major
// (all x, then all y, then all z), so each component is a contiguous array.
struct ParticleStore::Impl {
  struct Field {
    FieldSpec spec;
    std::vector<double> reals;
    std::vector<std::int64_t> integers;
  };
  std::vector<Field> fields;  // declaration order
  std::map<std::string, std::size_t, std::less<>> index;

  Field& get(std::string_view name, FieldType want) {
    auto it = index.find(name);
    if (it == index.end())
      throw RuntimeError("particle field '" + std::string(name) +
                         "' was used but never declared (declare it in declare_fields())");
    Field& f = fields[it->second];
    if (f.spec.type != want)
      throw RuntimeError("particle field '" + std::string(name) + "' is a " +
                         type_name(f.spec.type) + " field, not " + type_name(want));
    return f;
  }
  Field& get_any(std::string_view name) {
    auto it = index.find(name);
    if (it == index.end())
      throw RuntimeError("particle field '" + std::string(name) + "' was used but never declared");
    return fields[it->second];
  }
};

ParticleStore::ParticleStore() : impl_(std::make_unique<Impl>()), layout_version_(next_layout_version()) {}
ParticleStore::~ParticleStore() = default;
ParticleStore::ParticleStore(ParticleStore&&) noexcept = default;
ParticleStore& ParticleStore::operator=(ParticleStore&&) noexcept = default;

void ParticleStore::declare(const FieldSpec& spec) {
  if (auto it = impl_->index.find(spec.name); it != impl_->index.end()) {
    const FieldSpec& old = impl_->fields[it->second].spec;
    if (old.type != spec.type || old.dimension != spec.dimension || old.output_name != spec.output_name)
      throw RuntimeError("particle field '" + spec.name + "' declared twice with different specs (" +
                         type_name(old.type) + " [" + old.dimension.si_unit() + "] vs " +
                         type_name(spec.type) + " [" + spec.dimension.si_unit() + "])");
    return;
  }
  Impl::Field f{spec, {}, {}};
  if (spec.type == FieldType::integer)
    f.integers.assign(n_, 0);
  else
    f.reals.assign(n_ * components(spec.type), 0.0);
  impl_->index.emplace(spec.name, impl_->fields.size());
  impl_->fields.push_back(std::move(f));
  layout_version_ = next_layout_version();
}

bool ParticleStore::has(std::string_view name) const { return impl_->index.contains(name); }

const FieldSpec& ParticleStore::spec(std::string_view name) const { return impl_->get_any(name).spec; }

std::vector<FieldSpec> ParticleStore::fields() const {
  std::vector<FieldSpec> out;
  out.reserve(impl_->fields.size());
  for (const auto& f : impl_->fields) out.push_back(f.spec);
  return out;
}

void ParticleStore::resize(std::size_t n) {
  if (n == n_) return;
  for (auto& f : impl_->fields) {
    if (f.spec.type == FieldType::integer) {
      f.integers.resize(n, 0);
      continue;
    }
    const int c = components(f.spec.type);
    std::vector<double> grown(n * c, 0.0);
    const std::size_t keep = std::min(n, n_);
    for (int k = 0; k < c; ++k)
      std::copy_n(f.reals.begin() + k * n_, keep, grown.begin() + k * n);
    f.reals = std::move(grown);
  }
  n_ = n;
  layout_version_ = next_layout_version();
}

std::span<double> ParticleStore::real(std::string_view name) {
  return impl_->get(name, FieldType::real).reals;
}
std::span<const double> ParticleStore::real(std::string_view name) const {
  return impl_->get(name, FieldType::real).reals;
}
Vec3Span ParticleStore::vec3(std::string_view name) {
  double* p = impl_->get(name, FieldType::vec3).reals.data();
  return {p, p + n_, p + 2 * n_, n_};
}
ConstVec3Span ParticleStore::vec3(std::string_view name) const {
  const double* p = impl_->get(name, FieldType::vec3).reals.data();
  return {p, p + n_, p + 2 * n_, n_};
}
std::span<std::int64_t> ParticleStore::integer(std::string_view name) {
  return impl_->get(name, FieldType::integer).integers;
}
std::span<const std::int64_t> ParticleStore::integer(std::string_view name) const {
  return impl_->get(name, FieldType::integer).integers;
}
std::span<double> ParticleStore::component(std::string_view name, int c) {
  auto& f = impl_->get_any(name);
  if (f.spec.type == FieldType::integer || c < 0 || c >= components(f.spec.type))
    throw RuntimeError("particle field '" + std::string(name) + "' has no double component " +
                       std::to_string(c));
  return std::span<double>(f.reals).subspan(c * n_, n_);
}
std::span<const double> ParticleStore::component(std::string_view name, int c) const {
  return const_cast<ParticleStore*>(this)->component(name, c);
}

void ParticleStore::permute(const std::vector<std::size_t>& order) {
  if (order.size() != n_)
    throw RuntimeError("ParticleStore::permute: order has " + std::to_string(order.size()) +
                       " entries for " + std::to_string(n_) + " particles");
  std::vector<double> tmp(n_);
  std::vector<std::int64_t> itmp;
  for (auto& f : impl_->fields) {
    if (f.spec.type == FieldType::integer) {
      itmp.resize(n_);
      for (std::size_t i = 0; i < n_; ++i) itmp[i] = f.integers[order[i]];
      std::copy(itmp.begin(), itmp.end(), f.integers.begin());  // in place: spans stay valid
      continue;
    }
    for (int k = 0; k < components(f.spec.type); ++k) {
      double* base = f.reals.data() + k * n_;
      for (std::size_t i = 0; i < n_; ++i) tmp[i] = base[order[i]];
      std::copy(tmp.begin(), tmp.end(), base);
    }
  }
}

std::size_t ParticleStore::bytes() const {
  std::size_t b = 0;
  for (const auto& f : impl_->fields)
    b += f.reals.size() * sizeof(double) + f.integers.size() * sizeof(std::int64_t);
  return b;
}

}  // namespace ejecta::sdk
