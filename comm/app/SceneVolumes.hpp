#pragma once
/// The prepared VEs of a scene and the VE each Gauss point starts from.
///
/// A scene has one packing, or one per element with the `distinct_seeds` trigger (element e uses
/// seed grains.seed + e). Packings are prepared on first use (deterministically, so every rank
/// that needs one gets the same bits) or read from `preparation.cache`, the file `csm prepare`
/// writes. The weakened element (or block of elements) of the `weak_element` trigger shares the
/// packing but its bonds are weaker by `bond_strength_factor`. Owns the packings it has made or
/// read.
#include "comm/app/VePoint.hpp"
#include "config/Scene.hpp"
#include "micro/VolumeElement.hpp"

#include <cstddef>
#include <map>
#include <memory>
#include <stdexcept>

namespace csm::comm {
class CheckpointReader;
}

namespace csm::app {

/// A scene's prepared-VE cache that does not fit the scene (other grains, law or count).
class CacheMismatch : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The prepared VEs of one scene, by packing; owns them and the cache reader they came from.
class SceneVolumes {
 public:
  explicit SceneVolumes(const config::Scene& scene);
  ~SceneVolumes();

  /// 1, or the element count with distinct_seeds.
  [[nodiscard]] std::size_t packing_count() const;
  /// The packing gp starts from.
  [[nodiscard]] std::size_t packing_of_gp(std::size_t gp) const;
  /// The prepared VE of packing k (prepared or read on first use).
  const micro::VolumeElement& packing(std::size_t k);
  /// Packing k at the test's confining pressure: the prepared VE itself when σ3 = σ0, else
  /// the prepared VE consolidated isotropically from σ0 to σ3 (micro/Consolidation.hpp).
  const micro::VolumeElement& confined(std::size_t k);
  /// The material point of gp: its packing at σ3 with the contact law of its element.
  VePoint point(std::size_t gp);

 private:
  /// Packing k read from the cache, refused (comm::CheckpointError) when absurd or not at σ0.
  [[nodiscard]] micro::VolumeElement cached_packing(std::size_t k) const;

  config::Scene scene_;
  std::unique_ptr<comm::CheckpointReader> cache_;
  std::map<std::size_t, micro::VolumeElement> packings_;
  std::map<std::size_t, micro::VolumeElement> confined_;
};

/// The bond strength factor of gp's element: the scene's bond_strength_factor in the weakened
/// block of the weak_element trigger, 1 elsewhere.
double bond_strength_factor_of_gp(const config::Scene& scene, std::size_t gp);

/// True when two scenes prepare the same VEs: same grains, preparation (the cache path aside),
/// contact law and packing count.
bool same_packings(const config::Scene& a, const config::Scene& b);

}  // namespace csm::app
