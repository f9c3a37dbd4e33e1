#pragma once
/// The bonded contact law's constants in dimensional SI units per unit thickness (owned by value).
namespace csm::micro {

/// Stiffnesses, friction and bond strengths of every grain-grain contact of a VE.
///
/// Forces are per unit thickness: fnc, ftc in N/m, kn and kt (force per overlap) in Pa; moments
/// are N·m/m = N, so Mc and kr (moment per radian) are in N.
struct ContactParameters {
  double kn = 0.0;   ///< normal stiffness, N/m per m of overlap (Pa)
  double kt = 0.0;   ///< tangential stiffness (Pa)
  double kr = 0.0;   ///< rolling stiffness, moment per radian of relative rotation (N)
  double mu = 0.0;   ///< Coulomb friction coefficient of unbonded contacts
  double fnc = 0.0;  ///< normal (tensile) bond strength (N/m)
  double ftc = 0.0;  ///< tangential bond strength (N/m)
  double Mc = 0.0;   ///< rolling bond strength (N)
  double lr = 0.0;   ///< rolling lever arm ℓr: |M| ≤ ℓr·fn once unbonded (m)
  double nf = 2.0;   ///< exponent of the shear and rolling terms of the rupture criterion

  /// The paper's dimensionless Table 1 (DESIGN.md normalisation) turned into SI values:
  ///   kn = κ·σ0, kt = kn/(kn/kt), fnc = normal_strength·σ0·⟨a⟩, ftc = shear_strength·σ0·⟨a⟩,
  ///   ℓr = rolling_lever·μ·⟨a⟩, Mc = fnc·ℓr, kr = kn·ℓr².
  /// σ0 is the preparation pressure (Pa) and ⟨a⟩ the mean grain radius (m).
  static ContactParameters from_dimensionless(double kappa, double kn_over_kt, double mu,
                                              double normal_strength, double shear_strength,
                                              double rolling_lever, double nf, double sigma0,
                                              double mean_radius);

  /// Throws std::invalid_argument naming the first non-physical value.
  void validate() const;

  template <class Archive>
  void serialize(Archive& ar, unsigned /*version*/) {
    ar& kn& kt& kr& mu& fnc& ftc& Mc& lr& nf;
  }
};

}  // namespace csm::micro
