#include <chrono>
#include <cstdio>
#include <unistd.h>

#include "ejecta/core/io/sinks.hpp"
#include "ejecta/core/simulation.hpp"

namespace ejecta::io {

namespace {
std::string clock_text(double seconds) {
  if (!(seconds >= 0) || seconds > 1e8) return "--:--:--";
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return buf;
}
}  // namespace

ProgressSink::ProgressSink(core::Simulation& sim, bool enabled)
    : sim_(sim), enabled_(enabled), tty_(::isatty(STDOUT_FILENO) != 0) {
  if (!enabled_) return;
  const double interval = sim_.scenario().output.real("progress_interval");
  const double end_time = sim_.scenario().run.real("end_time");
  sim_.bus().subscribe<core::StepEnded>([this, interval, end_time](const core::StepEnded& e) {
    if (start_time_ < 0) start_time_ = e.step.time;  // where this process started (a restart)
    if (e.step.step == 0 || e.wall_seconds - last_print_ < interval) return;
    last_print_ = e.wall_seconds;
    const double frac = e.step.time / end_time;
    // Simulated time per wall second since this process started, not per step: with time bins
    // the steps are of every length, and the time still to go is what the user waits for.
    const double done = e.step.time - start_time_;
    const double eta = done > 0 ? e.wall_seconds * (end_time - e.step.time) / done : -1.0;
    char bins[64] = "";
    if (e.bin_max > 0)
      std::snprintf(bins, sizeof bins, "  active %lld, bins %d-%d", static_cast<long long>(e.active), e.bin_min,
                    e.bin_max);
    std::printf("%sstep %lld  t = %.4g s (%5.1f%%)  dt = %.3g s [%s]%s  elapsed %s  ETA %s%s",
                tty_ ? "\r\033[K" : "", static_cast<long long>(e.step.step), e.step.time, 100.0 * frac,
                e.step.dt, e.limited_by.c_str(), bins, clock_text(e.wall_seconds).c_str(), clock_text(eta).c_str(),
                tty_ ? "" : "\n");
    std::fflush(stdout);
  });
  sim_.bus().subscribe<core::RunEnded>([this](const core::RunEnded&) {
    if (tty_ && last_print_ > -1e300) std::printf("\n");  // end the line rewritten in place
    std::fflush(stdout);
  });
}

}  // namespace ejecta::io
