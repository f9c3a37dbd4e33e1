#pragma once
/// Making VEs: the random polydisperse packing, its isotropic compaction to σ0 with a
/// compaction friction searched for a target coordination, bonding; and VEs from packing files.
///
/// Determinism: radii and positions come from std::mt19937_64 seeded with the packing seed,
/// mapped to [0, 1) by the top 53 bits of each draw (no standard-library distributions), and the
/// DEM is deterministic, so the same settings give the same VE bit for bit on every machine
/// with IEEE doubles and the same compiler flags.
#include "micro/ContactParameters.hpp"
#include "micro/Settings.hpp"
#include "micro/VolumeElement.hpp"

#include <Eigen/Core>

#include <vector>

namespace csm::micro {

/// Accepted |p − σ0|/σ0 of the bonded VE after its relaxation at fixed cell: a prepared VE
/// stands at its preparation pressure within it.
inline constexpr double kRelaxedPressureTolerance = 0.02;

/// What the preparation reached, for reports and tests.
struct PreparationReport {
  double compaction_friction = 0.0;  ///< friction of the compaction finally used
  double coordination = 0.0;         ///< Z at σ0 before bonding (= Zc after bonding)
  int compactions = 0;               ///< compaction runs of the friction search
  std::int64_t dem_steps = 0;        ///< DEM steps of every run together
};

/// Random non-overlapping disks in a square cell at `initial_solid_fraction`, at rest.
/// Throws std::runtime_error when random sequential placement cannot fit a grain.
VolumeElement random_gas(const PackingSettings& packing, double initial_solid_fraction);

/// The complete preparation of DESIGN.md: compaction by a stress servo on both cell axes to
/// σ0 (within 0.2 %), the compaction friction bisected to reach the target Z when
/// adjust_friction, then every contact bonded, the VE relaxed at fixed cell and H0 = H.
/// Throws std::invalid_argument when time_step_factor is at or beyond max_time_step_factor (the
/// compaction is Gear), std::runtime_error when no friction in [0, 2] brings Z within the
/// tolerance or when the relaxed bonded VE's mean stress is more than 2 % off σ0 (bonds too weak
/// to hold a packing compacted at a friction above the contact friction: it unjams).
VolumeElement prepare_volume_element(const PackingSettings& packing,
                                     const PreparationSettings& preparation,
                                     const ContactParameters& contact,
                                     const DynamicsSettings& dynamics,
                                     PreparationReport* report = nullptr);

/// A VE from given disks (x, y, r in m) in cell H, used as given: overlapping pairs become
/// contacts, and with `bond_touching` every pair with a gap below 1e-6·⟨a⟩ is bonded. H0 = H.
VolumeElement volume_element_from_packing(const Eigen::Matrix2d& H,
                                          const std::vector<Eigen::Vector3d>& disks,
                                          const ContactParameters& contact, double density,
                                          bool bond_touching);

}  // namespace csm::micro
