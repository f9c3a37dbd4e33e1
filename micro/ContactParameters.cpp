#include "micro/ContactParameters.hpp"

#include "micro/Require.hpp"

namespace csm::micro {

ContactParameters ContactParameters::from_dimensionless(double kappa, double kn_over_kt, double mu,
                                                        double normal_strength,
                                                        double shear_strength, double rolling_lever,
                                                        double nf, double sigma0,
                                                        double mean_radius) {
  require_positive(sigma0, "preparation pressure sigma0");
  require_positive(mean_radius, "mean radius");
  require_positive(kn_over_kt, "kn/kt");
  ContactParameters p;
  p.kn = kappa * sigma0;
  p.kt = p.kn / kn_over_kt;
  p.mu = mu;
  p.fnc = normal_strength * sigma0 * mean_radius;
  p.ftc = shear_strength * sigma0 * mean_radius;
  p.lr = rolling_lever * mu * mean_radius;
  p.Mc = p.fnc * p.lr;
  p.kr = p.kn * p.lr * p.lr;
  p.nf = nf;
  p.validate();
  return p;
}

void ContactParameters::validate() const {
  require_positive(kn, "contact kn");
  require_non_negative(kt, "contact kt");
  require_non_negative(kr, "contact kr");
  require_non_negative(mu, "contact friction mu");
  require_positive(fnc, "bond strength fnc");
  require_positive(ftc, "bond strength ftc");
  require_non_negative(lr, "rolling lever lr");
  // Mc = 0 is legal only without rolling resistance: the rolling term of ζ would divide by zero.
  if (kr > 0.0) require_positive(Mc, "rolling bond strength Mc (kr > 0)");
  require_positive(nf, "rupture exponent nf");
}

}  // namespace csm::micro
