// openpost_docgen OUTDIR: writes deck-reference.md, variables.md and messages.md into OUTDIR.

#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "reference_docs.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    fmt::print(stderr, "usage: openpost_docgen OUTDIR\n");
    return 1;
  }
  const std::filesystem::path dir(argv[1]);
  std::filesystem::create_directories(dir);
  const std::pair<const char*, std::string> pages[] = {
      {"deck-reference.md", openpost::app::deck_reference_markdown()},
      {"variables.md", openpost::app::variables_markdown()},
      {"messages.md", openpost::app::messages_markdown()},
  };
  for (const auto& [name, text] : pages) {
    std::ofstream out(dir / name, std::ios::binary);
    out << text;
    if (!out) {
      fmt::print(stderr, "openpost_docgen: cannot write {}\n", (dir / name).string());
      return 1;
    }
  }
  return 0;
}
