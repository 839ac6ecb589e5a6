#include "irme/io/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <mutex>
#include <string>
#include <system_error>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "irme/core/error.hpp"

namespace irme::io {
namespace fs = std::filesystem;

namespace detail {
void (*after_staging_hook)() = nullptr;
void (*after_first_rename_hook)() = nullptr;
}  // namespace detail

namespace {

std::string reason(int e) { return std::strerror(e); }

// ---- temporaries known to the signal handler -------------------------------------------------
// Fixed storage, so that the handler only reads memory and calls unlink() (async-signal-safe).
constexpr std::size_t kSlots = 256;
constexpr std::size_t kPathBytes = 4096;
struct Slot {
  volatile std::sig_atomic_t used = 0;
  char path[kPathBytes] = {};
};
Slot g_slots[kSlots];
std::mutex g_slots_mutex;
volatile std::sig_atomic_t g_committing = 0;  // renames in progress: hold signals back
volatile std::sig_atomic_t g_pending = 0;     // the signal held back, or 0

int register_temporary(const fs::path& p) {
  const std::string& s = p.native();
  if (s.size() + 1 > kPathBytes) return -1;
  std::lock_guard<std::mutex> lock(g_slots_mutex);
  for (std::size_t i = 0; i < kSlots; ++i) {
    if (!g_slots[i].used) {
      std::memcpy(g_slots[i].path, s.c_str(), s.size() + 1);
      std::atomic_signal_fence(std::memory_order_seq_cst);
      g_slots[i].used = 1;
      return static_cast<int>(i);
    }
  }
  return -1;
}

void unregister_temporary(int slot) {
  if (slot < 0) return;
  std::lock_guard<std::mutex> lock(g_slots_mutex);
  g_slots[slot].used = 0;
}

void remove_registered_temporaries() {
  for (auto& s : g_slots) {
    if (s.used) ::unlink(s.path);
  }
}

void die_of(int sig) {
  remove_registered_temporaries();
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

extern "C" void on_terminating_signal(int sig) {
  if (g_committing) {
    g_pending = sig;  // delivered once the last rename is done
    return;
  }
  die_of(sig);
}

// ---- targets ----------------------------------------------------------------------------------

const char* file_kind(mode_t m) {
  if (S_ISDIR(m)) return "a directory";
  if (S_ISCHR(m)) return "a character device";
  if (S_ISBLK(m)) return "a block device";
  if (S_ISFIFO(m)) return "a FIFO (named pipe)";
  if (S_ISSOCK(m)) return "a socket";
  return "not a regular file";
}

// The path to replace: `target` itself, or the regular file a symbolic link names.
fs::path resolve_target(const fs::path& target) {
  struct stat st {};
  if (::lstat(target.c_str(), &st) != 0) {
    const int e = errno;
    if (e == ENOENT) return target;  // absent (or a missing parent folder, created later)
    throw InputError(target.string(), "cannot write file: " + reason(e));
  }
  if (S_ISREG(st.st_mode)) return target;
  if (S_ISDIR(st.st_mode)) throw InputError(target.string(), "cannot replace file: it is a directory");
  if (S_ISLNK(st.st_mode)) {
    struct stat to {};
    if (::stat(target.c_str(), &to) != 0) {
      const int e = errno;
      throw InputError(target.string(), "is a symbolic link that cannot be followed (" + reason(e) +
                                            "); irme writes through a link only to an existing regular file");
    }
    if (!S_ISREG(to.st_mode)) {
      throw InputError(target.string(), std::string("is a symbolic link to ") + file_kind(to.st_mode) +
                                            "; irme writes only regular files");
    }
    std::error_code ec;
    fs::path real = fs::canonical(target, ec);
    if (ec) throw InputError(target.string(), "cannot resolve symbolic link: " + ec.message());
    return real;
  }
  throw InputError(target.string(), std::string("is ") + file_kind(st.st_mode) +
                                        ", not a regular file; irme writes only regular files (\"-o -\" writes to "
                                        "standard output where a command writes one file)");
}

// ".<name>.tmp<pid>-<n>" beside the target, within NAME_MAX bytes.
fs::path temporary_name(const fs::path& target, unsigned long counter) {
  std::string base = target.filename().string();
  constexpr std::size_t kMaxBase = 200;  // + ".", ".tmp", pid, "-", counter stays below 255
  if (base.size() > kMaxBase) {
    std::size_t cut = kMaxBase;
    while (cut > 0 && (static_cast<unsigned char>(base[cut]) & 0xC0) == 0x80) --cut;  // UTF-8 boundary
    base.resize(cut);
  }
  std::string name = "." + base + ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter);
  const fs::path dir = target.parent_path();
  return dir.empty() ? fs::path(name) : dir / name;
}

struct Staged {
  fs::path tmp;
  fs::path target;
  int slot = -1;
};

void discard(Staged& s) {
  ::unlink(s.tmp.c_str());
  unregister_temporary(s.slot);
  s.slot = -1;
}

// Writes `content` to a new temporary beside `target` (already resolved), flushed to disk.
Staged write_temporary(const fs::path& target, std::string_view content) {
  std::error_code ec;
  if (auto parent = target.parent_path(); !parent.empty()) {
    fs::create_directories(parent, ec);
    if (ec) throw InputError(target.string(), "cannot create directory '" + parent.string() + "': " + ec.message());
  }
  static std::atomic<unsigned long> counter{0};
  Staged s;
  s.target = target;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    s.tmp = temporary_name(target, counter++);
    s.slot = register_temporary(s.tmp);  // before the file exists: a signal never misses it
    fd = ::open(s.tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0666);
    if (fd < 0) {
      const int e = errno;
      unregister_temporary(s.slot);
      s.slot = -1;
      if (e != EEXIST) throw InputError(target.string(), "cannot write file: " + reason(e));
    }
  }
  if (fd < 0) throw InputError(target.string(), "cannot write file: no free temporary name");
  const auto fail = [&](const char* what, int e) {
    ::close(fd);
    discard(s);
    throw InputError(target.string(), std::string(what) + ": " + reason(e));
  };
  // An existing file keeps its permissions.
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0 && S_ISREG(st.st_mode)) (void)::fchmod(fd, st.st_mode & 07777);
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot write file", errno);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL && errno != EROFS) fail("cannot write file", errno);
  if (::close(fd) != 0) {
    const int e = errno;
    discard(s);
    throw InputError(target.string(), "cannot write file: " + reason(e));
  }
  return s;
}

void sync_directory(const fs::path& dir) {
  const int fd = ::open(dir.empty() ? "." : dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd >= 0) {
    (void)::fsync(fd);
    ::close(fd);
  }
}

// Renames every staged file into place, then removes the `obsolete` files (those that are regular
// files: never a link, a directory or anything else); SIGINT/SIGTERM/SIGHUP wait until the last
// one is done. With a non-empty `marker_text`, the marker file is written first and removed after.
void commit(std::vector<Staged>& staged, const fs::path& marker, const std::string& marker_text,
            const std::vector<fs::path>& obsolete = {}) {
  if (detail::after_staging_hook) detail::after_staging_hook();
  g_committing = 1;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  if (!marker_text.empty()) {
    const int fd = ::open(marker.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC | O_NOFOLLOW, 0666);
    const bool ok = fd >= 0 && ::write(fd, marker_text.data(), marker_text.size()) == static_cast<ssize_t>(marker_text.size()) &&
                    ::fsync(fd) == 0;
    const int e = errno;
    if (fd >= 0) ::close(fd);
    if (!ok) {
      ::unlink(marker.c_str());
      for (auto& s : staged) discard(s);
      g_committing = 0;
      if (const int sig = g_pending) die_of(sig);
      throw InputError(marker.string(), "cannot write file: " + reason(e));
    }
  }
  std::size_t failed = staged.size();
  int error = 0;
  for (std::size_t i = 0; i < staged.size(); ++i) {
    if (::rename(staged[i].tmp.c_str(), staged[i].target.c_str()) != 0) {
      failed = i;
      error = errno;
      break;
    }
    unregister_temporary(staged[i].slot);
    staged[i].slot = -1;
    if (i == 0 && detail::after_first_rename_hook) detail::after_first_rename_hook();
  }
  for (std::size_t i = failed; i < staged.size(); ++i) discard(staged[i]);
  if (failed == staged.size()) {
    for (const auto& o : obsolete) {
      struct stat st {};
      if (::lstat(o.c_str(), &st) == 0 && S_ISREG(st.st_mode)) (void)::unlink(o.c_str());
    }
    for (const auto& s : staged) sync_directory(s.target.parent_path());
    if (!marker_text.empty()) ::unlink(marker.c_str());
  }
  std::atomic_signal_fence(std::memory_order_seq_cst);
  g_committing = 0;
  if (const int sig = g_pending) {
    g_pending = 0;
    die_of(sig);
  }
  if (failed < staged.size()) {
    std::string msg = "cannot replace file: " + reason(error);
    if (failed > 0) msg += " (" + std::to_string(failed) + " of the " + std::to_string(staged.size()) +
                           " files were replaced; the marker " + marker.string() + " says so)";
    throw InputError(staged[failed].target.string(), msg);
  }
}

}  // namespace

void check_output_target(const fs::path& path) { (void)resolve_target(path); }

void write_file_atomically(const fs::path& path, std::string_view content) {
  std::vector<Staged> staged{write_temporary(resolve_target(path), content)};
  commit(staged, {}, {});
}

void write_stdout(std::string_view content) {
  errno = 0;
  const std::size_t n = std::fwrite(content.data(), 1, content.size(), stdout);
  if (n != content.size() || std::fflush(stdout) != 0) {
    const int e = errno;
    std::clearerr(stdout);
    throw InputError("standard output", "write failed: " + (e ? reason(e) : std::string("short write")));
  }
}

void write_output(const fs::path& path, std::string_view content) {
  if (path == "-") {
    write_stdout(content);
  } else {
    write_file_atomically(path, content);
  }
}

void write_files_atomically(const fs::path& directory, const std::vector<OutputFile>& files,
                            const std::vector<fs::path>& obsolete) {
  std::vector<fs::path> targets;
  for (const auto& f : files) targets.push_back(resolve_target(directory / f.name));
  std::vector<Staged> staged;
  try {
    for (std::size_t i = 0; i < files.size(); ++i) staged.push_back(write_temporary(targets[i], files[i].content));
  } catch (...) {
    for (auto& s : staged) discard(s);
    throw;
  }
  const fs::path marker = directory.empty() ? fs::path() : directory / kIncompleteMarker;
  std::string list;
  std::vector<fs::path> remove;
  for (const auto& o : obsolete) {
    bool written = false;
    for (const auto& f : files) written = written || f.name == o;
    if (!written) remove.push_back(directory / o);
  }
  if ((files.size() > 1 || !remove.empty()) && !marker.empty()) {
    list = "irme was replacing these files; if this marker remains, the set is a mix of old and new:\n";
    for (const auto& f : files) list += f.name.string() + "\n";
    if (!remove.empty()) {
      list += "and removing these files of an earlier run:\n";
      for (const auto& o : remove) list += o.filename().string() + "\n";
    }
  }
  commit(staged, marker, list, remove);
}

void ensure_not_input(const fs::path& output, const std::vector<fs::path>& inputs) {
  std::error_code ec;
  if (output == "-" || !fs::exists(output, ec)) return;
  for (const auto& in : inputs) {
    if (fs::exists(in, ec) && fs::equivalent(output, in, ec)) {
      throw InputError(output.string(), "refusing to overwrite input file '" + in.string() + "'");
    }
  }
}

void remove_temporaries_on_signals() {
  static std::once_flag once;
  std::call_once(once, [] {
    for (int sig : {SIGINT, SIGTERM, SIGHUP}) {
      struct sigaction old {};
      if (::sigaction(sig, nullptr, &old) != 0 || old.sa_handler != SIG_DFL) continue;  // ignored or taken
      struct sigaction sa {};
      sa.sa_handler = on_terminating_signal;
      sigemptyset(&sa.sa_mask);
      sa.sa_flags = 0;
      ::sigaction(sig, &sa, nullptr);
    }
  });
}

}  // namespace irme::io
