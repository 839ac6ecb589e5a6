#include "irme/io/atomic_file.hpp"

#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <system_error>

#include <unistd.h>

#include "irme/core/error.hpp"

namespace irme::io {
namespace fs = std::filesystem;

namespace {

fs::path temporary_beside(const fs::path& target) {
  static std::mt19937_64 rng(static_cast<unsigned long>(::getpid()) * 7919u + 17u);
  fs::path dir = target.parent_path();
  std::string name(".");
  name.append(target.filename().string());
  name.append(".tmp");
  name.append(std::to_string(::getpid()));
  name.append("-");
  name.append(std::to_string(rng() % 1000000007ULL));
  return dir.empty() ? fs::path(name) : dir / name;
}

fs::path write_temporary(const fs::path& target, std::string_view content) {
  std::error_code ec;
  if (auto parent = target.parent_path(); !parent.empty()) {
    fs::create_directories(parent, ec);
    if (ec) throw InputError(target.string(), "cannot create directory '" + parent.string() + "': " + ec.message());
  }
  fs::path tmp = temporary_beside(target);
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(target.string(), "cannot write file");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      out.close();
      fs::remove(tmp, ec);
      throw InputError(target.string(), "write failed");
    }
  }
  return tmp;
}

void rename_into_place(const fs::path& tmp, const fs::path& target) {
  std::error_code ec;
  fs::rename(tmp, target, ec);
  if (ec) {
    std::error_code ignored;
    fs::remove(tmp, ignored);
    throw InputError(target.string(), "cannot replace file: " + ec.message());
  }
}

}  // namespace

void write_file_atomically(const fs::path& path, std::string_view content) {
  rename_into_place(write_temporary(path, content), path);
}

void write_files_atomically(const fs::path& directory, const std::vector<OutputFile>& files) {
  std::vector<std::pair<fs::path, fs::path>> staged;
  try {
    for (const auto& f : files) {
      fs::path target = directory / f.name;
      staged.emplace_back(write_temporary(target, f.content), target);
    }
  } catch (...) {
    std::error_code ec;
    for (auto& [tmp, target] : staged) fs::remove(tmp, ec);
    throw;
  }
  // A rename that must fail (the target is a directory) is found before any file is replaced,
  // so that the directory is not left with some new files, some old ones and stray temporaries.
  const auto remove_from = [&](std::size_t first) {
    std::error_code ec;
    for (std::size_t i = first; i < staged.size(); ++i) fs::remove(staged[i].first, ec);
  };
  for (const auto& [tmp, target] : staged) {
    std::error_code ec;
    if (fs::is_directory(target, ec)) {
      remove_from(0);
      throw InputError(target.string(), "cannot replace file: it is a directory");
    }
  }
  for (std::size_t i = 0; i < staged.size(); ++i) {
    try {
      rename_into_place(staged[i].first, staged[i].second);
    } catch (...) {
      remove_from(i + 1);
      throw;
    }
  }
}

void ensure_not_input(const fs::path& output, const std::vector<fs::path>& inputs) {
  std::error_code ec;
  if (!fs::exists(output, ec)) return;
  for (const auto& in : inputs) {
    if (fs::exists(in, ec) && fs::equivalent(output, in, ec)) {
      throw InputError(output.string(), "refusing to overwrite input file '" + in.string() + "'");
    }
  }
}

}  // namespace irme::io
