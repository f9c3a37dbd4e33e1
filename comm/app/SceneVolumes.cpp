#include "comm/app/SceneVolumes.hpp"

#include "comm/Checkpoint.hpp"
#include "comm/app/SceneModels.hpp"
#include "config/SceneError.hpp"
#include "config/SceneFile.hpp"
#include "micro/Consolidation.hpp"
#include "micro/Preparation.hpp"
#include "micro/QuasiStaticDriver.hpp"

#include <cmath>

namespace csm::app {
namespace {

bool distinct_seeds(const config::Scene& scene) {
  return scene.localisation.trigger == config::LocalisationTrigger::distinct_seeds;
}

/// The element of gp: 2 x 2 Gauss points an element, numbered element by element.
std::size_t element_of_gp(std::size_t gp) { return gp / 4; }

std::size_t elements(const config::Scene& scene) {
  return static_cast<std::size_t>(scene.specimen.nx) * static_cast<std::size_t>(scene.specimen.ny);
}

}  // namespace

bool same_packings(const config::Scene& a, const config::Scene& b) {
  config::PreparationParams pa = a.preparation, pb = b.preparation;
  pa.cache.clear();
  pb.cache.clear();
  const bool same_count =
      distinct_seeds(a) == distinct_seeds(b) && (!distinct_seeds(a) || elements(a) == elements(b));
  return a.grains == b.grains && pa == pb && a.contact == b.contact && same_count;
}

SceneVolumes::SceneVolumes(const config::Scene& scene) : scene_(scene) {
  if (scene_.preparation.cache.empty()) return;
  cache_ = std::make_unique<comm::CheckpointReader>(MPI_COMM_SELF, scene_.preparation.cache,
                                                    packing_count());
  config::Scene prepared;
  try {
    prepared = config::load_scene_text(cache_->header().scene);
  } catch (const config::SceneError& e) {
    throw comm::CheckpointError("preparation.cache '" + scene_.preparation.cache +
                                "': its scene does not load: " + e.what());
  }
  if (!same_packings(prepared, scene_))
    throw CacheMismatch("preparation.cache '" + scene_.preparation.cache +
                        "' was prepared for other grains, preparation or contact settings than "
                        "this scene's; run csm prepare again");
}

SceneVolumes::~SceneVolumes() = default;

std::size_t SceneVolumes::packing_count() const {
  return distinct_seeds(scene_) ? elements(scene_) : 1;
}

std::size_t SceneVolumes::packing_of_gp(std::size_t gp) const {
  return distinct_seeds(scene_) ? element_of_gp(gp) : 0;
}

micro::VolumeElement SceneVolumes::cached_packing(std::size_t k) const {
  const std::string where =
      "preparation.cache '" + scene_.preparation.cache + "': packing " + std::to_string(k);
  micro::VolumeElement ve;
  try {
    ve = micro::VolumePoint::unflatten(cache_->state(k)).committed();
  } catch (const std::invalid_argument& e) {  // an absurd state: bad input, as a damaged file
    throw comm::CheckpointError(where + ": " + e.what());
  }
  // A prepared VE stands at F = I (its reference is its cell) and at σ0
  // (prepare_volume_element); one that does not was damaged.
  if (ve.reference_cell != ve.cell)
    throw comm::CheckpointError(where +
                                ": its reference cell is not its cell (a prepared VE "
                                "stands at F = I): damaged, or not prepared");
  micro::VolumeElement copy = ve;
  const double pressure =
      -0.5 * micro::measure(copy, contact_parameters(scene_), true).cauchy.trace();
  const double sigma0 = scene_.preparation.pressure;
  if (!(std::abs(pressure - sigma0) <= micro::kRelaxedPressureTolerance * sigma0))
    throw comm::CheckpointError(where + " stands at a mean stress of " + std::to_string(pressure) +
                                " Pa, not at the scene's preparation.pressure " +
                                std::to_string(sigma0) +
                                " Pa (within 2 %): damaged, or not prepared");
  return ve;
}

const micro::VolumeElement& SceneVolumes::packing(std::size_t k) {
  if (auto found = packings_.find(k); found != packings_.end()) return found->second;
  if (cache_) return packings_.emplace(k, cached_packing(k)).first->second;
  micro::PackingSettings grains = packing_settings(scene_);
  grains.seed += k;
  return packings_
      .emplace(k,
               micro::prepare_volume_element(grains, preparation_settings(scene_),
                                             contact_parameters(scene_), dynamics_settings(scene_)))
      .first->second;
}

const micro::VolumeElement& SceneVolumes::confined(std::size_t k) {
  const double sigma3 = scene_.loading.confining_pressure;
  if (sigma3 == scene_.preparation.pressure) return packing(k);
  if (auto found = confined_.find(k); found != confined_.end()) return found->second;
  return confined_
      .emplace(k, micro::consolidated(packing(k), sigma3, contact_parameters(scene_),
                                      dynamics_settings(scene_)))
      .first->second;
}

double bond_strength_factor_of_gp(const config::Scene& scene, std::size_t gp) {
  const auto element = static_cast<int>(element_of_gp(gp));
  const bool weak =
      scene.localisation.weakens(element % scene.specimen.nx, element / scene.specimen.nx);
  return weak ? scene.localisation.bond_strength_factor : 1.0;
}

VePoint SceneVolumes::point(std::size_t gp) {
  const double factor = bond_strength_factor_of_gp(scene_, gp);
  return VePoint(micro::VolumePoint(confined(packing_of_gp(gp)), contact_parameters(scene_, factor),
                                    dynamics_settings(scene_), tangent_settings(scene_)));
}

}  // namespace csm::app
