// irme/io/atomic_file.hpp — write output files so that a reader never sees half a file.
//
// Content goes to a temporary file beside the target (".<name>.tmp<pid>-<n>", the name cut so
// that it stays within NAME_MAX), is flushed to disk, and is renamed over the target (atomic on
// POSIX file systems). A failure leaves any previous target untouched, removes the temporary
// and says the system's reason ("cannot write file: No space left on device").
//
// Targets: only a missing path or a regular file is written. A symbolic link to a regular file
// is written through (the link stays, the file it names is replaced); a link to anything else,
// a dangling link, a directory, a device, a FIFO or a socket is refused (InputError naming the
// path), so that `-o /dev/null` run as root cannot replace /dev/null. "-" is not a file name
// here: commands that write one file send it to standard output with write_output.
//
// Signals: with remove_temporaries_on_signals() (the CLI calls it once), SIGINT, SIGTERM and
// SIGHUP remove the temporaries of writes in progress before the process dies. While several
// files are renamed into place those signals are held back until the last rename is done, so an
// output set is either the complete old set or the complete new one; see docs/design.md.
// ensure_not_input() guards the brief's rule "never write over an input".
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

namespace irme::io {

// Writes `content` to `path` atomically; creates missing parent directories. Throws
// InputError(path, "<what>: <system reason>") if the file cannot be written.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// `path` == "-": writes `content` to standard output (checked: a failed or short write throws
// InputError("standard output", "<system reason>")); otherwise write_file_atomically.
void write_output(const std::filesystem::path& path, std::string_view content);
// Writes to standard output and flushes it; throws InputError("standard output", reason).
void write_stdout(std::string_view content);

// Throws InputError(output, "refusing to overwrite input file ...") if `output` names the same
// file as any of `inputs` (after resolving relative paths and links).
void ensure_not_input(const std::filesystem::path& output,
                      const std::vector<std::filesystem::path>& inputs);

// Throws InputError(path, ...) unless `path` is absent, a regular file, or a symbolic link to a
// regular file (the rule above); call it before long work so that a bad -o fails early.
void check_output_target(const std::filesystem::path& path);

// Writes several files into `directory` all-or-nothing: every target is checked, every file is
// written to a temporary name, then all are renamed into place with SIGINT/SIGTERM/SIGHUP held
// back. If the process is killed (SIGKILL, power loss) during the renames, the marker file
// `<directory>/.irme-incomplete` remains and lists the set; the next write of the set removes it.
// `obsolete` names files (relative to the directory) of an earlier run that the new set replaces
// without writing them (a Monte Carlo run's reliability.csv when a deterministic run follows):
// after the last rename, in the same held-back commit (and listed in the marker), each that is a
// regular file is removed; a link, a directory or anything else of that name is left alone, and
// so is a name the set writes. The caller keeps inputs out of the list.
struct OutputFile {
  std::filesystem::path name;  // relative to the directory
  std::string content;
};
void write_files_atomically(const std::filesystem::path& directory,
                            const std::vector<OutputFile>& files,
                            const std::vector<std::filesystem::path>& obsolete = {});

// Name of the commit marker (see write_files_atomically).
inline constexpr const char* kIncompleteMarker = ".irme-incomplete";

// Installs handlers for SIGINT, SIGTERM and SIGHUP (those not ignored) that remove the
// temporaries of writes in progress, then die of the same signal. Idempotent.
void remove_temporaries_on_signals();

namespace detail {
// Test seams: called (when set) after every temporary of a write is complete and before the
// first rename, and after the first rename of a write_files_atomically set.
extern void (*after_staging_hook)();
extern void (*after_first_rename_hook)();
}  // namespace detail

}  // namespace irme::io
