#pragma once
// `openpost plot`, `openpost report` and `openpost export` (docs/plots.md): the Python package's
// tools on an output folder, run by Debian's Python as `python3 -m openpost TOOL ARGS...`.

#include <string>
#include <vector>

namespace openpost::app {

// Replaces this process with the tool (its exit status is the command's); returns only when it
// cannot be started, with the exit status kExitOutputFailed after saying why.
int python_tool_command(const std::string& tool, const std::vector<std::string>& arguments);

}  // namespace openpost::app
