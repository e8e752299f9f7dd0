// What a sweep file holds, read back for `tailsweep info`: root attributes,
// groups, grid sizes, job counts by status and provenance, read by the
// record schema (schema.hpp): the variables it lists that the file lacks.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace tailsweep::outputs {

struct FileInfo {
  std::map<std::string, std::string> attributes;        ///< root attributes (title, source, run_status, ...)
  std::vector<std::string> groups;                      ///< in creation order
  std::size_t designs = 0, pitches = 0, airspeeds = 0;  ///< static grid (0 without one)
  std::size_t cases = 0, samples = 0;                   ///< transition cases, trajectory samples
  bool boundary_only = false;                           ///< /static holds the envelope without the grid
  std::map<std::string, std::int64_t> trim_counts;      ///< static points by status (none when boundary_only)
  std::map<std::string, std::int64_t> case_counts;      ///< transition cases by status
  std::map<std::string, std::string> provenance;        ///< scalar provenance entries, as text
  std::vector<std::string> missing;                     ///< variables of this build's schema the file's groups lack
  bool complete() const;                                ///< run_status == "complete"
};

/// Reads the summary of a sweep file. Throws outputs::Error if it is not an
/// HDF5 file (for example a file left by a killed writer) or lacks the
/// root attributes of this layout, std::runtime_error naming what is missing.
FileInfo read_file_info(const std::string& path);

/// The finished jobs of a sweep file (/provenance/job_records), in the
/// journal's encoding; empty for a file without them (an older layout).
/// Throws as read_file_info.
std::vector<unsigned char> read_job_records(const std::string& path);

}  // namespace tailsweep::outputs
