#pragma once
/// A toy history-dependent material point for testing the farms: isotropic elastic damage.
///
/// The committed history is the largest equivalent strain κ reached; a trial at F computes
/// κ_trial = max(κ, |sym(F) − I|) and damage d(κ_trial) without touching κ, so Newton trials
/// never accumulate history; commit adopts κ_trial and appends it to a history table whose
/// length grows (a variable row count, like a VE's contacts). Per-gp "grain" rows perturb the
/// stiffness so that states differ between gps. A busy loop gives it a cost; a failure mode
/// makes it throw, report non-convergence or hang, for the failure tests.
#include "comm/FarmPoint.hpp"

#include <boost/serialization/vector.hpp>

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace csm::comm::testing {

/// How a DamagePoint misbehaves on purpose.
enum class FailureMode : std::int64_t {
  none = 0,
  raise = 1,          ///< throws once κ_trial > failure_level
  not_converged = 2,  ///< ok == false when κ_trial − κ > failure_level (a step too large)
  hang = 3            ///< never returns once κ_trial > failure_level (for the watchdog)
};

/// Parameters of a DamagePoint.
struct DamageSettings {
  double lambda = 1.0e9, mu = 0.8e9;  ///< Lamé constants (Pa)
  double kappa0 = 1.0e-3;             ///< damage threshold
  double kappa_f = 4.0e-3;            ///< softening scale
  double cost_s = 0.0;                ///< busy time per evaluation
  FailureMode failure = FailureMode::none;
  double failure_level = 0.0;
  std::size_t grains = 3;  ///< rows of the grain table
};

class DamagePoint {
 public:
  DamagePoint() = default;
  DamagePoint(std::size_t gp, const DamageSettings& s) : s_(s), gp_(static_cast<std::int64_t>(gp)) {
    for (std::size_t g = 0; g < s.grains; ++g) {
      grain_x_.push_back(std::sin(1.0 + double(gp) * 0.37 + double(g)));
      grain_r_.push_back(1.0 + 0.1 * std::cos(double(gp * 7 + g)));
    }
  }

  macro::PointResponse evaluate(const macro::Tensor2& F, bool want_tangent) {
    burn();
    const macro::Tensor2 eps = 0.5 * (F + F.transpose()) - macro::Tensor2::Identity();
    trial_kappa_ = std::max(kappa_, eps.norm());
    has_trial_ = true;
    macro::PointResponse r;
    if (misbehaves(r)) return r;
    const double d = damage(trial_kappa_);
    const double scale = (1.0 - d) * (1.0 + 1e-3 * grain_mean());
    r.cauchy = scale * (s_.lambda * eps.trace() * macro::Tensor2::Identity() + 2.0 * s_.mu * eps);
    r.piola = r.cauchy;
    if (want_tangent) {
      r.has_tangent = true;
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j)
          for (int k = 0; k < 2; ++k)
            for (int l = 0; l < 2; ++l)
              r.tangent(2 * i + j, 2 * k + l) =
                  scale * (s_.lambda * (i == j) * (k == l) +
                           s_.mu * ((i == k) * (j == l) + (i == l) * (j == k)));
    }
    r.stats.void_ratio = d;
    r.stats.coordination = trial_kappa_;
    r.stats.broken_bonds = static_cast<std::int64_t>(history_.size());
    r.stats.dem_steps = 1;
    return r;
  }

  void commit() {
    if (!has_trial_) return;
    kappa_ = trial_kappa_;
    history_.push_back(kappa_);
    has_trial_ = false;
    bond_reported_ = false;
  }

  void rollback() {
    has_trial_ = false;
    bond_reported_ = false;
  }

  /// One "bond" per gp, reported broken by the first rupture pass of a step whose trial
  /// damages the point further (κ_trial > max(κ, κ0)); 0 after that within the step.
  std::int64_t break_overloaded_bonds() {
    if (!has_trial_ || bond_reported_ || trial_kappa_ <= std::max(kappa_, s_.kappa0)) return 0;
    bond_reported_ = true;
    return 1;
  }
  /// A damage law has no avalanches.
  std::int64_t allow_avalanche_starts() { return 0; }

  [[nodiscard]] double kappa() const { return kappa_; }
  [[nodiscard]] const std::vector<double>& history() const { return history_; }

  [[nodiscard]] micro::FlatState flatten() const {
    using micro::StateTable;
    micro::FlatState f;
    f.reals = {{StateTable::ve, "kappa", {kappa_}},
               {StateTable::ve, "lambda", {s_.lambda}},
               {StateTable::ve, "mu", {s_.mu}},
               {StateTable::ve, "kappa0", {s_.kappa0}},
               {StateTable::ve, "kappa_f", {s_.kappa_f}},
               {StateTable::ve, "cost_s", {s_.cost_s}},
               {StateTable::ve, "failure_level", {s_.failure_level}},
               {StateTable::grain, "x", grain_x_},
               {StateTable::grain, "r", grain_r_},
               {StateTable::contact, "kappa_history", history_}};
    f.ints = {{StateTable::ve, "gp", {gp_}},
              {StateTable::ve, "failure", {static_cast<std::int64_t>(s_.failure)}}};
    return f;
  }

  static DamagePoint unflatten(const micro::FlatState& f) {
    DamagePoint p;
    p.kappa_ = real(f, "kappa").at(0);
    p.s_.lambda = real(f, "lambda").at(0);
    p.s_.mu = real(f, "mu").at(0);
    p.s_.kappa0 = real(f, "kappa0").at(0);
    p.s_.kappa_f = real(f, "kappa_f").at(0);
    p.s_.cost_s = real(f, "cost_s").at(0);
    p.s_.failure_level = real(f, "failure_level").at(0);
    p.grain_x_ = real(f, "x");
    p.grain_r_ = real(f, "r");
    p.s_.grains = p.grain_x_.size();
    p.history_ = real(f, "kappa_history");
    p.gp_ = integer(f, "gp").at(0);
    p.s_.failure = static_cast<FailureMode>(integer(f, "failure").at(0));
    return p;
  }

  template <class Archive>
  void serialize(Archive& ar, unsigned /*version*/) {
    ar& s_.lambda& s_.mu& s_.kappa0& s_.kappa_f& s_.cost_s& s_.failure& s_.failure_level& s_.grains;
    ar& gp_& kappa_& grain_x_& grain_r_& history_;
  }

 private:
  [[nodiscard]] double damage(double k) const {
    return k <= s_.kappa0 ? 0.0 : 1.0 - (s_.kappa0 / k) * std::exp(-(k - s_.kappa0) / s_.kappa_f);
  }

  [[nodiscard]] double grain_mean() const {
    double sum = 0.0;
    for (std::size_t g = 0; g < grain_x_.size(); ++g) sum += grain_x_[g] * grain_r_[g];
    return grain_x_.empty() ? 0.0 : sum / double(grain_x_.size());
  }

  /// Spends cost_s of wall time, as a VE of that cost would.
  void burn() const {
    if (s_.cost_s <= 0.0) return;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(s_.cost_s);
    volatile double sink = 0.0;
    while (std::chrono::steady_clock::now() < end) sink = sink + 1.0;
  }

  /// Applies the failure mode; true when `r` is the (failed) answer.
  bool misbehaves(macro::PointResponse& r) const {
    switch (s_.failure) {
      case FailureMode::none:
        return false;
      case FailureMode::raise:
        if (trial_kappa_ > s_.failure_level)
          throw std::runtime_error("injected failure: kappa " + std::to_string(trial_kappa_) +
                                   " above " + std::to_string(s_.failure_level));
        return false;
      case FailureMode::not_converged:
        if (trial_kappa_ - kappa_ <= s_.failure_level) return false;
        r.ok = false;
        r.stats.converged = false;
        r.failure = "injected non-convergence: strain increment too large";
        return true;
      case FailureMode::hang:
        while (trial_kappa_ > s_.failure_level)
          std::this_thread::sleep_for(std::chrono::milliseconds(50));
        return false;
    }
    return false;
  }

  static const std::vector<double>& real(const micro::FlatState& f, const std::string& name) {
    for (const auto& c : f.reals)
      if (c.name == name) return c.values;
    throw std::invalid_argument("DamagePoint::unflatten: missing column " + name);
  }
  static const std::vector<std::int64_t>& integer(const micro::FlatState& f,
                                                  const std::string& name) {
    for (const auto& c : f.ints)
      if (c.name == name) return c.values;
    throw std::invalid_argument("DamagePoint::unflatten: missing column " + name);
  }

  DamageSettings s_;
  std::int64_t gp_ = 0;
  double kappa_ = 0.0;
  double trial_kappa_ = 0.0;
  bool has_trial_ = false;
  bool bond_reported_ = false;  ///< this step's rupture pass has reported the bond
  std::vector<double> grain_x_, grain_r_;
  std::vector<double> history_;
};

static_assert(FarmPoint<DamagePoint>);

}  // namespace csm::comm::testing
