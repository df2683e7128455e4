#pragma once
// The I/O bus: the scheduler and components publish events; sinks (snapshots, diagnostics,
// checkpoints, progress, manifest) subscribe. Synchronous and single-threaded: a handler runs
// on the publishing thread, in subscription order.
#include <functional>
#include <typeindex>
#include <unordered_map>
#include <vector>

namespace ejecta::io {

class EventBus {
 public:
  template <class Event>
  void subscribe(std::function<void(const Event&)> handler) {
    handlers_[std::type_index(typeid(Event))].push_back(
        [h = std::move(handler)](const void* e) { h(*static_cast<const Event*>(e)); });
  }
  template <class Event>
  void publish(const Event& event) const {
    auto it = handlers_.find(std::type_index(typeid(Event)));
    if (it == handlers_.end()) return;
    for (const auto& h : it->second) h(&event);
  }

 private:
  std::unordered_map<std::type_index, std::vector<std::function<void(const void*)>>> handlers_;
};

}  // namespace ejecta::io
