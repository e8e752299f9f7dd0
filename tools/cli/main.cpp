// The `tailsweep` command line: argument parsing and wiring only.
#include <algorithm>
#include <atomic>
#include <cctype>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "default_spec.hpp"
#include "model_curves.hpp"
#include "python_tool.hpp"
#include "tailsweep/jobs/build.hpp"
#include "tailsweep/jobs/mpi.hpp"
#include "tailsweep/jobs/runner.hpp"
#include "tailsweep/jobs/spec.hpp"
#include "tailsweep/jobs/suggest.hpp"
#include "tailsweep/model/vehicle.hpp"
#include "tailsweep/outputs/file_info.hpp"
#include "tailsweep/outputs/schema.hpp"

namespace {

using namespace tailsweep;

/// Exit status of a usage error (unknown command or option, bad value).
constexpr int kUsageError = 2;

/// Set by SIGINT/SIGTERM/SIGHUP: the run stops taking jobs and saves what
/// finished.
std::atomic<bool> g_stop{false};
extern "C" void request_stop(int) { g_stop.store(true); }

/// The spec file, or the embedded paper-envelope spec when none is given.
jobs::Spec read_spec(const std::string& file, bool allow_large) {
  jobs::SpecOptions o;
  o.allow_large = allow_large;
  if (file.empty()) return jobs::parse_spec(nlohmann::ordered_json::parse(cli::kDefaultSpec), o);
  return jobs::load_spec(file, o);
}

void print_counts(const std::map<std::string, std::int64_t>& counts) {
  for (const auto& [status, n] : counts) std::cout << " " << status << " " << n;
  std::cout << "\n";
}

void print_info(const std::string& path, const outputs::FileInfo& f) {
  std::cout << path << ": " << (f.complete() ? "complete" : "INCOMPLETE (run_status " + f.attributes.at("run_status") + ")")
            << "\n";
  for (const char* key : {"title", "source", "created", "format_version"})
    std::cout << "  " << key << ": " << f.attributes.at(key) << "\n";
  for (const char* key : {"spec_hash", "result_version", "shard"})
    if (f.attributes.count(key)) std::cout << "  " << key << ": " << f.attributes.at(key) << "\n";
  std::cout << "  groups:";
  for (const auto& g : f.groups) std::cout << " /" << g;
  std::cout << "\n";
  if (f.pitches && f.boundary_only) {
    std::cout << "  static: boundary only, " << f.designs << " design(s) x " << f.pitches
              << " pitch rows searched at " << f.airspeeds << " airspeeds (no grid variables)\n";
  } else if (f.pitches) {
    std::cout << "  static: " << f.designs << " design(s) x " << f.pitches << " pitch x " << f.airspeeds
              << " airspeed;";
    print_counts(f.trim_counts);
  }
  if (f.cases) {
    std::cout << "  transitions: " << f.cases << " case(s), " << f.samples << " trajectory samples;";
    print_counts(f.case_counts);
  }
  for (const auto& [key, value] : f.provenance) std::cout << "  provenance " << key << ": " << value << "\n";
  if (!f.missing.empty()) {
    std::cout << "  not in this file (written by another version of the layout):";
    for (const auto& name : f.missing) std::cout << " " << name;
    std::cout << "\n";
  }
}

/// The schema as a table: one line per variable.
void print_schema() {
  std::string_view group;
  for (const outputs::VariableSchema& v : outputs::schema()) {
    if (v.group != group) std::cout << "/" << (group = v.group) << "\n";
    std::cout << "  " << v.name << " " << to_string(v.type) << " [";
    for (std::size_t i = 0; i < v.dims.size(); ++i) std::cout << (i ? ", " : "") << v.dims[i];
    std::cout << "]";
    if (!v.units.empty()) std::cout << " " << v.units;
    std::cout << ": " << v.long_name;
    if (!v.flags.empty()) {
      std::cout << " (flags";
      for (std::string_view f : v.flags) std::cout << " " << f;
      std::cout << ")";
    }
    std::cout << "\n";
  }
}

/// Usage errors CLI11 reports poorly: a mistyped subcommand (CLI11 says "A
/// subcommand is required") and a mistyped option (taken as a positional,
/// e.g. "--thread 2" gives "SPEC: File does not exist: 2"). Returns the
/// message, "" when the command line looks well formed.
std::string misspelt_word(const CLI::App& app, int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return "";
  std::vector<std::string> commands;
  for (const CLI::App* sub : app.get_subcommands({})) commands.push_back(sub->get_name());
  const std::string word = argv[1];
  const CLI::App* sub = nullptr;
  for (const CLI::App* s : app.get_subcommands({}))
    if (s->get_name() == word) sub = s;
  std::string list;
  for (const auto& c : commands) list += (list.empty() ? "" : ", ") + c;
  if (!sub) {
    const std::string best = jobs::nearest(word, commands);
    return "unknown command '" + word + "'" + (best.empty() ? "" : " (did you mean '" + best + "'?)") +
           "; commands: " + list;
  }
  std::vector<std::string> options{"--help"};
  for (const CLI::Option* o : sub->get_options()) {
    for (const auto& n : o->get_lnames()) options.push_back("--" + n);
    for (const auto& n : o->get_snames()) options.push_back("-" + n);
  }
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--") break;
    if (arg.size() < 2 || arg[0] != '-' || std::isdigit(static_cast<unsigned char>(arg[1]))) continue;
    const std::string name = arg.substr(0, arg.find('='));
    if (name == "-h" || std::find(options.begin(), options.end(), name) != options.end()) continue;
    if (name.size() > 2 && name[1] != '-') continue;  // -qo FILE style flag groups: CLI11 checks them
    const std::string best = jobs::nearest(name, options);
    return word + ": unknown option '" + name + "'" + (best.empty() ? "" : " (did you mean '" + best + "'?)") +
           "; see tailsweep " + word + " --help";
  }
  return "";
}

/// One line for users: an HDF5 error stack (outputs::Error) reduced to what
/// failed and its innermost cause, any other message to its first line.
std::string one_line(const std::string& message) {
  const auto stack = message.find(": HDF5 error stack:");
  if (stack == std::string::npos) return message.substr(0, message.find('\n'));
  std::string cause = message.substr(message.rfind('\n') + 1);  // "  func(): what [major; minor]"
  if (const auto call = cause.find("(): "); call != std::string::npos) cause = cause.substr(call + 4);
  if (const auto kind = cause.rfind(" ["); kind != std::string::npos) cause = cause.substr(0, kind);
  return message.substr(0, stack) + ": " + cause;
}

/// Refuses an output that is the spec file itself (--overwrite would
/// replace the spec).
void check_not_spec(const std::string& out, const std::string& spec_file) {
  std::error_code ec;
  if (!spec_file.empty() && std::filesystem::equivalent(out, spec_file, ec))
    throw std::invalid_argument("output '" + out + "' is the spec file itself; give another -o");
}

/// "K/N" (1 <= K <= N) as the 0-based shard; throws naming the option.
jobs::Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  std::size_t used_k = 0, used_n = 0;
  long k = 0, n = 0;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    k = std::stol(text.substr(0, slash), &used_k);
    n = std::stol(text.substr(slash + 1), &used_n);
  } catch (const std::exception&) {
    used_k = 0;
  }
  if (used_k == 0 || used_k != slash || used_n != text.size() - slash - 1 || n < 1 || k < 1 || k > n || n > 1000000)
    throw std::invalid_argument("--shard '" + text + "': give K/N with 1 <= K <= N (shard K of N), e.g. 2/8");
  return {static_cast<std::uint32_t>(k - 1), static_cast<std::uint32_t>(n)};
}

std::string default_output(const std::string& spec_file) {
  const std::string stem = spec_file.empty() ? "paper-envelope" : std::filesystem::path(spec_file).stem().string();
  return "out/" + stem + ".h5";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"tailsweep: static trim envelopes and transition sweeps of a small tail-sitter UAV"};
  app.require_subcommand(1);
  app.set_version_flag("--version", jobs::build_id());

  std::string spec_file, out_file;
  int threads = 0;
  bool overwrite = false, allow_large = false, quiet = false;

  CLI::App* run = app.add_subcommand("run", "run a sweep spec and write its HDF5 file");
  run->add_option("SPEC", spec_file, "sweep spec (JSON); default: the embedded paper envelope")
      ->check(CLI::ExistingFile);
  run->add_option("-o,--output", out_file, "output HDF5 file (default out/<spec name>.h5)");
  run->add_option("--threads", threads, "worker threads (default: all cores)")->check(CLI::Range(1, 4096));
  run->add_flag("--overwrite", overwrite, "replace an existing output file");
  run->add_flag("--allow-large", allow_large, "allow grids of more than 10^8 points");
  run->add_flag("-q,--quiet", quiet, "no progress line");
  std::vector<std::string> reuse_files;
  std::string shard_text;
  run->add_option("--reuse", reuse_files,
                  "earlier sweep file (repeatable): copy every job found there by identity instead of computing it")
      ->check(CLI::ExistingFile);
  run->add_option("--shard", shard_text, "compute only shard K of N (K/N, 1-based; jobs balanced by expected cost)");

  std::string resume_file;
  CLI::App* resume = app.add_subcommand("resume", "finish an interrupted or killed run from its journal");
  resume->add_option("OUT", resume_file, "the output file of the run (OUT.h5)")->required();
  resume->add_option("--threads", threads, "worker threads (default: all cores)")->check(CLI::Range(1, 4096));
  resume->add_flag("-q,--quiet", quiet, "no progress line");

  CLI::App* validate = app.add_subcommand("validate", "check a spec and print its job count");
  validate->add_option("SPEC", spec_file, "sweep spec (JSON)")->required()->check(CLI::ExistingFile);
  validate->add_flag("--allow-large", allow_large, "allow grids of more than 10^8 points");
  validate->add_option("--reuse", reuse_files, "earlier sweep file (repeatable): count the jobs found there")
      ->check(CLI::ExistingFile);

  std::vector<std::string> merge_parts;
  std::string merge_out;
  bool allow_partial = false;
  CLI::App* merge = app.add_subcommand("merge", "assemble the shard files of one spec into the file of a whole run");
  merge->add_option("PARTS", merge_parts, "the shard files (run --shard K/N)")->required()->check(CLI::ExistingFile);
  merge->add_option("-o,--output", merge_out, "output HDF5 file")->required();
  merge->add_option("--threads", threads, "worker threads (default: all cores)")->check(CLI::Range(1, 4096));
  merge->add_flag("--overwrite", overwrite, "replace an existing output file");
  merge->add_flag("--allow-partial", allow_partial,
                  "write what the parts hold when shards are missing, marked partial, for tailsweep resume to finish");
  merge->add_flag("-q,--quiet", quiet, "no progress line");

  std::string info_file;
  CLI::App* info = app.add_subcommand("info", "summarise what a sweep file holds and whether it is complete");
  info->add_option("FILE", info_file, "sweep file (HDF5)")->required()->check(CLI::ExistingFile);

  bool json = false;
  CLI::App* schema = app.add_subcommand("schema", "list every variable the sweep file can hold");
  schema->add_flag("--json", json, "as JSON (groups, variables: name, type, units, dims, fill, flags)");

  std::string vehicle_file;
  bool defaults = false, curves = false;
  CLI::App* vehicle = app.add_subcommand("vehicle", "print or check a vehicle file");
  auto* defaults_flag = vehicle->add_flag("--defaults", defaults, "print the reference vehicle (JSON)");
  vehicle->add_option("--check", vehicle_file, "check a vehicle file and print it completed")
      ->check(CLI::ExistingFile)
      ->excludes(defaults_flag);
  vehicle->add_flag("--curves", curves,
                    "print the model's curves of the vehicle instead (JSON: CL, CD, Cm against alpha, thrust limit "
                    "against inflow, actuator step responses; the paper's Figs. 4, 5, 8)");

  // The analysis commands run the Python tools under tools/ (docs/analysis.md).
  std::string sweep_file, figures_dir, only, report_file, export_group, export_format = "csv", export_file;
  CLI::App* figures = app.add_subcommand("figures", "draw every paper figure the sweep file supports (PNG and SVG)");
  figures->add_option("FILE", sweep_file, "sweep file (HDF5)")->required();
  figures->add_option("-o,--output", figures_dir, "directory for the figures (created)")->required();
  figures->add_option("--only", only, "comma-separated figure names or numbers (fig07, 25, ...); fail if one "
                                       "cannot be drawn");
  CLI::App* report = app.add_subcommand("report", "write a self-contained HTML report of a sweep file");
  report->add_option("FILE", sweep_file, "sweep file (HDF5)")->required();
  report->add_option("-o,--output", report_file, "HTML file to write")->required();
  CLI::App* exporter = app.add_subcommand("export", "write one group of a sweep file as a tidy table");
  exporter->add_option("FILE", sweep_file, "sweep file (HDF5)")->required();
  exporter->add_option("--group", export_group, "table: one row per transition case, static grid point or design")
      ->required()
      ->check(CLI::IsMember({"transitions", "static", "designs"}));
  exporter->add_option("--format", export_format, "table format (csv)")->check(CLI::IsMember({"csv"}));
  exporter->add_option("-o,--output", export_file, "output file (default: stdout)");

  if (const std::string m = misspelt_word(app, argc, argv); !m.empty()) {
    std::cerr << "tailsweep: " << m << "\n";
    return kUsageError;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, the version or the error
    return code == 0 ? 0 : kUsageError;
  }

  if (*figures) {
    std::vector<std::string> args{sweep_file, "-o", figures_dir, "--tailsweep", cli::self_path()};
    if (!only.empty()) args.insert(args.end(), {"--only", only});
    return cli::exec_python_tool("tailsweep_figures.py", args);
  }
  if (*report) return cli::exec_python_tool("tailsweep_report.py", {sweep_file, "-o", report_file, "--tailsweep",
                                                                    cli::self_path()});
  if (*exporter) {
    std::vector<std::string> args{sweep_file, "--group", export_group, "--format", export_format};
    if (!export_file.empty()) args.insert(args.end(), {"-o", export_file});
    return cli::exec_python_tool("tailsweep_export.py", args);
  }

  // Under mpirun or srun: rank 0 runs the command; the other ranks of a
  // run or resume compute the jobs it hands out, of any other command nothing.
  std::optional<jobs::MpiSession> mpi;
  try {
    mpi.emplace(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "tailsweep: error: " << e.what() << "\n";
    return 1;
  }
  if (mpi->rank() > 0) {
    if (!*run && !*resume) return 0;
    try {
      jobs::serve_jobs(threads);
    } catch (const std::exception& e) {
      std::cerr << "tailsweep: error on MPI rank " << mpi->rank() << ": " << one_line(e.what()) << "\n";
      jobs::abort_ranks(1);
      return 1;
    }
    return 0;
  }
  if (mpi->size() > 1 && *merge)
    std::cerr << "tailsweep: merge runs on rank 0 alone; the other " << mpi->size() - 1 << " rank(s) idle\n";

  try {
    if (*run || *resume || *merge) {
      jobs::RunOptions o;
      o.threads = threads;
      o.overwrite = overwrite;
      o.progress = !quiet;
      o.stop = &g_stop;
      std::signal(SIGINT, request_stop);
      std::signal(SIGTERM, request_stop);
      std::signal(SIGHUP, request_stop);  // an ssh session dropping
      std::string out = *merge ? merge_out : resume_file;
      jobs::RunSummary s;
      if (*run) {
        const jobs::Spec spec = read_spec(spec_file, allow_large);
        out = out_file.empty() ? default_output(spec_file) : out_file;
        o.create_directory = out_file.empty();
        o.reuse = reuse_files;
        if (!shard_text.empty()) o.shard = parse_shard(shard_text);
        check_not_spec(out, spec_file);
        s = jobs::run_sweep(spec, out, o);
      } else if (*merge) {
        s = jobs::merge_sweeps(merge_parts, out, {o, allow_partial});
      } else {
        s = jobs::resume_sweep(out, o);
      }
      if (!s.complete && *merge) {
        std::cerr << "tailsweep: merged " << s.jobs_done << " of " << s.jobs << " jobs into " << s.path
                  << " (marked partial, with its journal); compute the rest with: tailsweep resume " << out << "\n";
        return 0;
      }
      if (!s.complete) {
        std::cerr << "tailsweep: interrupted after " << s.jobs_done << " of " << s.jobs_in_shard
                  << " jobs; the finished ones are kept (" << s.path << ", marked partial, and its journal); "
                  << "continue with: tailsweep resume " << out << "\n";
        return 130;
      }
      std::cerr << "wrote " << out << ": " << s.jobs << " jobs";
      if (s.jobs_in_shard != s.jobs) std::cerr << ", " << s.jobs_in_shard << " of them in shard " << shard_text;
      if (s.jobs_reloaded) std::cerr << " (" << s.jobs_reloaded << " reloaded from the journal)";
      if (s.jobs_reused) std::cerr << " (" << s.jobs_reused << (*merge ? " from the parts)" : " reused)");
      std::cerr << " in " << s.wall_s << " s";
      if (!s.point_counts.empty()) std::cerr << "; trims:";
      for (const auto& [status, n] : s.point_counts) std::cerr << " " << status << " " << n;
      if (!s.case_counts.empty()) std::cerr << "; transitions:";
      for (const auto& [status, n] : s.case_counts) std::cerr << " " << status << " " << n;
      std::cerr << "\n";
    } else if (*validate) {
      const jobs::Spec spec = read_spec(spec_file, allow_large);
      std::cout << spec_file << ": valid\n"
                << "  designs: " << spec.design_count() << "\n"
                << "  static jobs: " << jobs::static_job_count(spec) << " (" << spec.point_count() << " trim points: "
                << spec.design_count() << " design(s) x " << spec.pitch_rad.size() << " pitch x "
                << spec.airspeed_mps.size() << " airspeed)\n"
                << "  transition jobs: " << spec.transition_count() << " (" << spec.transitions.size()
                << " per design)\n"
                << "  output: about " << jobs::estimated_output_bytes(spec) / 1e6 << " MB uncompressed\n";
      if (!reuse_files.empty()) {
        const jobs::ReuseCount r = jobs::count_reusable(spec, reuse_files, std::cerr);
        std::cout << "  reusable: " << r.reusable << " of " << r.jobs << " jobs found by identity in "
                  << reuse_files.size() << " file(s), " << r.jobs - r.reusable << " to compute";
        if (r.skipped) std::cout << " (" << r.skipped << " job(s) of another engine result version skipped)";
        std::cout << "\n";
      }
    } else if (*info) {
      print_info(info_file, outputs::read_file_info(info_file));
    } else if (*schema) {
      if (json) std::cout << outputs::schema_json() << "\n";
      else print_schema();
    } else if (*vehicle) {
      if (!defaults && vehicle_file.empty()) {
        std::cerr << "tailsweep vehicle: give --defaults or --check FILE (with --curves or without)\n";
        return kUsageError;
      }
      const model::Vehicle v = vehicle_file.empty() ? model::Vehicle{} : model::load_vehicle(vehicle_file);
      std::cout << (curves ? cli::model_curves(v) : model::vehicle_to_json(v)).dump(curves ? -1 : 2) << "\n";
    }
  } catch (const std::exception& e) {
    std::string what = dynamic_cast<const std::bad_alloc*>(&e) ? "out of memory" : one_line(e.what());
    const std::string out = *resume ? resume_file : *merge ? merge_out : out_file.empty() ? default_output(spec_file) : out_file;
    std::error_code ec;
    if ((*run || *resume || *merge) && std::filesystem::file_size(jobs::journal_path(out), ec) > 0 && !ec &&
        what.find("another tailsweep process") == std::string::npos && what.find("tailsweep resume") == std::string::npos)
      what += "; the finished jobs are kept in its journal: fix that, then tailsweep resume " + out;
    std::cerr << "tailsweep: error: " << what << "\n";
    jobs::abort_ranks(1);  // the other ranks of an MPI run wait for work that will not come
    // Leave without exit handlers: HDF5's crashes on a file whose close
    // failed (a full disk), and there is nothing left to flush but stdout.
    std::cout.flush();
    std::_Exit(1);
  }
  return 0;
}
