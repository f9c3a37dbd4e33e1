#pragma once
/// Writes the per-gp fields (fields.h5 and the ParaView series) as an observer of the run.
///
/// Rank 0 only. Every `fields_every` converged steps it turns the driver's snapshot (mesh,
/// displacements, per-gp F and responses) into an output::FieldSnapshot. Owns its writers.
#include "comm/output/FieldsWriter.hpp"
#include "comm/output/VtuWriter.hpp"
#include "macro/BiaxialObserver.hpp"

#include <filesystem>
#include <optional>

namespace csm::app {

/// The mesh of the driver as the writers see it (reference nodes, Q8 connectivity, gps).
output::MeshView mesh_view(const macro::StructuredMesh& mesh);

/// The output form of one converged step.
output::FieldSnapshot field_snapshot(const macro::StepSnapshot& s);

/// Rank 0's observer that writes fields.h5 and the ParaView series; owns both writers.
class FieldOutput : public macro::BiaxialObserver {
 public:
  /// `resume_after` >= 0: a restart from the checkpoint of that step (later steps set aside).
  FieldOutput(const std::filesystem::path& dir, const macro::StructuredMesh& mesh,
              const output::LoadingView& loading, int every, bool vtk, std::int64_t resume_after);
  void on_step(const macro::StepSnapshot& s) override;

 private:
  int every_;
  output::FieldsWriter fields_;
  std::optional<output::VtuWriter> vtu_;
};

}  // namespace csm::app
