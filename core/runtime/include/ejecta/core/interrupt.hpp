#pragma once
// Signals that ask a run to stop (SIGINT, SIGTERM, SIGHUP): the first sets a flag that the
// scheduler reads at the end of each step (with individual steps, of each block, where every
// particle is synchronised); it then writes a checkpoint and ends the run as "interrupted". A
// second signal takes the default action at once (the process ends; every file under its final
// name is whole, as after SIGKILL: they are written under temporary names and renamed).
#include <string>

#include "ejecta/sdk/error.hpp"

namespace ejecta::core {

// Installs the handlers (the `ejecta run` command does; library users and tests that do not
// call it are never interrupted).
void install_stop_handlers();
// 0, or the first signal received since install_stop_handlers().
int stop_signal();
// "SIGTERM" and so on.
std::string signal_name(int signal);

// Thrown where a run cannot stop cleanly at a step boundary (a settling run: its state is not
// the main run's, so there is nothing to continue from).
class RunInterrupted : public sdk::RuntimeError {
 public:
  RunInterrupted(int signal, const std::string& what) : sdk::RuntimeError(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

}  // namespace ejecta::core
