#pragma once
/// The bonded contact law with rolling resistance for one contact (stateless; the caller owns
/// the contact's state: bond flag, tangential force, rolling moment).
///
/// Sign conventions: n points from grain i to grain j, t = ẑ × n; fn > 0 is compression; ft and
/// M act on j (−ft, −M on i). Rupture criterion of an intact bond, with the normal force counted
/// positive in tension (compression strengthens the bond):
///   ζ = −fn/fnc + (|ft|/ftc)^nf + (|M|/Mc)^nf > 1  ⇒  the bond breaks, for good.
/// An unbonded contact carries no tension (it is lost when the overlap vanishes), obeys Coulomb
/// |ft| ≤ μ·fn and the rolling cap |M| ≤ ℓr·fn.
#include "micro/ContactParameters.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace csm::micro {

/// What happened to a contact during one force update.
enum class ContactOutcome : std::uint8_t { active, lost };

/// The contact law constants with the reciprocals the rupture test uses (built once per run).
struct BondedContactLaw {
  explicit BondedContactLaw(const ContactParameters& p)
      : kn(p.kn),
        kt(p.kt),
        kr(p.kr),
        mu(p.mu),
        lr(p.lr),
        nf(p.nf),
        inv_fnc(1.0 / p.fnc),
        inv_ftc(1.0 / p.ftc),
        inv_Mc(p.Mc > 0.0 ? 1.0 / p.Mc : 0.0) {}

  /// |x|^nf, with the common nf = 1 and nf = 2 without pow.
  [[nodiscard]] double power(double x) const {
    x = std::fabs(x);
    if (nf == 2.0) return x * x;
    if (nf == 1.0) return x;
    return std::pow(x, nf);
  }

  /// ζ of a bond carrying fn (compression positive), ft and M.
  [[nodiscard]] double rupture_index(double fn, double ft, double M) const {
    return -fn * inv_fnc + power(ft * inv_ftc) + power(M * inv_Mc);
  }

  /// Advances one contact by a step: `overlap` is r_i + r_j − d, `dut` the objective tangential
  /// relative displacement of j's contact point over the step, `dtheta` the relative rotation
  /// θ_j − θ_i over the step. Returns the elastic normal force in `fn`; sets `broke` when an
  /// intact bond failed in this step. With `hold_bonds` set, an intact bond never breaks here,
  /// whatever ζ: the macro side then decides the ruptures between its solves (VolumePoint).
  ContactOutcome update(double overlap, double dut, double dtheta, std::uint8_t& bonded, double& ft,
                        double& M, double& fn, bool& broke) const {
    fn = kn * overlap;
    ft -= kt * dut;
    M -= kr * dtheta;
    broke = false;
    if (bonded) {
      if (hold_bonds || rupture_index(fn, ft, M) <= 1.0) return ContactOutcome::active;
      bonded = 0;
      broke = true;
    }
    if (overlap <= 0.0) {
      ft = 0.0;
      M = 0.0;
      fn = 0.0;
      return ContactOutcome::lost;
    }
    const double ft_max = mu * fn, M_max = lr * fn;
    ft = std::clamp(ft, -ft_max, ft_max);
    M = std::clamp(M, -M_max, M_max);
    return ContactOutcome::active;
  }

  double kn, kt, kr, mu, lr, nf;
  double inv_fnc, inv_ftc, inv_Mc;
  bool hold_bonds = false;
};

}  // namespace csm::micro
