// landslide: the command-line client of landslided.
// Data goes to stdout, messages to stderr; --json prints protobuf JSON. Exit codes in
// connection.hpp (and docs/cli.md).
#include <CLI/CLI.hpp>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"landslide: submit, watch and screen landslide-wave scenarios on a landslided server"};
  landslide::cli::GlobalOptions global;
  app.add_option("--server", global.server, "server address (default $LANDSLIDE_SERVER or 127.0.0.1:50051)");
  app.add_option("--timeout", global.timeout, "per-call deadline, s")->capture_default_str();
  app.add_flag("--json", global.json, "machine-readable output on stdout");
  app.require_subcommand(1);
  app.fallthrough();  // global options may follow the subcommand too
  auto runners = landslide::cli::add_job_commands(app, global);
  runners.push_back(landslide::cli::add_validate_command(app, global));
  runners.push_back(landslide::cli::add_screen_command(app, global));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : landslide::cli::kInvalid;
  }
  for (const auto& run : runners) {
    if (const int rc = run(); rc >= 0) return rc;
  }
  return landslide::cli::kInvalid;
}
