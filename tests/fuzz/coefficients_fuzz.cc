// libFuzzer target: the coefficients reader (docs/coefficients-format.md).
#include <cmath>

#include "aerobat/aero/coefficients_file.h"
#include "fuzz_contract.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  aerobat::fuzz::run_contract(data, size, [](const std::string& text) {
    const aerobat::aero::AerodynamicConstants c = aerobat::aero::parse_coefficients(text, "fuzz.yaml");
    // Accepted constants are within the documented plausibility bounds, so every force is finite.
    for (const auto& s : c.strips) {
      const double K = 0.5 * c.air_density_kg_m3 * s.width_m * s.chord_m * s.k_F;
      if (!std::isfinite(K * 340.0 * 340.0)) aerobat::fuzz::contract_broken("implausible strip accepted", s.surface);
    }
  });
  return 0;
}
