// Provenance of a run (run_info.hpp).
#include "run_info.hpp"

#include <unistd.h>

#include <ctime>

#include "build_info.hpp"

namespace tailsweep::jobs::internal {
namespace {

std::string host_name() {
  char buf[256] = {0};
  return ::gethostname(buf, sizeof buf - 1) == 0 ? buf : "unknown";
}

}  // namespace

std::string iso_utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

outputs::DesignTable output_designs(const Spec& spec) {
  outputs::DesignTable t;
  t.count = spec.design_count();
  for (std::size_t k = 0; k < spec.designs.parameters.size(); ++k) {
    t.names.emplace_back(spec.designs.parameters[k]->key);
    t.units.emplace_back(spec.designs.parameters[k]->unit);
    t.values.push_back(spec.designs.values[k]);
  }
  return t;
}

outputs::RunInfo run_info(const Spec& spec, const Tally& tally, const std::string& started, double wall_s,
                          int threads, bool complete) {
  outputs::RunInfo info;
  info.title = spec.title;
  info.source = std::string("tailsweep ") + build::kVersion + " (" + build::kGitSha + ")";
  info.spec_json = spec.source.dump(2);
  info.vehicle_json = model::vehicle_to_json(spec.base_vehicle).dump(2);
  info.build = std::string(build::kCompiler) + "; " + build::kFlags;
  info.host = host_name();
  info.started = started;
  info.finished = iso_utc_now();
  info.seed = spec.seed;
  info.threads = threads;
  info.wall_s = wall_s;
  info.job_counts = tally.point_counts();
  for (const auto& [status, n] : tally.case_counts()) info.job_counts["transition_" + status] = n;
  info.complete = complete;
  info.failures = tally.failures();
  return info;
}

}  // namespace tailsweep::jobs::internal
