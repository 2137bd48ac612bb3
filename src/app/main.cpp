// openpost: the command line of DECK.md section 5.

#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "python_tools.hpp"
#include "ranks.hpp"
#include "openpost/app/version.hpp"

int main(int argc, char** argv) {
  namespace app = openpost::app;
  // First, before any thread: MPI when launched by mpirun (ranks.hpp).
  app::Ranks ranks(argc, argv);
  // A closed console (standard output piped into `head`) fails a write instead of ending the
  // program, which then still writes its output files (console.hpp).
  std::signal(SIGPIPE, SIG_IGN);
  CLI::App cli{"OpenPOST: simulate and optimize point-mass trajectories (a modern POST)", "openpost"};
  cli.set_version_flag("--version", std::string("openpost ") + app::kVersion);
  cli.require_subcommand(1);

  std::string deck;
  std::optional<std::string> out_dir;
  auto* run = cli.add_subcommand("run", "simulate, target or optimize as the deck says");
  run->add_option("DECK", deck, "the input deck (*.deck)")->required();
  run->add_option("-o,--output", out_dir, "output folder (default: a folder named after the deck, beside it)");
  std::size_t threads = 0;
  run->add_option("-j,--threads", threads,
                  "threads for a search's perturbed trajectories, 0 to 256 (default 0: one per core; the results do "
                  "not depend on it)")
      ->check(CLI::Range(std::size_t{0}, app::kMaxThreads));
  std::vector<std::string> overrides;
  const auto add_set = [&](CLI::App* command) {
    command->add_option("--set", overrides,
                        "change an input as the deck would: NAME=VALUE, NAME(i)=VALUE, NAME@EVENT=VALUE (deck units; "
                        "repeatable)");
  };
  add_set(run);
  bool resume = false;
  run->add_flag("--resume", resume,
                "a $MONTE deck: keep the samples a killed or interrupted run into the output folder finished, and fly the rest");
  bool nominal = false;
  run->add_flag("--nominal", nominal,
                "fly the deck's nominal trajectory only, as a plain run: a $SEARCH deck's first guess (its U), not "
                "searched; a $MONTE deck's, not dispersed (default output folder: the deck's name and _nominal)");

  auto* check = cli.add_subcommand("check", "read and validate a deck only");
  check->add_option("DECK", deck, "the input deck (*.deck)")->required();
  add_set(check);

  std::optional<std::string> word;
  auto* vars = cli.add_subcommand("vars", "the variable dictionary: name, unit, meaning");
  vars->add_option("WORD", word, "show only variables whose name or meaning contains WORD");

  // The Python package's tools on an output folder (docs/plots.md).
  std::string folder;
  std::optional<std::string> tool_output;
  auto* plot = cli.add_subcommand("plot", "figures of a run's output folder (PNG and SVG; docs/plots.md)");
  plot->add_option("OUTDIR", folder, "the output folder of openpost run")->required();
  plot->add_option("-o,--output", tool_output, "folder of the figures (default: OUTDIR/plots)");
  auto* report = cli.add_subcommand("report", "one self-contained HTML page of a run's output folder (docs/plots.md)");
  report->add_option("OUTDIR", folder, "the output folder of openpost run")->required();
  report->add_option("-o,--output", tool_output, "the page (default: OUTDIR/report.html)");
  auto* export_track = cli.add_subcommand("export", "the ground track as KML (Google Earth) or CZML (Cesium)");
  export_track->add_option("OUTDIR", folder, "the output folder of openpost run")->required();
  bool kml = false, czml = false;
  auto* kml_flag = export_track->add_flag("--kml", kml, "KML (default file: OUTDIR/trajectory.kml)");
  auto* czml_flag = export_track->add_flag("--czml", czml, "CZML (default file: OUTDIR/trajectory.czml)");
  kml_flag->excludes(czml_flag);
  export_track->add_option("-o,--output", tool_output, "the file written");

  try {
    cli.parse(argc, argv);
  } catch (const CLI::Success& e) {  // --help, --version
    return cli.exit(e);
  } catch (const CLI::ParseError& e) {
    cli.exit(e);  // prints what was wrong and the usage
    return app::kExitUsage;
  }

  if (run->parsed())
    return app::run_command(deck, overrides, out_dir, threads, {.resume = resume, .nominal = nominal}, ranks);
  if (check->parsed()) return app::check_command(deck, overrides);
  if (vars->parsed()) return app::vars_command(word);
  std::vector<std::string> tool_arguments{folder};
  if (tool_output) tool_arguments.insert(tool_arguments.end(), {"-o", *tool_output});
  if (plot->parsed()) return app::python_tool_command("plot", tool_arguments);
  if (report->parsed()) return app::python_tool_command("report", tool_arguments);
  if (export_track->parsed()) {
    if (!kml && !czml) {
      std::fputs("openpost export: give --kml or --czml\n", stderr);
      return app::kExitUsage;
    }
    tool_arguments.push_back(kml ? "--kml" : "--czml");
    return app::python_tool_command("export", tool_arguments);
  }
  return app::kExitUsage;
}
