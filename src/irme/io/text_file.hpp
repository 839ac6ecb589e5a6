// irme/io/text_file.hpp — read a whole input file, with the errors every reader shares.
#pragma once

#include <filesystem>
#include <string>

namespace irme::io {

// The bytes of `path`. Throws InputError(path, "is a directory, not a file") or
// InputError(path, "cannot open file").
std::string read_text_file(const std::filesystem::path& path);

}  // namespace irme::io
