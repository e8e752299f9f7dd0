// /provenance and the root attributes (provenance.hpp).
#include "provenance.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include "chunk_codec.hpp"
#include "tailsweep/outputs/internal/task_edges.hpp"
#include "tailsweep/outputs/schema.hpp"
#include "variables.hpp"

namespace tailsweep::outputs::internal {
namespace {

constexpr std::string_view kReferences =
    "Zhong J., Wang C. (2021): Transition characteristics for a small tail-sitter unmanned aerial vehicle, "
    "Chinese Journal of Aeronautics 34(10). Model: docs/model.md of tailsweep.";

/// Creates the scalar variable `name` with its units and long name.
template <Numeric T>
void write_scalar_variable(hid_t group, const std::string& name, T value, const Metadata& metadata) {
  Handle variable = write_scalar_dataset<T>(group, name, value);
  set_attribute(variable.id(), "units", metadata.units);
  set_attribute(variable.id(), "long_name", metadata.long_name);
}

/// Creates the scalar string variable `name` (text has no units).
void write_text_variable(hid_t group, const std::string& name, std::string_view text,
                         std::string_view long_name) {
  Handle variable = write_string_dataset(group, name, text);
  set_attribute(variable.id(), "long_name", long_name);
}

/// The dataset `job_records` of `bytes`, deflated at level 4. It is the one
/// large dataset a run writes at its end, and grows with the sweep (5.8 MB
/// on static-vs-dynamic, 78 ms to deflate in one thread): its chunks are
/// deflated in parallel on `threads` threads, kBatch at a time, and stored
/// as they are (H5Dwrite_chunk), as HDF5's filters would.
Handle write_job_records(hid_t group, const std::vector<std::uint8_t>& bytes, int threads) {
  constexpr std::size_t kBatch = 64;  // chunks held deflated at once (at most 16 MiB)
  const hsize_t size = bytes.size();
  DatasetOptions options;
  options.deflate_level = 4;
  if (size > 0) options.chunk_dims = chunk_dims_for({&size, 1}, {&size, 1}, 1);
  Handle records = create_dataset<std::uint8_t>(group, "job_records", {&size, 1}, std::nullopt, options);
  if (size == 0) return records;
  const std::size_t chunk = options.chunk_dims[0], count = (bytes.size() + chunk - 1) / chunk;
  std::vector<std::vector<unsigned char>> encoded(std::min(count, kBatch));
  tbb::task_arena arena(std::max(threads, 1));
  for (std::size_t first = 0; first < count; first += kBatch) {
    const std::size_t last = std::min(count, first + kBatch);
    TaskEdges edges;
    arena.execute([&] {
      tbb::parallel_for(first, last, edges.body([&](std::size_t k) {
        const std::size_t begin = k * chunk, n = std::min(chunk, bytes.size() - begin);
        if (n == chunk) {
          encoded[k - first] = shuffle_deflate({bytes.data() + begin, chunk}, 1, options.deflate_level);
          return;
        }
        // The last chunk, padded: its tail lies outside the dataset and is never read.
        std::vector<unsigned char> raw(chunk, 0);
        std::copy_n(bytes.begin() + static_cast<std::ptrdiff_t>(begin), n, raw.begin());
        encoded[k - first] = shuffle_deflate(raw, 1, options.deflate_level);
      }));
    });
    edges.joined();
    for (std::size_t k = first; k < last; ++k) {
      const hsize_t offset = k * chunk;
      write_chunk(records.id(), {&offset, 1}, encoded[k - first]);
    }
  }
  return records;
}

}  // namespace

void validate_run_info(const RunInfo& info) {
  for (const auto& [status, count] : info.job_counts) {
    if (!is_valid_name(status)) {
      throw std::invalid_argument("RunInfo.job_counts: status \"" + status +
                                  "\" must be non-empty and without '/'");
    }
  }
}

void write_provenance(hid_t group, const RunInfo& info) {
  write_text_variable(group, "spec_json", info.spec_json, "sweep specification as run (JSON)");
  write_text_variable(group, "vehicle_json", info.vehicle_json,
                      "base vehicle, keys of docs/model.md section 7 (JSON)");
  write_text_variable(group, "build", info.build, "compiler and flags of the build");
  write_text_variable(group, "host", info.host, "host that ran the sweep");
  // Counts and times are scalar variables rather than attributes, so that
  // xarray shows them with their units next to the texts.
  write_scalar_variable<std::int32_t>(group, "threads", info.threads, {"1", "worker threads"});
  write_scalar_variable<std::int32_t>(group, "ranks", info.ranks, {"1", "MPI ranks"});
  write_text_variable(group, "started", info.started, "start of the run, ISO 8601 UTC");
  write_text_variable(group, "finished", info.finished, "end of the run, ISO 8601 UTC");
  write_scalar_variable<double>(group, "wall_s", info.wall_s, {"s", "wall-clock time of the run"});
  write_scalar_variable<std::int64_t>(group, "jobs_reused", info.jobs_reused,
                                      {"1", "jobs copied from earlier files by identity, not computed"});
  {
    Handle records = write_job_records(group, info.job_records, info.threads);
    set_dimension_scale(records.id(), "job_records");  // its own dimension: netCDF readers need one
    set_attribute(records.id(), "units", "1");
    set_attribute(records.id(), "long_name",
                  "every finished job exactly as computed, in the journal's encoding (read by run --reuse, merge)");
  }
  for (const auto& [status, count] : info.job_counts) {
    const std::string long_name = "number of jobs that ended with status " + status;
    write_scalar_variable<std::int64_t>(group, "jobs_" + status, count, {"1", long_name});
  }
  if (!info.failures.empty()) {
    static constexpr std::array<std::string_view, 1> kFailureDim{"failure"};
    constexpr Field<std::int32_t> kFailure =
        coordinate<std::int32_t>("failure", kFailureDim, {"1", "failed static job, in job order"});
    constexpr Field<Text> kFailureMessage{
        "failure_message", {"", "why a static job failed (design, airspeed: cause)"}, std::nullopt, kFailureDim};
    Handle failure = create_coordinate<std::int32_t>(group, kFailure, indices(info.failures.size()));
    create_text_variable(group, kFailureMessage, info.failures, failure.id());
  }
}

void write_root_attributes(hid_t file, const RunInfo& info, bool has_trajectories) {
  set_attribute(file, "Conventions", "CF-1.8");
  // CF reads featureType at file level only; the static grid is gridded
  // data, not a discrete sampling geometry, so it names the trajectories.
  if (has_trajectories) set_attribute(file, "featureType", "trajectory");
  set_attribute(file, "title", info.title);
  set_attribute(file, "source", info.source);
  set_attribute(file, "references", kReferences);
  set_attribute(file, "history", info.started + " " + info.source + ": sweep run, finished " + info.finished);
  set_attribute(file, "format_version", kFormatVersion);
  set_attribute(file, "created", info.started);
  set_attribute<std::uint64_t>(file, "seed", info.seed);
  set_attribute(file, "run_status", info.complete ? "complete" : "partial");
  set_attribute(file, "spec_hash", info.spec_hash);
  set_attribute<std::uint32_t>(file, "result_version", info.result_version);
  if (!info.shard.empty()) set_attribute(file, "shard", info.shard);
}

}  // namespace tailsweep::outputs::internal
