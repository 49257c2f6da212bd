// The multibody landing-roll model (spec section 5): the articulated aircraft of landing_system.hpp,
// the same controller objects as the reduced model sampled by a Simbody PeriodicEventHandler
// (sample and hold into a discrete variable the brake element reads), Simbody's integrators.
#pragma once

#include "models/landing_model.hpp"

namespace lgsim {

class MultibodyModel final : public LandingModel {
 public:
  [[nodiscard]] std::string name() const override { return "multibody"; }
  using LandingModel::run;
  /// A ground start's trim at the initial speed (LandingModel::checkStart).
  void checkStart(const LandingSetup& setup) const override;
  [[nodiscard]] RunRecord run(const LandingSetup& setup, BrakePort& brakes, OutputSink& rows,
                              ControlSink& samples) const override;

 private:
  /// multibody.coupling: multirate (multibody_model.cpp).
  [[nodiscard]] RunRecord runMultirate(const LandingSetup& setup, BrakePort& brakes, OutputSink& rows,
                                       ControlSink& samples) const;
};

}  // namespace lgsim
