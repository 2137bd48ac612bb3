#pragma once
// A run's output folder (DECK.md section 5), whose files are replaced as one set: a reader sees
// the previous run's files or this run's, never a mix, and never a file the new run did not write.
//
// The run writes into a staging folder beside the output folder, `.NAME.openpost-new`; publish()
// swaps the two in one step (renameat2 RENAME_EXCHANGE) and removes the old set. A lock file
// beside it, `.NAME.openpost-lock` (flock, released by the system when a process dies), keeps a
// second run out of the folder while one writes it. A run that is killed leaves the previous set
// in place and its own unpublished files in the staging folder, which the next run removes.
//
// The folder is OpenPOST's: it may only hold files a run writes (run_file_names()), since the
// swap replaces everything in it.
//
//   output::OutputFolder folder(out_dir);          // locks, checks, makes the staging folder
//   write_file_atomically(folder.staged("summary.json"), text);
//   folder.publish();

#include <filesystem>
#include <functional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace openpost::output {

// An output folder that cannot be written: the path and the system's reason.
class OutputFolderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output folder a run must not use (in use by another run, holding other files, a file, a
// link to nothing, the current folder): the reason and what to give instead.
class OutputFolderRefused : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The files a run may write into its output folder, and so all the folder may hold.
[[nodiscard]] std::span<const std::string_view> run_file_names();

// The steps of publish(), for fault-injection tests (a kill at each).
enum class PublishStep { files_synced, swapped, old_removed };

class OutputFolder {
 public:
  // Locks `folder` (a symbolic link: the folder it names), removes a staging folder left by a
  // killed run and makes a new one. Throws OutputFolderRefused if the folder is in use by another
  // run, holds files a run does not write or is not a folder; OutputFolderError if it cannot be
  // written.
  // `resume`: keep the staging folder a killed run left (its files are the run's to go on with).
  explicit OutputFolder(const std::filesystem::path& folder, bool resume = false);
  OutputFolder(const OutputFolder&) = delete;
  OutputFolder& operator=(const OutputFolder&) = delete;
  OutputFolder(OutputFolder&&) = delete;
  OutputFolder& operator=(OutputFolder&&) = delete;
  ~OutputFolder();  // removes the staging folder unless published; releases the lock

  // Where the run writes `file` (one of run_file_names()).
  [[nodiscard]] std::filesystem::path staged(std::string_view file) const;
  [[nodiscard]] const std::filesystem::path& path() const { return folder_; }

  // Makes the staged files the folder's whole content, in one step. Throws OutputFolderError (and
  // leaves the previous set) if it cannot. `after_step`, for tests, is called after each step.
  void publish(const std::function<void(PublishStep)>& after_step = {});

 private:
  void release();  // removes the staging folder unless published; releases the lock
  [[nodiscard]] std::filesystem::path staging_old() const;  // where the old set steps aside without the exchange

  std::filesystem::path folder_;   // the real folder (symbolic links followed)
  std::filesystem::path staging_;  // .NAME.openpost-new beside it
  std::filesystem::path lock_path_;
  int lock_fd_ = -1;
  bool published_ = false;
};

}  // namespace openpost::output
