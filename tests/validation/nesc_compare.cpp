// nesc_compare: OpenPOST's trajectory.csv of an NESC check-case against the published SIM 05
// trajectory (SIM 04 for information). Prints the table of differences and exits
//   0  every checkpoint within tolerance,
//   1  a difference out of tolerance, an unreadable file, or a bad command line,
//   77 the reference data is absent (CTest SKIP_RETURN_CODE), unless --require-refdata.
//
// usage: nesc_compare --case N --trajectory FILE --refdata DIR [--require-refdata]

#include <fmt/format.h>

#include <charconv>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "csv_table.hpp"
#include "nesc_cases.hpp"
#include "nesc_comparison.hpp"

namespace {

using namespace openpost::validation;

constexpr int kPass = 0;
constexpr int kFail = 1;
constexpr int kSkip = 77;

struct Options {
  int case_number = 0;
  std::filesystem::path trajectory;
  std::filesystem::path refdata;
  bool require_refdata = false;
};

std::optional<Options> parse(const std::vector<std::string_view>& args) {
  Options o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    if (a == "--require-refdata") {
      o.require_refdata = true;
      continue;
    }
    if (i + 1 >= args.size()) return std::nullopt;
    const std::string_view v = args[++i];
    if (a == "--case") {
      const auto [end, error] = std::from_chars(v.data(), v.data() + v.size(), o.case_number);
      if (error != std::errc() || end != v.data() + v.size()) return std::nullopt;
    } else if (a == "--trajectory") {
      o.trajectory = v;
    } else if (a == "--refdata") {
      o.refdata = v;
    } else {
      return std::nullopt;
    }
  }
  if (o.trajectory.empty() || o.refdata.empty()) return std::nullopt;
  return o;
}

int run(const Options& o, const NescCase& c) {
  const std::filesystem::path reference_file = sim_file(o.refdata, c, kReferenceSim);
  if (!std::filesystem::is_regular_file(reference_file)) {
    if (o.require_refdata) {
      fmt::print(stderr, "NESC REFERENCE DATA MISSING: {} (OPENPOST_REQUIRE_REFDATA is ON: failing)\n",
                 reference_file.string());
      return kFail;
    }
    fmt::print(stderr,
               "NESC REFERENCE DATA MISSING, TEST SKIPPED: {}\n"
               "  set OPENPOST_REFDATA_DIR to the folder holding nesc/ (CI requires it: OPENPOST_REQUIRE_REFDATA=ON)\n",
               reference_file.string());
    return kSkip;
  }
  const CsvTable ours = CsvTable::read_file(o.trajectory);
  const CsvTable reference = CsvTable::read_file(reference_file);
  std::optional<CsvTable> information;
  const std::filesystem::path information_file = sim_file(o.refdata, c, kInformationSim);
  if (std::filesystem::is_regular_file(information_file)) {
    information = CsvTable::read_file(information_file);
  } else {
    fmt::print("note: {} absent; no SIM {:02d} column\n", information_file.string(), kInformationSim);
  }
  const Comparison comparison = compare(c, ours, reference, information ? &*information : nullptr);
  fmt::print("{}", format_comparison(c, comparison));
  return comparison.passed() ? kPass : kFail;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  const std::optional<Options> options = parse(args);
  const std::optional<NescCase> c = options ? nesc_case(options->case_number) : std::nullopt;
  if (!c) {
    fmt::print(stderr, "usage: nesc_compare --case N --trajectory FILE --refdata DIR [--require-refdata]\n"
                       "  N is one of 1, 4, 6, 7, 9\n");
    return kFail;
  }
  try {
    return run(*options, *c);
  } catch (const std::exception& e) {
    fmt::print(stderr, "nesc_compare: {}\n", e.what());
    return kFail;
  }
}
