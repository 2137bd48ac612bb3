#include "python_tools.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <system_error>

#include "commands.hpp"
#include "console.hpp"
#include "openpost/app/python_paths.hpp"

namespace openpost::app {
namespace {

namespace fs = std::filesystem;

// Where the package `openpost` is: installed beside the program (<prefix>/bin/openpost,
// <prefix>/lib/python3/dist-packages/openpost), else the build tree's, else the source tree's
// (its plotting, report and export modules need no compiled part).
fs::path package_parent() {
  std::error_code ec;
  const fs::path program = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path installed = program.parent_path().parent_path() / "lib" / "python3" / "dist-packages";
    if (fs::exists(installed / "openpost" / "__main__.py", ec)) return installed;
  }
  for (const fs::path& candidate : {fs::path(kPythonBuildDir), fs::path(kPythonSourceDir)})
    if (!candidate.empty() && fs::exists(candidate / "openpost" / "__main__.py", ec)) return candidate;
  return {};
}

}  // namespace

int python_tool_command(const std::string& tool, const std::vector<std::string>& arguments) {
  const fs::path parent = package_parent();
  if (parent.empty()) {
    say(stderr, "openpost {}: the Python package openpost is not found (looked beside the program, in {} and in {})\n",
        tool, kPythonBuildDir, kPythonSourceDir);
    return kExitOutputFailed;
  }
  const char* before = std::getenv("PYTHONPATH");
  const std::string path = parent.string() + (before && *before ? std::string(":") + before : std::string());
  ::setenv("PYTHONPATH", path.c_str(), 1);
  std::vector<std::string> words{kPythonExecutable, "-m", "openpost", tool};
  words.insert(words.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& w : words) argv.push_back(w.data());
  argv.push_back(nullptr);
  std::fflush(stdout);
  ::execv(kPythonExecutable, argv.data());
  say(stderr, "openpost {}: cannot start {}: {} (scripts/install-deps installs Debian's python3 and its packages)\n", tool,
      kPythonExecutable, std::strerror(errno));
  return kExitOutputFailed;
}

}  // namespace openpost::app
