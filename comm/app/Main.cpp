// csm: initialise MPI, parse the command line, run the subcommand, and make every rank exit with
// the same status.
#include "comm/app/CommandLine.hpp"
#include "comm/app/Console.hpp"

#include <mpi.h>

#include <algorithm>
#include <array>
#include <csignal>
#include <exception>
#include <string>
#include <string_view>

namespace {

using csm::app::kBadInput;

/// `csm frobnicate` gets a message naming the subcommands rather than CLI11's generic one.
bool names_unknown_subcommand(int argc, char** argv) {
  if (argc < 2 || argv[1][0] == '-') return false;
  constexpr std::array<std::string_view, 4> kKnown{"run", "check", "prepare", "ve"};
  return std::find(kKnown.begin(), kKnown.end(), argv[1]) == kKnown.end();
}

int parse_and_run(int argc, char** argv) {
  if (names_unknown_subcommand(argc, argv)) {
    csm::app::report_error("", std::string("unknown subcommand '") + argv[1] +
                                   "'; the subcommands are " + csm::app::kSubcommands +
                                   " (see csm --help)");
    return kBadInput;
  }
  CLI::App app;
  csm::app::Invocation invocation;
  csm::app::describe_command_line(app, invocation);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // --help and --version arrive here too, with exit code 0; every other parse error is bad input.
    if (csm::app::is_root()) app.exit(e);
    return e.get_exit_code() == 0 ? csm::app::kSuccess : kBadInput;
  }
  return csm::app::dispatch(app, invocation);
}

/// The commands turn every expected failure into a status; an exception that still arrives here
/// is a bug or an exhausted resource. The other ranks may wait in a collective, so it ends the job.
int internal_error(const std::string& what) {
  csm::app::report_error_any_rank("", "internal error: " + what);
  csm::app::abort_if_parallel(csm::app::kRunFailed);
  return csm::app::kRunFailed;
}

}  // namespace

int main(int argc, char** argv) {
  // The farm's watchdog thread only ever calls MPI_Abort: FUNNELED is enough.
  int provided = 0;
  // A file-size limit (ulimit -f) reached while writing then fails the write with EFBIG, which
  // the checkpoint reports naming the file, instead of killing the job with SIGXFSZ.
  std::signal(SIGXFSZ, SIG_IGN);
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  int local = csm::app::kRunFailed;
  try {
    local = parse_and_run(argc, argv);
  } catch (const std::exception& e) {
    local = internal_error(e.what());
  } catch (...) {
    local = internal_error("an exception of unknown type");
  }
  int status = local;
  MPI_Allreduce(&local, &status, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  MPI_Finalize();
  return status;
}
