#include "openpost/output/output_folder.hpp"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <map>
#include <string>

#include "openpost/output/atomic_file.hpp"
#include "scratch_dir.hpp"

namespace openpost::output {
namespace {

namespace fs = std::filesystem;
using test::read_text;
using test::ScratchDir;

using FileSet = std::map<std::string, std::string>;  // name -> content

FileSet files_in(const fs::path& folder) {
  FileSet files;
  for (const fs::directory_entry& e : fs::directory_iterator(folder)) files[e.path().filename().string()] = read_text(e.path());
  return files;
}

// What the folder beside the outputs holds: the output folder, and whatever a run left beside it.
std::size_t entries_in(const fs::path& folder) {
  std::size_t n = 0;
  for ([[maybe_unused]] const fs::directory_entry& e : fs::directory_iterator(folder)) ++n;
  return n;
}

const FileSet kOldSet = {{"iterations.csv", "old iterations\n"}, {"summary.json", "old summary\n"}, {"trajectory.csv", "old rows\n"}};
const FileSet kNewSet = {{"summary.json", "new summary\n"}, {"trajectory.csv", "new rows\n"}};

void write_set(const FileSet& set, const fs::path& folder) {
  fs::create_directories(folder);
  for (const auto& [name, text] : set) write_file_atomically(folder / name, text);
}

void stage(const FileSet& set, const OutputFolder& folder) {
  for (const auto& [name, text] : set) write_file_atomically(folder.staged(name), text);
}

TEST(OutputFolder, PublishingReplacesTheWholeSetAndRemovesFilesTheRunDidNotWrite) {
  ScratchDir dir;
  const fs::path out = dir.path() / "run";
  write_set(kOldSet, out);  // a search's outputs, with iterations.csv
  {
    OutputFolder folder(out);
    stage(kNewSet, folder);
    EXPECT_EQ(files_in(out), kOldSet);  // nothing changes before publishing
    folder.publish();
  }
  EXPECT_EQ(files_in(out), kNewSet);  // a trajectory's: the old iterations.csv is gone
  EXPECT_EQ(entries_in(dir.path()), 1u);  // no staging folder, no lock file left beside it
}

TEST(OutputFolder, MakesAFolderThatDoesNotExistYet) {
  ScratchDir dir;
  const fs::path out = dir.path() / "cases" / "drop";
  {
    OutputFolder folder(out);
    stage(kNewSet, folder);
    folder.publish();
  }
  EXPECT_EQ(files_in(out), kNewSet);
}

TEST(OutputFolder, ARunThatDoesNotPublishLeavesThePreviousSetAndNoStagingFolder) {
  ScratchDir dir;
  const fs::path out = dir.path() / "run";
  write_set(kOldSet, out);
  {
    OutputFolder folder(out);
    stage(kNewSet, folder);
  }  // a failure before publish(): the exception unwinds through here
  EXPECT_EQ(files_in(out), kOldSet);
  EXPECT_EQ(entries_in(dir.path()), 1u);
}

TEST(OutputFolder, ASecondRunIsKeptOutWhileOneWrites) {
  ScratchDir dir;
  const fs::path out = dir.path() / "run";
  OutputFolder first(out);
  try {
    OutputFolder second(out);
    FAIL() << "a second run took a folder in use";
  } catch (const OutputFolderRefused& e) {
    EXPECT_NE(std::string(e.what()).find("is being written by another openpost run (process " + std::to_string(getpid()) + ")"),
              std::string::npos)
        << e.what();
  }
  stage(kNewSet, first);
  first.publish();
  EXPECT_EQ(files_in(out), kNewSet);
}

TEST(OutputFolder, RefusesAFolderHoldingFilesARunDoesNotWrite) {
  ScratchDir dir;
  const fs::path out = dir.path() / "run";
  write_set({{"notes.txt", "mine\n"}, {"summary.json", "old\n"}}, out);
  try {
    OutputFolder folder(out);
    FAIL() << "a folder with the user's files was taken";
  } catch (const OutputFolderRefused& e) {
    EXPECT_NE(std::string(e.what()).find("holds 1 file(s) a run does not write (notes.txt)"), std::string::npos) << e.what();
  }
  EXPECT_EQ(files_in(out), (FileSet{{"notes.txt", "mine\n"}, {"summary.json", "old\n"}}));
  EXPECT_EQ(entries_in(dir.path()), 1u);  // the refused run left no lock file
}

TEST(OutputFolder, RefusesAFileAndTheRootFolder) {
  ScratchDir dir;
  write_file_atomically(dir.path() / "run", "a file\n");
  EXPECT_THROW(OutputFolder{dir.path() / "run"}, OutputFolderRefused);
  EXPECT_THROW(OutputFolder{"/"}, OutputFolderRefused);
}

TEST(OutputFolder, FollowsASymbolicLinkToAFolder) {
  ScratchDir dir;
  write_set(kOldSet, dir.path() / "real");
  fs::create_directory_symlink(dir.path() / "real", dir.path() / "link");
  {
    OutputFolder folder(dir.path() / "link");
    stage(kNewSet, folder);
    folder.publish();
  }
  EXPECT_TRUE(fs::is_symlink(dir.path() / "link"));  // the user's link is kept
  EXPECT_EQ(files_in(dir.path() / "link"), kNewSet);
}

// A run killed (SIGKILL) after `step` of publishing, in a child process: the folder then holds the
// old set or the new set, whole; and the next run starts clean.
FileSet set_after_kill_at(std::optional<PublishStep> kill_after, const fs::path& out) {
  write_set(kOldSet, out);
  const pid_t child = fork();
  if (child == 0) {
    OutputFolder folder(out);
    stage(kNewSet, folder);
    if (!kill_after) raise(SIGKILL);  // killed while writing, before publishing
    folder.publish([&](PublishStep s) {
      if (s == *kill_after) raise(SIGKILL);
    });
    _exit(0);
  }
  int status = 0;
  waitpid(child, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  return files_in(out);
}

TEST(OutputFolder, AKillAtEachPointOfPublishingLeavesTheOldSetOrTheNewOne) {
  const std::pair<std::optional<PublishStep>, FileSet> cases[] = {
      {std::nullopt, kOldSet},
      {PublishStep::files_synced, kOldSet},
      {PublishStep::swapped, kNewSet},
      {PublishStep::old_removed, kNewSet},
  };
  for (const auto& [step, expected] : cases) {
    ScratchDir dir;
    const fs::path out = dir.path() / "run";
    EXPECT_EQ(set_after_kill_at(step, out), expected) << "killed after step " << (step ? static_cast<int>(*step) : -1);
    // The next run removes what the killed one left beside the folder (the lock goes with the process).
    {
      OutputFolder next(out);
      stage(kOldSet, next);
      next.publish();
    }
    EXPECT_EQ(files_in(out), kOldSet);
    EXPECT_EQ(entries_in(dir.path()), 1u);
  }
}

// A disk that fills while a file of the set is written (RLIMIT_FSIZE, with SIGXFSZ ignored, makes
// writes past 4 KiB fail as a full disk does): the run fails and the previous set stays.
TEST(OutputFolder, AFullDiskLeavesThePreviousSet) {
  ScratchDir dir;
  const fs::path out = dir.path() / "run";
  write_set(kOldSet, out);
  const pid_t child = fork();
  if (child == 0) {
    std::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{4096, 4096};
    setrlimit(RLIMIT_FSIZE, &limit);
    try {
      OutputFolder folder(out);
      AtomicFile rows(folder.staged("trajectory.csv"));
      rows.write(std::string(8192, 'x'));
      rows.commit();
      folder.publish();
      _exit(0);
    } catch (const std::exception&) {
      _exit(5);  // as `openpost run` does when its outputs cannot be written
    }
  }
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 5);
  EXPECT_EQ(files_in(out), kOldSet);
  EXPECT_EQ(entries_in(dir.path()), 1u);
}

}  // namespace
}  // namespace openpost::output
