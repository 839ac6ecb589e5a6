// irme/io/atomic_file.hpp — write output files so that a reader never sees half a file.
//
// Content goes to a temporary file beside the target, is flushed, and is renamed over the
// target (atomic on POSIX file systems). A failure leaves any previous target untouched and
// removes the temporary. ensure_not_input() guards the brief's rule "never write over an input".
#pragma once

#include <filesystem>
#include <string_view>
#include <vector>

namespace irme::io {

// Writes `content` to `path` atomically; creates missing parent directories. Throws
// InputError(path, ...) if the file cannot be written.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// Throws InputError(output, "refusing to overwrite input file ...") if `output` names the same
// file as any of `inputs` (after resolving relative paths and links).
void ensure_not_input(const std::filesystem::path& output,
                      const std::vector<std::filesystem::path>& inputs);

// Writes several files into `directory` all-or-nothing as far as the file system allows: every
// file is first written to a temporary name, then all are renamed into place.
struct OutputFile {
  std::filesystem::path name;  // relative to the directory
  std::string content;
};
void write_files_atomically(const std::filesystem::path& directory,
                            const std::vector<OutputFile>& files);

}  // namespace irme::io
