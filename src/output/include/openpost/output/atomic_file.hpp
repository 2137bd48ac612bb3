#pragma once
// Files that appear whole or not at all (DECK.md section 5): text goes to a temporary file
// beside the target, which is renamed over the target only when everything was written. An
// interrupted or failed run leaves the previous file (if any) untouched and no half file.

#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

namespace openpost::output {

class AtomicFile {
 public:
  // Opens a temporary file in the target's folder; throws std::runtime_error naming the path and
  // the system's reason if it cannot.
  explicit AtomicFile(std::filesystem::path target);
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  ~AtomicFile();  // removes the temporary file unless commit() succeeded

  void write(std::string_view text);
  // Hands what was written to the system, so that a killed process leaves it in the temporary file.
  void flush();

  // Flushes, closes and renames the temporary file over the target; throws std::runtime_error
  // (and leaves the target as it was) if any write failed.
  void commit();

  [[nodiscard]] const std::filesystem::path& target() const { return target_; }

 private:
  std::filesystem::path target_;
  std::filesystem::path temporary_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes `text` to `target` atomically.
void write_file_atomically(const std::filesystem::path& target, std::string_view text);

}  // namespace openpost::output
