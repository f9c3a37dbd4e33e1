#pragma once
/// The scene's derived defaults and the constraints between its keys, applied after the walk.
#include "config/ReadContext.hpp"
#include "config/Scene.hpp"

#include <string>

namespace csm::config {

/// Fills the defaults that depend on other keys (the name from the file's, preparation.pressure
/// from the confinement), then checks the constraints that involve several keys; a violation is
/// a SceneError that blames the key the file gave.
void resolve(Scene& s, const ReadContext& ctx, const std::string& default_name);

}  // namespace csm::config
