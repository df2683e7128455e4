#include "ejecta/core/registry.hpp"

#include <algorithm>

#include "ejecta/core/suggest.hpp"

namespace ejecta::core {

namespace {
std::string origin(const std::shared_ptr<const LoadedLibrary>& lib) {
  return lib ? "'" + lib->path.string() + "'" : "the core";
}
}  // namespace

Registry::~Registry() {
  // Factories first (they may hold code from a library), libraries last.
  for (auto& e : entries_) e->factory = nullptr;
  entries_.clear();
}

void Registry::add_component(sdk::ComponentInfo info, sdk::ComponentFactory factory) {
  if (info.kind.empty() || info.name.empty())
    throw sdk::InputError("a component was registered with an empty kind or name");
  if (!factory)
    throw sdk::InputError("component " + qualified(info.kind, info.name) + " has no factory");
  if (const RegistryEntry* old = find(info.kind, info.name))
    throw sdk::InputError("component " + qualified(info.kind, info.name) +
                          " is registered twice: by " + origin(old->library) + " and by " +
                          origin(current_));
  auto e = std::make_unique<RegistryEntry>();
  e->library = current_;
  e->info = std::move(info);
  e->factory = std::move(factory);
  entries_.push_back(std::move(e));
}

const RegistryEntry* Registry::find(std::string_view kind, std::string_view name) const {
  for (const auto& e : entries_)
    if (e->info.kind == kind && e->info.name == name) return e.get();
  return nullptr;
}

const RegistryEntry& Registry::require(std::string_view kind, std::string_view name) const {
  if (const RegistryEntry* e = find(kind, name)) return *e;
  const std::string k(kind);
  const std::string msg = unknown_name(k, name, names(kind), "no " + k + " components are loaded");
  throw sdk::InputError(msg);
}

std::vector<std::string> Registry::names(std::string_view kind) const {
  std::vector<std::string> out;
  for (const auto& e : entries_)
    if (e->info.kind == kind) out.push_back(e->info.name);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<const RegistryEntry*> Registry::entries() const {
  std::vector<const RegistryEntry*> out;
  for (const auto& e : entries_) out.push_back(e.get());
  std::sort(out.begin(), out.end(), [](const RegistryEntry* a, const RegistryEntry* b) {
    return std::tie(a->info.kind, a->info.name) < std::tie(b->info.kind, b->info.name);
  });
  return out;
}

void Registry::remove_library(const LoadedLibrary* library) {
  std::erase_if(entries_, [&](const auto& e) { return e->library.get() == library; });
}

}  // namespace ejecta::core
