#pragma once
// The plugin ABI: version numbers and the build fingerprint a plugin carries, checked by the
// loader before anything in the plugin runs. A mismatch is refused with both sides printed.
#include <cstdint>

#include "ejecta/sdk/sdk_build.hpp"

// Raise the major version for any incompatible change of the SDK headers' classes; the minor
// version for additions that old plugins do not see. 2.0: Component::check_fields joined the
// base class's virtual functions (every component's vtable changed) and the Hydro kind.
// 3.0: Gravity::bind (the softening law from the core), sdk::Softening, the core octree.
// 4.0: Analysis::analyse takes an AnalysisContext and returns an AnalysisResult (tables,
// warnings); begin/save/restore/value_names; SceneInfo names the target body.
// 5.0: ParamValue gains std::vector<double> (ParamType::real_list); the kinds "scaling"
// (OutcomeModel) and "size-distribution" (SizeDistribution).
// 6.0: ParameterSchema holds rules between keys (ParamRule) and ParamSpec a finite flag, so the
// schema a plugin registers has another layout; sdk::Declarations; Softening takes
// SofteningOptions (softening_declarations() replaces add_softening_parameters); typed field
// declarations (sdk::Field<T>, ParticleStore::get, FieldCache, GravityFields) and
// Softening::fill from a span of smoothing lengths; ComponentInfo::check_scene (SceneChoices).
// 7.0: individual time steps: StepInfo names the active particles, Gravity and Hydro say
// whether they compute for a subset (computes_subsets), TimestepCriterion::vote_each gives one
// step per particle, Hydro::neighbours exposes the last lists (the time-bin limiter).
// 8.0: one spatial index: StepInfo carries the simulation's octree (StepInfo::tree), Octree
// counts its builds (build_id, builds), sdk::TreeNeighbours searches it.
#define EJECTA_ABI_MAJOR 8
#define EJECTA_ABI_MINOR 0

#define EJECTA_STR2_(x) #x
#define EJECTA_STR_(x) EJECTA_STR2_(x)

#if defined(__clang__)
#define EJECTA_FP_COMPILER_ "clang-" EJECTA_STR_(__clang_major__)
#elif defined(__GNUC__)
#define EJECTA_FP_COMPILER_ "gcc-" EJECTA_STR_(__GNUC__)
#else
#define EJECTA_FP_COMPILER_ "unknown-compiler"
#endif

#if defined(_GLIBCXX_USE_CXX11_ABI)
#define EJECTA_FP_STDLIB_ "libstdc++-cxx11abi" EJECTA_STR_(_GLIBCXX_USE_CXX11_ABI)
#elif defined(_LIBCPP_VERSION)
#define EJECTA_FP_STDLIB_ "libc++"
#else
#define EJECTA_FP_STDLIB_ "unknown-stdlib"
#endif

#if defined(__SANITIZE_ADDRESS__)
#define EJECTA_FP_SAN_ "|asan"
#else
#define EJECTA_FP_SAN_ ""
#endif

// Compiler family and major version, C++ standard library ABI, sanitizer, SDK header hash.
#define EJECTA_BUILD_FINGERPRINT \
  EJECTA_FP_COMPILER_ "|" EJECTA_FP_STDLIB_ EJECTA_FP_SAN_ "|sdk-" EJECTA_SDK_HASH
