#pragma once
/// The concept a material-point type must satisfy to live in a farm (local or MPI).
#include "macro/MaterialPoints.hpp"
#include "micro/FlatState.hpp"

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>

#include <concepts>

namespace csm::comm {

/// A history-dependent point: trial evaluation from its committed state, commit, rollback, the
/// rupture pass of a load step (macro::MaterialPoints::break_overloaded_bonds), the permission
/// to take avalanches as step starts (allow_avalanche_starts),
/// Boost.Serialization of its committed state (for migration between ranks) and a flat typed
/// form (for checkpoints). Default-constructible so that an archive can be loaded into it.
template <class P>
concept FarmPoint = std::default_initializable<P> && std::movable<P> &&
    requires(P p, const P& cp, const macro::Tensor2& F, bool want_tangent,
             const micro::FlatState& flat, boost::archive::binary_oarchive& oa,
             boost::archive::binary_iarchive& ia) {
  { p.evaluate(F, want_tangent) } -> std::same_as<macro::PointResponse>;
  p.commit();
  p.rollback();
  { p.break_overloaded_bonds() } -> std::convertible_to<std::int64_t>;
  { p.allow_avalanche_starts() } -> std::convertible_to<std::int64_t>;
  { cp.flatten() } -> std::same_as<micro::FlatState>;
  { P::unflatten(flat) } -> std::same_as<P>;
  oa << cp;
  ia >> p;
};

/// A farm point that also has explicit dynamics (macro::MaterialPoints::advance): its committed
/// state advances under a velocity gradient L for a time dt.
template <class P>
concept DynamicFarmPoint = FarmPoint<P> && requires(P p, const macro::Tensor2& L, double dt) {
  { p.advance(L, dt) } -> std::same_as<macro::PointResponse>;
};

}  // namespace csm::comm
