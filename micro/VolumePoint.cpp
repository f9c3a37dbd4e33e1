#include "micro/VolumePoint.hpp"

#include "micro/CellFlow.hpp"
#include "micro/CondensedTangent.hpp"
#include "micro/ContactLinearisation.hpp"
#include "micro/ContactTangent.hpp"
#include "micro/IncrementSolver.hpp"
#include "micro/QuasiStaticDriver.hpp"
#include "micro/RelaxedFluctuations.hpp"
#include "micro/RuptureIndices.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace csm::micro {

VolumePoint::VolumePoint(VolumeElement committed, const ContactParameters& contact,
                         const DynamicsSettings& dynamics, const TangentSettings& tangent)
    : committed_(std::move(committed)), contact_(contact), dynamics_(dynamics), tangent_(tangent) {
  contact_.validate();
  dynamics_.validate();
  tangent_.validate();
  committed_.check_consistency();
}

bool VolumePoint::trial_answers(const Eigen::Matrix2d& F) const {
  return trial_ && trial_response_.converged &&
         std::memcmp(F.data(), trial_F_.data(), sizeof(double) * 4) == 0;
}

VeResponse VolumePoint::evaluate(const Eigen::Matrix2d& F, bool want_tangent) {
  const auto start = std::chrono::steady_clock::now();
  VeResponse r;
  if (trial_answers(F)) {
    r = trial_response_;
    r.dem_steps = 0;
    r.avalanche = false;  // counted once, by the evaluation that ran it
  } else {
    // A failed trial is no state to continue from: that iterate starts from the committed one.
    const bool from_trial =
        dynamics_.trial_start == TrialStart::last_trial && trial_ && trial_response_.converged;
    // After a rupture pass the bonds break where they were overloaded: in the converged trial,
    // which relaxes with them broken, and is the start of the step's later trials.
    const bool after_rupture = !from_trial && rupture_start_pending_ && trial_;
    const VolumeElement& start_state = step_start_ ? *step_start_ : committed_;
    // Two prvalues: with the const state as one branch the moved trial would be copied.
    VolumeElement trial =
        with_step_ruptures(from_trial || after_rupture ? VolumeElement(std::move(*trial_))
                                                       : VolumeElement(start_state));
    // A quasi-static trial starts at rest: the velocities a dynamic relaxation ended with are
    // the solver's, not the material's, and carried into the next run they make its answer
    // depend on them (a creeping band VE then avalanches at some F and not at a neighbouring
    // one, which no Newton solve can follow: docs/micro.md, "Driving one evaluation").
    trial.grains.stop();
    NeighbourList list = from_trial || after_rupture
                             ? std::move(trial_list_)
                             : (step_start_ ? step_start_list_ : committed_list_);
    const bool predicted = dynamics_.trial_start == TrialStart::predicted && !from_trial &&
                           !after_rupture && !step_start_;
    const std::optional<Eigen::VectorXd> fluctuation =
        predicted ? predicted_fluctuation(F) : std::nullopt;
    r = relax(trial, F, list, fluctuation ? &*fluctuation : nullptr);
    if (dynamics_.hold_ruptures && r.converged) {
      const std::vector<double> zeta = rupture_indices(trial, contact_);
      r.largest_rupture_index = zeta.empty() ? 0.0 : *std::max_element(zeta.begin(), zeta.end());
    }
    rupture_start_pending_ = false;
    // A trial from the step's start that held past the windows is an avalanche when the
    // macro side allows them; before that it is remembered, so that allowing them knows
    // whether the attempt would be answered differently.
    const bool past_fold = !from_trial && !after_rupture && held_past_windows(r);
    held_past_windows_ = held_past_windows_ || past_fold;
    r.avalanche = avalanche_starts_ && past_fold;
    if ((after_rupture && r.converged) || r.avalanche) {
      step_start_ = trial;
      step_start_list_ = list;
    }
    trial_ = std::move(trial);
    trial_list_ = std::move(list);
    trial_F_ = F;
  }
  if (r.converged && want_tangent && !r.has_tangent) {
    if (tangent_.kind == TangentKind::numerical) {
      r.has_tangent = numerical_tangent(*trial_, F, r.piola, r);
    } else {
      r.tangent = step_tangent(*trial_);
      r.has_tangent = true;
    }
  }
  trial_response_ = r;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}

bool VolumePoint::held_past_windows(const VeResponse& r) const {
  return dynamics_.avalanche_windows > 0 && r.converged &&
         r.hold_steps > static_cast<std::int64_t>(dynamics_.avalanche_windows) *
                            static_cast<std::int64_t>(dynamics_.hold_window);
}

VeResponse VolumePoint::relax(VolumeElement& ve, const Eigen::Matrix2d& F, NeighbourList& list,
                              const Eigen::VectorXd* fluctuation) const {
  return solve_increment(ve, F, contact_, dynamics_, tangent_factors_, nullptr, &list, fluctuation);
}

std::optional<Eigen::VectorXd> VolumePoint::predicted_fluctuation(const Eigen::Matrix2d& F) {
  if (!committed_rates_) committed_rates_ = grain_fluctuation_rates(committed_, contact_);
  if (!*committed_rates_) return std::nullopt;
  const Eigen::Matrix2d dF = F - committed_.deformation_gradient();
  const Eigen::Vector4d dF_components(dF(0, 0), dF(0, 1), dF(1, 0), dF(1, 1));  // at 2k+l
  return Eigen::VectorXd(**committed_rates_ * dF_components);
}

Eigen::Matrix4d VolumePoint::analytical_tangent(const VolumeElement& trial) const {
  if (tangent_.kind == TangentKind::condensed) {
    if (const auto A = condensed_tangent(trial, contact_, &tangent_factors_)) return *A;
  }
  return contact_tangent(trial, contact_);
}

Eigen::Matrix4d VolumePoint::step_tangent(const VolumeElement& trial) {
  if (!tangent_.reuse_while_status_holds) return analytical_tangent(trial);
  std::vector<std::uint64_t> status = status_signature(linearise_contacts(trial, contact_));
  if (step_tangent_ && status == step_tangent_status_) return *step_tangent_;
  step_tangent_ = analytical_tangent(trial);
  step_tangent_status_ = std::move(status);
  return *step_tangent_;
}

bool VolumePoint::numerical_tangent(const VolumeElement& trial, const Eigen::Matrix2d& F,
                                    const Eigen::Matrix2d& P, VeResponse& r) const {
  const double h = tangent_.perturbation;
  const bool central = tangent_.scheme == DifferenceScheme::central;
  const auto perturbed_piola = [&](int k, double sign, Eigen::Matrix2d& out) {
    VolumeElement copy = trial;
    copy.grains.stop();  // as every trial: from rest
    NeighbourList list = trial_list_;
    Eigen::Matrix2d Fp = F;
    Fp(k / 2, k % 2) += sign * h;
    const VeResponse rp = relax(copy, Fp, list);
    r.dem_steps += rp.dem_steps;
    r.implicit_iterations += rp.implicit_iterations;
    if (!rp.converged) {
      r.converged = false;
      r.failure = "numerical tangent: " + rp.failure;
    }
    out = rp.piola;
    return rp.converged;
  };
  for (int k = 0; k < 4; ++k) {
    Eigen::Matrix2d plus, minus = P;
    if (!perturbed_piola(k, 1.0, plus)) return false;
    if (central && !perturbed_piola(k, -1.0, minus)) return false;
    const Eigen::Matrix2d column = (plus - minus) / (central ? 2.0 * h : h);
    for (int m = 0; m < 4; ++m) r.tangent(m, k) = column(m / 2, m % 2);
  }
  return true;
}

VolumeElement VolumePoint::with_step_ruptures(VolumeElement from) const {
  auto& c = from.contacts;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c.bonded[k]) continue;
    const std::pair<std::int32_t, std::int32_t> pair(c.i[k], c.j[k]);
    if (!std::binary_search(step_ruptures_.begin(), step_ruptures_.end(), pair)) continue;
    c.bonded[k] = 0;
    ++from.broken_bonds;
  }
  return from;
}

std::int64_t VolumePoint::break_overloaded_bonds() {
  if (!trial_ || !trial_response_.converged) return 0;
  const auto& c = trial_->contacts;
  const std::vector<double> zeta = rupture_indices(*trial_, contact_);
  std::int64_t added = 0;
  for (std::size_t k = 0; k < c.size(); ++k) {
    if (!c.bonded[k] || zeta[k] <= 1.0) continue;
    step_ruptures_.emplace_back(c.i[k], c.j[k]);
    ++added;
  }
  std::sort(step_ruptures_.begin(), step_ruptures_.end());
  if (added > 0) {
    trial_response_.converged = false;  // the trial no longer answers
    rupture_start_pending_ = true;
  }
  return added;
}

VeResponse VolumePoint::advance(const Eigen::Matrix2d& L, double dt) {
  rollback();
  committed_rates_.reset();
  return advance_cell(committed_, L, dt, contact_, dynamics_, &committed_list_);
}

void VolumePoint::commit() {
  if (!trial_) throw std::logic_error("VolumePoint::commit: no trial to commit");
  committed_ = std::move(*trial_);
  committed_rates_.reset();
  committed_list_ = std::move(trial_list_);
  rollback();
  avalanche_starts_ = false;
}

}  // namespace csm::micro
