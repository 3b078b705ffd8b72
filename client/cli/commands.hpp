#pragma once
// Each subcommand registers its options on the app and returns the function that runs it.
#include <CLI/CLI.hpp>

#include <functional>
#include <memory>
#include <vector>

#include "connection.hpp"

namespace landslide::cli {

using Runner = std::function<int()>;

Runner add_validate_command(CLI::App& app, const GlobalOptions& global);
Runner add_screen_command(CLI::App& app, const GlobalOptions& global);
std::vector<Runner> add_job_commands(CLI::App& app, const GlobalOptions& global);

}  // namespace landslide::cli
