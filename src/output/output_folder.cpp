#include "openpost/output/output_folder.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>
#include <system_error>
#include <vector>

namespace openpost::output {

namespace fs = std::filesystem;

namespace {

// A run's files, and those `openpost plot`, `report` and `export` derive from them (docs/plots.md),
// which the next run's swap removes with the set they came from.
constexpr std::array<std::string_view, 9> kRunFiles = {"trajectory.csv", "summary.json", "iterations.csv",
                                                      "samples.csv",    "statistics.json", "plots",
                                                      "report.html",    "trajectory.kml",  "trajectory.czml"};

std::string system_reason() { return std::strerror(errno); }

// The folder a run replaces: absolute, its symbolic links followed, without a trailing separator.
fs::path real_folder(const fs::path& given) {
  fs::path folder = fs::weakly_canonical(fs::absolute(given));
  if (folder.filename().empty()) folder = folder.parent_path();
  if (folder.filename().empty() || folder == folder.root_path())
    throw OutputFolderRefused(fmt::format("the output folder '{}' is the root folder: give another with -o", given.string()));
  if (std::error_code ec; fs::is_symlink(folder, ec))
    throw OutputFolderRefused(fmt::format("the output folder '{}' is a symbolic link to nothing: give a folder with -o", given.string()));
  // The swap would move the current folder (a shell's, or the deck's) away with the old set.
  const fs::path here = fs::weakly_canonical(fs::current_path());
  if (std::mismatch(folder.begin(), folder.end(), here.begin(), here.end()).first == folder.end())
    throw OutputFolderRefused(fmt::format(
        "the output folder '{}' is the current folder or holds it, and a run replaces its whole content: give another "
        "with -o",
        given.string()));
  return folder;
}

// An older run's temporary file (AtomicFile): the swap removes it with the old set.
bool is_temporary(const std::string& name) { return name.starts_with('.') && name.ends_with(".partial"); }

// Refuses a folder holding anything a run does not write: the swap would remove it.
void check_only_run_files(const fs::path& folder, const fs::path& given) {
  std::error_code ec;
  if (!fs::exists(folder, ec)) return;
  if (!fs::is_directory(folder, ec))
    throw OutputFolderRefused(fmt::format("the output folder '{}' is a file, not a folder: give a folder with -o", given.string()));
  std::vector<std::string> foreign;
  std::size_t count = 0;
  for (const fs::directory_entry& entry : fs::directory_iterator(folder)) {
    const std::string name = entry.path().filename().string();
    if (std::ranges::find(kRunFiles, name) != kRunFiles.end() || is_temporary(name)) continue;
    if (foreign.size() < 3) foreign.push_back(name);
    ++count;
  }
  if (count == 0) return;
  throw OutputFolderRefused(fmt::format(
      "the output folder '{}' holds {} file(s) a run does not write ({}{}), which replacing its content would remove: "
      "give a new or empty folder with -o",
      given.string(), count, fmt::join(foreign, ", "), count > foreign.size() ? ", ..." : ""));
}

void sync_path(const fs::path& path, int flags) {
  const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
  if (fd < 0) throw OutputFolderError(fmt::format("cannot open {}: {}", path.string(), system_reason()));
  const int synced = ::fsync(fd);
  const std::string reason = system_reason();
  ::close(fd);
  if (synced != 0) throw OutputFolderError(fmt::format("cannot write {} to disk: {}", path.string(), reason));
}

// The files and the folder itself on disk, so that the swap never publishes a set a crash would empty.
void sync_folder(const fs::path& folder) {
  for (const fs::directory_entry& entry : fs::directory_iterator(folder))
    if (entry.is_regular_file()) sync_path(entry.path(), O_RDONLY);
  sync_path(folder, O_RDONLY | O_DIRECTORY);
}

}  // namespace

std::span<const std::string_view> run_file_names() { return kRunFiles; }

OutputFolder::OutputFolder(const fs::path& given, bool resume) : folder_(real_folder(given)) {
  const std::string name = folder_.filename().string();
  const fs::path parent = folder_.parent_path();
  staging_ = parent / fmt::format(".{}.openpost-new", name);
  lock_path_ = parent / fmt::format(".{}.openpost-lock", name);
  std::error_code ec;
  fs::create_directories(parent, ec);
  if (ec) throw OutputFolderError(fmt::format("cannot make the folder {}: {}", parent.string(), ec.message()));
  // The lock. A run that ends removes its lock file; one that opened that file before it was
  // removed finds the path gone (or another file) once it holds the lock, and tries again.
  for (;;) {
    lock_fd_ = ::open(lock_path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock_fd_ < 0) throw OutputFolderError(fmt::format("cannot write {}: {}", lock_path_.string(), system_reason()));
    if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
      std::array<char, 32> pid{};
      const ssize_t n = ::pread(lock_fd_, pid.data(), pid.size() - 1, 0);
      ::close(lock_fd_);
      lock_fd_ = -1;
      throw OutputFolderRefused(fmt::format("the output folder '{}' is being written by another openpost run{}: wait for it "
                                          "or give another folder with -o",
                                          given.string(), n > 0 ? fmt::format(" (process {})", pid.data()) : ""));
    }
    struct stat held {}, named {};
    if (::fstat(lock_fd_, &held) == 0 && ::stat(lock_path_.c_str(), &named) == 0 && held.st_ino == named.st_ino &&
        held.st_dev == named.st_dev)
      break;
    ::close(lock_fd_);
    lock_fd_ = -1;
  }
  try {
    const std::string pid = std::to_string(::getpid());
    if (::ftruncate(lock_fd_, 0) != 0 || ::pwrite(lock_fd_, pid.data(), pid.size(), 0) < 0)
      throw OutputFolderError(fmt::format("cannot write {}: {}", lock_path_.string(), system_reason()));
    if (!resume) fs::remove_all(staging_);  // a killed run's unpublished files
    // A run killed between the two renames of a file system without the exchange: the old set back.
    if (fs::exists(staging_old()) && !fs::exists(folder_)) fs::rename(staging_old(), folder_);
    fs::remove_all(staging_old());
    check_only_run_files(folder_, given);
    fs::create_directories(staging_);
  } catch (const fs::filesystem_error& e) {
    release();
    throw OutputFolderError(fmt::format("cannot prepare the output folder '{}': {}", given.string(), e.what()));
  } catch (...) {
    release();
    throw;
  }
}

OutputFolder::~OutputFolder() { release(); }

void OutputFolder::release() {
  std::error_code ignored;
  if (!published_) fs::remove_all(staging_, ignored);
  if (lock_fd_ < 0) return;
  ::unlink(lock_path_.c_str());
  ::close(lock_fd_);
  lock_fd_ = -1;
}

fs::path OutputFolder::staging_old() const { return staging_.string() + "-old"; }

fs::path OutputFolder::staged(std::string_view file) const { return staging_ / file; }

void OutputFolder::publish(const std::function<void(PublishStep)>& after_step) {
  const auto step = [&](PublishStep s) {
    if (after_step) after_step(s);
  };
  sync_folder(staging_);
  step(PublishStep::files_synced);
  std::error_code ec;
  if (fs::exists(folder_, ec)) {
    // One step: the new set takes the folder's name, the old set the staging folder's.
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, folder_.c_str(), RENAME_EXCHANGE) != 0) {
      // A file system without the exchange (EINVAL): the old set steps aside first, so that a
      // kill between the two renames leaves no folder, and the old set beside it, never a mix.
      if (errno != EINVAL || ::rename(folder_.c_str(), staging_old().c_str()) != 0 ||
          ::rename(staging_.c_str(), folder_.c_str()) != 0)
        throw OutputFolderError(fmt::format("cannot replace {} by the new outputs: {}", folder_.string(), system_reason()));
      fs::rename(staging_old(), staging_);
    }
  } else if (::rename(staging_.c_str(), folder_.c_str()) != 0) {
    throw OutputFolderError(fmt::format("cannot make {}: {}", folder_.string(), system_reason()));
  }
  published_ = true;
  step(PublishStep::swapped);
  fs::remove_all(staging_, ec);  // the old set
  sync_path(folder_.parent_path(), O_RDONLY | O_DIRECTORY);
  step(PublishStep::old_removed);
}

}  // namespace openpost::output
