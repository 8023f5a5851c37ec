// The closed loop's tests' shared pieces: the Nexus's controller as the scenarios build it.
#pragma once

#include "aerobat/control/backstepping.h"
#include "aerobat/control/lookup.h"
#include "aerobat/dynamics/vehicle.h"
#include "test_support.h"

namespace aerobat::testing {

/// The back-stepping controller of the Nexus (its fitted simple model, default gains, the
/// beta-coordinated look-up rule), with `plant`'s propeller.
inline control::BacksteppingController nexus_controller(const dynamics::Vehicle& plant) {
  const aero::AerodynamicConstants& c = nexus_constants();
  return control::BacksteppingController(
      control::ForceModel{c.simple, nexus().air_density_kg_m3, nexus().propeller->disc_area_m2(), nexus().mass->mass_kg},
      nexus().mass->inertia_B_kg_m2, plant.propeller(), control::ControllerGains{},
      control::make_lookup_rule("beta_coordinated"));
}

}  // namespace aerobat::testing
