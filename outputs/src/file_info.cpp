// Reading a sweep file's summary.
#include "tailsweep/outputs/file_info.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "tailsweep/outputs/h5.hpp"
#include "static_group.hpp"
#include "tailsweep/outputs/schema.hpp"

namespace tailsweep::outputs {
namespace {

/// Counts of each flag meaning in the int8 `status` variable of `group`.
std::map<std::string, std::int64_t> status_counts(hid_t group) {
  const Handle status = open_dataset(group, "status");
  const std::vector<int> values = read_dataset<int>(status.id());
  const std::vector<int> flags = read_attribute<int>(status.id(), "flag_values");
  std::istringstream meanings(read_string_attribute(status.id(), "flag_meanings"));
  std::map<std::string, std::int64_t> counts;
  for (int flag : flags) {
    std::string name;
    meanings >> name;
    const auto n = std::count(values.begin(), values.end(), flag);
    if (n > 0) counts[name] = n;
  }
  return counts;
}

/// The name standing for the swept parameters of /designs in the schema.
constexpr std::string_view design_parameter_name = "{parameter}";

std::size_t extent(hid_t group, const char* name) { return dataset_dims(open_dataset(group, name).id()).at(0); }

}  // namespace

bool FileInfo::complete() const {
  const auto it = attributes.find("run_status");
  return it != attributes.end() && it->second == "complete";
}

FileInfo read_file_info(const std::string& path) {
  internal::silence_automatic_printing();
  if (H5Fis_hdf5(path.c_str()) <= 0) throw std::runtime_error("'" + path + "' is not an HDF5 file");
  const Handle file = open_file(path);
  FileInfo info;
  for (const char* key : {"title", "source", "format_version", "created", "run_status"}) {
    if (!has_attribute(file.id(), key))
      throw std::runtime_error("'" + path + "' lacks the root attribute '" + key + "': not a tailsweep file");
    info.attributes[key] = read_string_attribute(file.id(), key);
  }
  for (const char* key : {"spec_hash", "shard"})
    if (has_attribute(file.id(), key)) info.attributes[key] = read_string_attribute(file.id(), key);
  if (has_attribute(file.id(), "result_version"))
    info.attributes["result_version"] = std::to_string(read_attribute<std::int64_t>(file.id(), "result_version").at(0));
  info.groups = link_names(file.id());
  const auto has = [&](std::string_view g) { return std::find(info.groups.begin(), info.groups.end(), g) != info.groups.end(); };
  // What each group of the schema holds: its dimensions' extents, the
  // counts of its status flags, the variables of the schema it lacks.
  std::map<std::string, std::size_t> extents;
  if (has("static")) {
    const Handle g = open_group(file.id(), "static");
    info.boundary_only = has_attribute(g.id(), internal::kStaticOutput) &&
                         read_string_attribute(g.id(), internal::kStaticOutput) == "boundary";
  }
  for (const VariableSchema& v : schema()) {
    if (!has(v.group) || (v.grid && info.boundary_only)) continue;
    const Handle g = open_group(file.id(), std::string(v.group));
    const std::string name(v.name);
    if (!H5Lexists(g.id(), name.c_str(), H5P_DEFAULT)) {
      if (name != design_parameter_name) info.missing.push_back("/" + std::string(v.group) + "/" + name);
      continue;
    }
    if (v.coordinate) extents[std::string(v.group) + "/" + name] = extent(g.id(), name.c_str());
    if (name == "status" && !v.flags.empty()) {
      (v.group == "static" ? info.trim_counts : info.case_counts) = status_counts(g.id());
    }
  }
  const auto size = [&](const char* key) { return extents.count(key) ? extents[key] : 0; };
  if (has("static")) {
    info.designs = size("static/design");
    info.pitches = size("static/pitch");
    info.airspeeds = size("static/airspeed");
  }
  info.cases = size("transitions/case");
  info.samples = size("trajectories/obs");
  if (has("provenance")) {
    const Handle g = open_group(file.id(), "provenance");
    for (const std::string& name : link_names(g.id())) {
      if (name == "spec_json" || name == "vehicle_json" || name == "failure") continue;
      const Handle d = open_dataset(g.id(), name);
      if (name == "job_records") {
        info.provenance[name] = std::to_string(dataset_dims(d.id()).at(0)) + " bytes";
        continue;
      }
      if (name == "failure_message") {  // one text per failed static job
        const std::vector<std::string> texts = read_string_array(d.id());
        info.provenance["failed static jobs"] =
            std::to_string(texts.size()) + (texts.empty() ? "" : " (first: " + texts.front() + ")");
        continue;
      }
      const Handle type = make_handle("H5Dget_type", H5Dget_type, d.id());
      if (H5Tget_class(type.id()) == H5T_STRING) {
        info.provenance[name] = read_string_dataset(d.id());
      } else {
        std::ostringstream text;
        text << read_dataset<double>(d.id()).at(0);
        info.provenance[name] = text.str();
      }
    }
  }
  return info;
}

std::vector<unsigned char> read_job_records(const std::string& path) {
  internal::silence_automatic_printing();
  if (H5Fis_hdf5(path.c_str()) <= 0) throw std::runtime_error("'" + path + "' is not an HDF5 file");
  const Handle file = open_file(path);
  if (!H5Lexists(file.id(), "provenance", H5P_DEFAULT)) return {};
  const Handle g = open_group(file.id(), "provenance");
  if (!H5Lexists(g.id(), "job_records", H5P_DEFAULT)) return {};
  const std::vector<std::uint8_t> bytes = read_dataset<std::uint8_t>(open_dataset(g.id(), "job_records").id());
  return {bytes.begin(), bytes.end()};
}

}  // namespace tailsweep::outputs
