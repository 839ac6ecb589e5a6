// cli/run_outputs.hpp — what every command that writes an output folder (simulate, calibrate,
// design) adds to it: provenance.json (irme/report/provenance.hpp) and, with --report FILE, the
// one-file HTML report of the folder (irme/report/html_report.hpp); and the checks of -o OUTDIR
// and --report FILE made before the run, so that a bad path is exit 2 with nothing written. One
// helper for all of them.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "command_registry.hpp"
#include "irme/core/error.hpp"
#include "irme/io/atomic_file.hpp"
#include "irme/report/html_report.hpp"
#include "irme/report/provenance.hpp"

namespace irme::cli {

// provenance.json for the output folder: this command line, the input files and what matters
// of the inputs (structure, traffic, climate; may be null).
inline io::OutputFile provenance_output(const std::vector<std::filesystem::path>& input_files,
                                        const nlohmann::ordered_json& inputs) {
  return report::provenance_file(command_line(), input_files, inputs);
}

// --report FILE on a command.
inline void add_report_option(CLI::App* cmd, std::string& file) {
  cmd->add_option("--report", file,
                  "Also write a one-file HTML report of the output folder (as `irme report OUTDIR -o FILE`)")
      ->check(kOutputPath);
}

namespace detail {
// `p` absolute, with links resolved as far as it exists, "." and ".." and a trailing '/' removed:
// two spellings of one path compare equal.
inline std::filesystem::path comparable_path(const std::filesystem::path& p) {
  std::error_code ec;
  std::filesystem::path c = std::filesystem::weakly_canonical(std::filesystem::absolute(p), ec);
  if (ec) c = std::filesystem::absolute(p);
  c = c.lexically_normal();
  if (!c.has_filename() && c.has_parent_path() && c != c.root_path()) c = c.parent_path();
  return c;
}
// Whether `inner` lies inside `outer` (or is it), component by component.
inline bool lies_within(const std::filesystem::path& inner, const std::filesystem::path& outer) {
  auto i = inner.begin();
  for (auto o = outer.begin(); o != outer.end(); ++o, ++i)
    if (i == inner.end() || *i != *o) return false;
  return true;
}
}  // namespace detail

// Before the run: -o OUTDIR names a folder (not "-", not an existing file), and no file of
// `names` (what the run writes there) is an input or a target the writer refuses (a directory, a
// device, a dangling link).
inline void check_output_folder(const std::string& outdir, const std::vector<std::string>& names,
                                const std::vector<std::filesystem::path>& inputs, const std::string& command) {
  if (outdir == "-") throw InputError("-o", command + " writes a folder of files; give a directory, not \"-\"");
  std::error_code ec;
  if (std::filesystem::exists(outdir, ec) && !std::filesystem::is_directory(outdir, ec))
    throw InputError("-o", "'" + outdir + "' is a file; " + command + " writes a folder of files, give a directory");
  for (const auto& name : names) {
    io::ensure_not_input(std::filesystem::path(outdir) / name, inputs);
    io::check_output_target(std::filesystem::path(outdir) / name);
  }
}

// Before the run: --report FILE (if given) is a file name the report can be written to after
// the run: not a directory, not an input, not a device or the like (io::check_output_target);
// not the output folder nor a folder that holds it; not one of the run's own files `names` in
// OUTDIR (nor inside one); and not a file of OUTDIR that the report reads (*.json, *.svg, *.csv,
// report::report_reads). These used to fail after the whole output had been written.
inline void check_report_option(const std::string& file, const std::vector<std::filesystem::path>& inputs,
                                const std::string& outdir, const std::vector<std::string>& names) {
  if (file.empty()) return;
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec)) throw InputError("--report", "'" + file + "' is a directory; give a file name");
  io::ensure_not_input(file, inputs);
  io::check_output_target(file);
  const auto report = detail::comparable_path(file), folder = detail::comparable_path(outdir);
  const std::string hint = " give the report another name, e.g. " + (std::filesystem::path(outdir) / "report.html").string();
  if (detail::lies_within(folder, report))
    throw InputError("--report", "'" + file + "' is " + (report == folder ? "" : "a folder holding ") + "the output folder (-o " +
                                     outdir + ");" + hint);
  for (const auto& name : names) {
    const auto own = folder / name;
    if (report == own)
      throw InputError("--report", "'" + file + "' is one of the files this run writes in " + outdir + ";" + hint);
    if (detail::lies_within(report, own))
      throw InputError("--report", "'" + file + "' lies inside " + (std::filesystem::path(outdir) / name).string() +
                                       ", a file this run writes;" + hint);
  }
  if (report.parent_path() == folder && report::report_reads(report))
    throw InputError("--report", "'" + file + "' is in the output folder, and the report reads every .json, .svg and .csv "
                                 "file there;" + hint);
}

// What a run removes from OUTDIR when it writes (io::write_files_atomically's `obsolete`): the
// files of `names` (another mode's outputs, which this run does not write) that are not inputs.
// Only regular files of exactly these names go, in the same commit as the new files.
inline std::vector<std::filesystem::path> obsolete_outputs(const std::string& outdir, const std::vector<std::string>& names,
                                                           const std::vector<std::filesystem::path>& inputs) {
  std::vector<std::filesystem::path> out;
  for (const auto& name : names) {
    const auto p = std::filesystem::path(outdir) / name;
    std::error_code ec;
    bool input = false;
    for (const auto& in : inputs) input = input || (std::filesystem::exists(in, ec) && std::filesystem::equivalent(p, in, ec));
    if (!input) out.emplace_back(name);
  }
  return out;
}

// After the folder is written: the report, if asked for.
inline void write_report_option(const std::string& file, const std::filesystem::path& outdir, bool quiet = false) {
  if (file.empty()) return;
  report::write_html_report(outdir, file);
  if (!quiet) fmt::print(stderr, "wrote report {}\n", file);
}

}  // namespace irme::cli
