#pragma once
/// The csm command line (CLI11): the subcommands of DESIGN.md bound to their options structs.
#include "comm/app/Commands.hpp"

#include <CLI/CLI.hpp>

namespace csm::app {

/// Everything the command line can fill; the App binds its options to these members, so it must
/// not outlive them.
struct Invocation {
  CheckOptions check;
  RunOptions run;
  PrepareOptions prepare;
  VeOptions ve;
};

/// The names of the subcommands, for the unknown-subcommand message.
inline constexpr const char* kSubcommands = "run, check, prepare, ve";

/// Builds the App: help, version flag, and one subcommand per command bound to `invocation`.
void describe_command_line(CLI::App& app, Invocation& invocation);

/// Runs the subcommand the App parsed and returns its exit status.
int dispatch(const CLI::App& app, Invocation& invocation);

}  // namespace csm::app
