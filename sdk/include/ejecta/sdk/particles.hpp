#pragma once
// Structure-of-arrays particle storage. Components declare the fields they need before the
// store is allocated, and read them through typed spans.
//
// The rule for a component's hot path: no lookup by name per step, particle or pair. Read a
// field with store.get(field::NAME): the declaration (sdk::Field<T>, fields.hpp) fixes the span
// type at compile time (std::span<double>, Vec3Span, std::span<std::int64_t>), so a vec3 field
// read as a real one does not compile. get() looks the name up, so resolve the spans once per
// layout: keep them in a FieldCache (below), whose get(store) binds them on first use and again
// only when layout_version() has changed. Spans stay valid until then: a resize or a field
// declared after allocation changes the layout version; reordering (permute, as for a Morton
// sort) moves values in place and keeps every span valid. The string-keyed accessors (real,
// vec3, integer, component) are for generic code that walks store.fields() (writers,
// checkpoints) and for fields named at run time (a hydro's evolved fields).
#include <Eigen/Core>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "ejecta/sdk/export.hpp"
#include "ejecta/sdk/fields.hpp"

namespace ejecta::sdk {

// Three component arrays of one vector field.
struct Vec3Span {
  double* x = nullptr;
  double* y = nullptr;
  double* z = nullptr;
  std::size_t n = 0;

  std::size_t size() const { return n; }
  Eigen::Vector3d operator[](std::size_t i) const { return {x[i], y[i], z[i]}; }
  void set(std::size_t i, const Eigen::Vector3d& v) const { x[i] = v.x(); y[i] = v.y(); z[i] = v.z(); }
};
struct ConstVec3Span {
  const double* x = nullptr;
  const double* y = nullptr;
  const double* z = nullptr;
  std::size_t n = 0;

  ConstVec3Span() = default;
  ConstVec3Span(const Vec3Span& s) : x(s.x), y(s.y), z(s.z), n(s.n) {}  // NOLINT: implicit on purpose
  ConstVec3Span(const double* x_, const double* y_, const double* z_, std::size_t n_)
      : x(x_), y(y_), z(z_), n(n_) {}
  std::size_t size() const { return n; }
  Eigen::Vector3d operator[](std::size_t i) const { return {x[i], y[i], z[i]}; }
};

class EJECTA_API ParticleStore {
 public:
  ParticleStore();
  ~ParticleStore();
  ParticleStore(const ParticleStore&) = delete;
  ParticleStore& operator=(const ParticleStore&) = delete;
  ParticleStore(ParticleStore&&) noexcept;
  ParticleStore& operator=(ParticleStore&&) noexcept;

  // Declares a field (idempotent for an identical spec; a conflicting spec throws). A field
  // declared after allocation is allocated at once, zero-filled.
  void declare(const FieldSpec& spec);
  bool has(std::string_view name) const;
  bool has(const FieldSpec& spec) const { return has(spec.name); }
  const FieldSpec& spec(std::string_view name) const;
  std::vector<FieldSpec> fields() const;  // in declaration order

  // Number of particles; resize keeps existing values and zero-fills new ones.
  std::size_t size() const { return n_; }
  void resize(std::size_t n);
  // Changes whenever spans may have moved: a resize, a field declared after allocation. Never 0,
  // and unique across every store of the process (a number a component saw before also names the
  // store it came from). permute() keeps it.
  std::uint64_t layout_version() const { return layout_version_; }

  // Typed access: the span type follows from the declaration. Throws RuntimeError when the field
  // was never declared. One lookup per call: resolve once per layout (FieldCache).
  std::span<double> get(const Field<double>& f) { return real(f.name); }
  std::span<const double> get(const Field<double>& f) const { return real(f.name); }
  Vec3Span get(const Field<Vec3>& f) { return vec3(f.name); }
  ConstVec3Span get(const Field<Vec3>& f) const { return vec3(f.name); }
  std::span<std::int64_t> get(const Field<std::int64_t>& f) { return integer(f.name); }
  std::span<const std::int64_t> get(const Field<std::int64_t>& f) const { return integer(f.name); }

  // By name, for generic code (the type is checked at run time).
  std::span<double> real(std::string_view name);
  std::span<const double> real(std::string_view name) const;
  Vec3Span vec3(std::string_view name);
  ConstVec3Span vec3(std::string_view name) const;
  std::span<std::int64_t> integer(std::string_view name);
  std::span<const std::int64_t> integer(std::string_view name) const;
  // Component c (0..components-1) of any double-valued field: for writers and tensors.
  std::span<double> component(std::string_view name, int c);
  std::span<const double> component(std::string_view name, int c) const;

  // Applies new_index -> old_index to every field, in place (a Morton order: the scheduler
  // re-sorts the store into the one octree's order at step boundaries, run.morton_resort).
  void permute(const std::vector<std::size_t>& order);

  // Bytes held by allocated fields (for the run manifest).
  std::size_t bytes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::size_t n_ = 0;
  std::uint64_t layout_version_ = 0;
};

// A component's spans, resolved once per store layout. `Views` is the component's struct of
// spans, with a member bind(store, args...) that fills them from store.get(...) (bind(const
// ParticleStore&, ...) for a component that only reads: const spans). get(store, args...) calls
// it on first use and whenever the store's layout_version() differs from the one it bound (a
// resize, a late declaration, another store), and otherwise returns the spans it holds: one
// comparison, no lookup. `args` (the component's options, say) are read only when it binds, so
// pass the same ones every time; reset() makes the next get() bind again.
//
//   struct Fields {
//     sdk::ConstVec3Span x;
//     std::span<double> rho;
//     void bind(sdk::ParticleStore& s) { x = s.get(sdk::field::position); rho = s.get(sdk::field::density); }
//   };
//   sdk::FieldCache<Fields> fields_;
//   void compute(sdk::ParticleStore& store, const sdk::StepInfo&) override {
//     const Fields& f = fields_.get(store);  // bound in the first step and after a resize
//     ...
//   }
template <class Views>
class FieldCache {
 public:
  template <class Store, class... Args>
    requires std::same_as<std::remove_const_t<Store>, ParticleStore>
  const Views& get(Store& store, const Args&... args) {
    if (version_ != store.layout_version()) {
      version_ = 0;  // a bind() that throws leaves nothing bound
      views_ = Views{};
      views_.bind(store, args...);
      version_ = store.layout_version();
    }
    return views_;
  }
  void reset() { version_ = 0; }

 private:
  Views views_{};
  std::uint64_t version_ = 0;  // 0: not bound (no store has layout version 0)
};

}  // namespace ejecta::sdk
