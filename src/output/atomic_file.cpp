#include "openpost/output/atomic_file.hpp"

#include <fmt/format.h>

#include <cerrno>
#include <cstring>
#include <random>
#include <stdexcept>
#include <system_error>

namespace openpost::output {

namespace {
std::filesystem::path temporary_beside(const std::filesystem::path& target) {
  std::random_device seed;
  const auto tag = std::uniform_int_distribution<unsigned>{}(seed);
  return target.parent_path() / fmt::format(".{}.{:08x}.partial", target.filename().string(), tag);
}
}  // namespace

AtomicFile::AtomicFile(std::filesystem::path target)
    : target_(std::move(target)), temporary_(temporary_beside(target_)), out_(temporary_, std::ios::binary) {
  if (!out_) throw std::runtime_error(fmt::format("cannot write {}: {}", temporary_.string(), std::strerror(errno)));
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  out_.close();
  std::error_code ignored;
  std::filesystem::remove(temporary_, ignored);
}

void AtomicFile::write(std::string_view text) { out_.write(text.data(), static_cast<std::streamsize>(text.size())); }

void AtomicFile::flush() { out_.flush(); }

void AtomicFile::commit() {
  out_.flush();
  const bool written = static_cast<bool>(out_);
  out_.close();
  if (!written || out_.fail())
    throw std::runtime_error(fmt::format("writing {} failed (disk full?); {} was left as it was", temporary_.string(),
                                         target_.string()));
  std::error_code error;
  std::filesystem::rename(temporary_, target_, error);
  if (error)
    throw std::runtime_error(fmt::format("cannot move {} to {}: {}", temporary_.string(), target_.string(), error.message()));
  committed_ = true;
}

void write_file_atomically(const std::filesystem::path& target, std::string_view text) {
  AtomicFile file(target);
  file.write(text);
  file.commit();
}

}  // namespace openpost::output
