#include <gtest/gtest.h>

#include <concepts>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <type_traits>
#include <utility>

#include "ejecta/sdk/error.hpp"
#include "ejecta/sdk/particles.hpp"

using namespace ejecta::sdk;

TEST(ParticleStore, AllocatesOnlyDeclaredFields) {
  ParticleStore s;
  s.declare(field::position);
  s.declare(field::mass);
  s.resize(10);
  EXPECT_TRUE(s.has("position"));
  EXPECT_FALSE(s.has("potential"));
  EXPECT_EQ(s.bytes(), 10 * 4 * sizeof(double));
  EXPECT_THROW(s.real("potential"), RuntimeError);
}

TEST(ParticleStore, Vec3FieldsAreThreeContiguousArrays) {
  ParticleStore s;
  s.declare(field::position);
  s.resize(4);
  auto x = s.vec3("position");
  for (std::size_t i = 0; i < 4; ++i) x.set(i, {double(i), 10.0 + i, 20.0 + i});
  EXPECT_EQ(x.y, x.x + 4);
  EXPECT_EQ(x.z, x.x + 8);
  EXPECT_EQ(s.component("position", 1)[2], 12.0);
  EXPECT_EQ(x[3], Eigen::Vector3d(3, 13, 23));
}

TEST(ParticleStore, ResizeKeepsValuesAndZeroFills) {
  ParticleStore s;
  s.declare(field::velocity);
  s.declare(field::id);
  s.resize(2);
  s.vec3("velocity").set(1, {1, 2, 3});
  s.integer("id")[1] = 7;
  const auto v0 = s.layout_version();
  s.resize(5);
  EXPECT_GT(s.layout_version(), v0);
  EXPECT_EQ(s.vec3("velocity")[1], Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(s.vec3("velocity")[4], Eigen::Vector3d::Zero());
  EXPECT_EQ(s.integer("id")[1], 7);
  EXPECT_EQ(s.integer("id")[4], 0);
}

TEST(ParticleStore, LateDeclarationIsAllocatedAndZeroed) {
  ParticleStore s;
  s.declare(field::mass);
  s.resize(3);
  s.declare(field::potential);
  ASSERT_EQ(s.real("potential").size(), 3u);
  EXPECT_EQ(s.real("potential")[2], 0.0);
}

TEST(ParticleStore, DeclarationIsIdempotentButConflictsThrow) {
  ParticleStore s;
  s.declare(field::density);
  EXPECT_NO_THROW(s.declare(field::density));
  FieldSpec other = field::density;
  other.type = FieldType::vec3;
  EXPECT_THROW(s.declare(other), RuntimeError);
  EXPECT_THROW(s.vec3("density"), RuntimeError) << "typed access checks the type";
}

TEST(ParticleStore, PermuteReordersEveryField) {
  ParticleStore s;
  s.declare(field::position);
  s.declare(field::id);
  s.declare(field::mass);
  s.resize(3);
  for (std::size_t i = 0; i < 3; ++i) {
    s.vec3("position").set(i, {double(i), 0, -double(i)});
    s.integer("id")[i] = static_cast<std::int64_t>(i) + 100;
    s.real("mass")[i] = 0.5 * i;
  }
  const double* before = s.real("mass").data();
  s.permute({2, 0, 1});
  EXPECT_EQ(s.real("mass").data(), before) << "spans stay valid";
  EXPECT_EQ(s.integer("id")[0], 102);
  EXPECT_EQ(s.integer("id")[1], 100);
  EXPECT_EQ(s.vec3("position")[0], Eigen::Vector3d(2, 0, -2));
  EXPECT_EQ(s.real("mass")[2], 0.5);
  EXPECT_THROW(s.permute({0, 1}), RuntimeError);
}

// Typed handles: the declaration's element type picks the span type at compile time, so a vec3
// field read as a real one (or a real as an integer) does not compile.
template <class Store, class F>
concept readable_as_reals = requires(Store& s, const F& f) {
  { s.get(f) } -> std::convertible_to<std::span<double>>;
};
template <class Store, class F>
concept readable_as_integers = requires(Store& s, const F& f) {
  { s.get(f) } -> std::convertible_to<std::span<std::int64_t>>;
};
static_assert(std::is_same_v<decltype(std::declval<ParticleStore&>().get(field::density)), std::span<double>>);
static_assert(std::is_same_v<decltype(std::declval<ParticleStore&>().get(field::position)), Vec3Span>);
static_assert(std::is_same_v<decltype(std::declval<ParticleStore&>().get(field::id)), std::span<std::int64_t>>);
static_assert(std::is_same_v<decltype(std::declval<const ParticleStore&>().get(field::density)), std::span<const double>>);
static_assert(std::is_same_v<decltype(std::declval<const ParticleStore&>().get(field::position)), ConstVec3Span>);
static_assert(readable_as_reals<ParticleStore, Field<double>>);
static_assert(!readable_as_reals<ParticleStore, Field<Vec3>>, "a vec3 field is not a std::span<double>");
static_assert(!readable_as_reals<ParticleStore, Field<std::int64_t>>);
static_assert(!readable_as_integers<ParticleStore, Field<double>>);
static_assert(!readable_as_reals<const ParticleStore, Field<double>>, "a const store gives const spans");
static_assert(!std::is_convertible_v<const Field<Vec3>&, const Field<double>&>, "no conversion between field types");
template <class Store, class F>
concept typed_access = requires(Store& s, const F& f) { s.get(f); };
static_assert(typed_access<ParticleStore, Field<double>>);
static_assert(!typed_access<ParticleStore, FieldSpec>, "an untyped FieldSpec has no typed access: real(name) and friends");

namespace {
// A store of n particles with position, mass and id.
ParticleStore store_of(std::size_t n) {
  ParticleStore s;
  for (const FieldSpec* f : std::initializer_list<const FieldSpec*>{&field::position, &field::mass, &field::id})
    s.declare(*f);
  s.resize(n);
  return s;
}
}  // namespace

TEST(ParticleStore, TypedHandlesReturnTheFieldsSpans) {
  ParticleStore s = store_of(4);
  EXPECT_EQ(field::position.type, FieldType::vec3);
  EXPECT_EQ(field::mass.type, FieldType::real);
  EXPECT_EQ(field::id.type, FieldType::integer);
  const std::span<double> m = s.get(field::mass);
  EXPECT_EQ(m.data(), s.real("mass").data());
  EXPECT_EQ(m.size(), 4u);
  const Vec3Span x = s.get(field::position);
  EXPECT_EQ(x.x, s.vec3("position").x);
  EXPECT_EQ(x.z, s.vec3("position").z);
  EXPECT_EQ(x.n, 4u);
  EXPECT_EQ(s.get(field::id).data(), s.integer("id").data());
  const ParticleStore& cs = s;
  EXPECT_EQ(cs.get(field::mass).data(), m.data());
  EXPECT_TRUE(s.has(field::mass));
  EXPECT_FALSE(s.has(field::density));
  EXPECT_THROW(s.get(field::density), RuntimeError) << "an undeclared field";
  // A component's own declaration with the right name but the wrong type fails at run time.
  const Field<double> position_as_real{"position", dim::length, "", ""};
  EXPECT_THROW(s.get(position_as_real), RuntimeError);
}

TEST(ParticleStore, TypedHandlesSurvivePermute) {
  ParticleStore s = store_of(3);
  const Vec3Span x = s.get(field::position);
  const std::span<double> m = s.get(field::mass);
  const std::span<std::int64_t> id = s.get(field::id);
  for (std::size_t i = 0; i < 3; ++i) {
    x.set(i, {double(i), 1, 2});
    m[i] = 10.0 + i;
    id[i] = static_cast<std::int64_t>(i);
  }
  const auto version = s.layout_version();
  s.permute({2, 0, 1});
  EXPECT_EQ(s.layout_version(), version) << "a permute keeps the layout";
  EXPECT_EQ(s.get(field::position).x, x.x);
  EXPECT_EQ(s.get(field::mass).data(), m.data());
  EXPECT_EQ(s.get(field::id).data(), id.data()) << "integer fields are permuted in place too";
  EXPECT_EQ(x[0], Eigen::Vector3d(2, 1, 2));
  EXPECT_EQ(m[0], 12.0);
  EXPECT_EQ(id[0], 2);
  EXPECT_EQ(id[1], 0);
}

namespace {
int binds = 0;
struct MassAndPosition {
  std::span<const double> m;
  ConstVec3Span x;
  void bind(const ParticleStore& s) {
    ++binds;
    m = s.get(field::mass);
    x = s.get(field::position);
  }
};
struct Scaled {
  std::span<double> m;
  double factor = 0;
  void bind(ParticleStore& s, double f) {
    ++binds;
    m = s.get(field::mass);
    factor = f;
  }
};
}  // namespace

TEST(ParticleStore, FieldCacheBindsOncePerLayout) {
  ParticleStore s = store_of(3);
  binds = 0;
  FieldCache<MassAndPosition> cache;
  const MassAndPosition& a = cache.get(s);
  EXPECT_EQ(binds, 1);
  EXPECT_EQ(a.m.data(), s.real("mass").data());
  cache.get(s);
  cache.get(std::as_const(s));
  EXPECT_EQ(binds, 1) << "no lookup while the layout stays";
  s.permute({1, 2, 0});
  cache.get(s);
  EXPECT_EQ(binds, 1) << "a permute keeps the spans";

  s.resize(1000);  // moves the arrays
  const MassAndPosition& b = cache.get(s);
  EXPECT_EQ(binds, 2) << "a resize binds again";
  EXPECT_EQ(b.m.size(), 1000u);
  EXPECT_EQ(b.m.data(), s.real("mass").data());
  EXPECT_EQ(b.x.x, s.vec3("position").x);

  s.declare(field::potential);  // a late declaration changes the layout too
  cache.get(s);
  EXPECT_EQ(binds, 3);
  cache.reset();
  cache.get(s);
  EXPECT_EQ(binds, 4) << "reset() binds again";

  // Another store has its own layout version.
  ParticleStore t = store_of(1000);
  EXPECT_NE(t.layout_version(), s.layout_version());
  EXPECT_EQ(cache.get(t).m.data(), t.real("mass").data());
  EXPECT_EQ(binds, 5);

  // Arguments reach bind().
  FieldCache<Scaled> scaled;
  EXPECT_EQ(scaled.get(s, 2.5).factor, 2.5);
  EXPECT_EQ(scaled.get(s, 2.5).m.data(), s.real("mass").data());
  EXPECT_EQ(binds, 6);
}

TEST(ParticleStore, FieldCacheThatFailsToBindTriesAgain) {
  ParticleStore s;
  s.declare(field::mass);
  s.resize(2);
  FieldCache<MassAndPosition> cache;
  EXPECT_THROW(cache.get(s), RuntimeError) << "position was never declared";
  EXPECT_THROW(cache.get(s), RuntimeError) << "nothing half-bound is handed out";
  s.declare(field::position);
  EXPECT_EQ(cache.get(s).x.n, 2u);
}

TEST(ParticleStore, LayoutVersionsAreUniqueAcrossStores) {
  ParticleStore a, b;
  EXPECT_NE(a.layout_version(), 0u);
  EXPECT_NE(a.layout_version(), b.layout_version());
  a.declare(field::mass);
  b.declare(field::mass);
  EXPECT_NE(a.layout_version(), b.layout_version());
}
