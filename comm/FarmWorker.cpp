#include "comm/FarmWorker.hpp"

#include "comm/FarmCheckpoint.hpp"
#include "comm/FarmTransport.hpp"
#include "comm/Rebalancing.hpp"

#include <exception>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace csm::comm {

namespace {

/// Answers the master's evaluation (at its F_trial) or advance (under its L for dt) of the
/// resident points with their records and, if some gp did not end ok, their reasons.
void answer_resident(const FarmLayout& layout, PointHost& points,
                     const std::vector<double>& message) {
  const auto command = static_cast<FarmCommand>(static_cast<int>(message[0]));
  if (message.size() != 2 + 4 * points.count())
    throw std::runtime_error("evaluation message with " + std::to_string(message.size() - 2) +
                             " values for " + std::to_string(points.count()) + " resident gps");
  const bool want_tangent = command == FarmCommand::evaluate && message[1] != 0.0;
  std::vector<double> records(record_length(want_tangent) * points.count());
  ReasonList reasons;
  if (command == FarmCommand::evaluate)
    points.evaluate_all(want_tangent, message.data() + 2, records, reasons);
  else
    points.advance_all(message[1], message.data() + 2, records, reasons);
  send_gently(layout.comm, 0, kResultTag, records);
  if (!reasons.empty()) send_reasons(layout.comm, reasons);
}

/// Runs one command; false once told to stop.
bool serve_one(FarmLayout& layout, PointHost& points, const std::vector<double>& message) {
  const auto command = static_cast<FarmCommand>(static_cast<int>(message.at(0)));
  switch (command) {
    case FarmCommand::evaluate:
    case FarmCommand::advance:
      answer_resident(layout, points, message);
      return true;
    case FarmCommand::commit:
      points.commit();
      return true;
    case FarmCommand::rollback:
      points.rollback();
      return true;
    case FarmCommand::migrate:
      exchange_states(layout, points, std::vector<int>(message.begin() + 2, message.end()));
      return true;
    case FarmCommand::checkpoint:
      try {
        write_farm_checkpoint(layout, points, {}, {}, {});
      } catch (const CheckpointError&) {  // the master reports it; the workers carry on
      }
      return true;
    case FarmCommand::rupture_pass:
      (void)sum_over_ranks(layout, points.break_overloaded_bonds());
      return true;
    case FarmCommand::avalanche_starts:
      (void)sum_over_ranks(layout, points.allow_avalanche_starts());
      return true;
    case FarmCommand::stop:
      return false;
  }
  throw std::runtime_error("unknown farm command " + std::to_string(message[0]));
}

}  // namespace

void serve_commands(FarmLayout& layout, PointHost& points) {
  try {
    while (serve_one(layout, points, receive_command(layout.comm))) {
    }
  } catch (const std::exception& e) {
    std::cerr << "csm worker rank " << layout.rank << ": " << e.what() << "; aborting the MPI job"
              << std::endl;
    MPI_Abort(MPI_COMM_WORLD, 4);
  }
}

}  // namespace csm::comm
