// libFuzzer target: the tuned-gains file reader (docs/tuning.md, "The tuned-gains file"), what --gains
// reads on simulate, compare and montecarlo. An accepted file must hold the law's parameters, each finite
// and > 0, a known stop reason and at least one training scenario; written again by tuned_gains_yaml it
// must read back the same, and it must apply over a default scenario.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "aerobat/simulation/tune.h"
#include "fuzz_contract.h"

namespace {

using aerobat::simulation::TunedGains;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

bool same(const TunedGains& a, const TunedGains& b) {
  if (a.law != b.law || a.values.size() != b.values.size()) return false;
  for (std::size_t i = 0; i < a.values.size(); ++i) {
    if (!same_bits(a.values[i], b.values[i])) return false;
  }
  if (!same_bits(a.cost_before, b.cost_before) || !same_bits(a.cost_after, b.cost_after)) return false;
  if (a.evaluations != b.evaluations || a.stop_reason != b.stop_reason || a.seed != b.seed) return false;
  if (a.inputs_id != b.inputs_id || a.command != b.command || a.training.size() != b.training.size()) return false;
  for (std::size_t i = 0; i < a.training.size(); ++i) {
    if (a.training[i].file != b.training[i].file || a.training[i].fingerprint != b.training[i].fingerprint) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace sim = aerobat::simulation;
  aerobat::fuzz::run_contract(data, size, [](const std::string& text) {
    const TunedGains g = sim::parse_tuned_gains(text, "fuzz.yaml");
    if (g.values.size() != sim::tuned_parameters(g.law).size()) {
      aerobat::fuzz::contract_broken("gains file accepted with the wrong number of values", std::to_string(g.values.size()));
    }
    for (double v : g.values) {
      if (!(std::isfinite(v) && v > 0.0)) aerobat::fuzz::contract_broken("gain not finite and > 0", std::to_string(v));
    }
    if (!std::isfinite(g.cost_before) || !std::isfinite(g.cost_after)) {
      aerobat::fuzz::contract_broken("non-finite cost", std::to_string(g.cost_before) + " " + std::to_string(g.cost_after));
    }
    const auto& reasons = sim::tune_stop_reasons();
    if (std::find(reasons.begin(), reasons.end(), g.stop_reason) == reasons.end()) {
      aerobat::fuzz::contract_broken("unknown stop reason accepted", g.stop_reason);
    }
    if (g.training.empty()) aerobat::fuzz::contract_broken("gains file accepted without training scenarios", "");
    // What tune writes, the reader takes back unchanged: the file is the writer's format.
    const std::string written = sim::tuned_gains_yaml(g);
    TunedGains again;
    try {
      again = sim::parse_tuned_gains(written, "fuzz-rewritten.yaml");
    } catch (const aerobat::InputError& e) {
      aerobat::fuzz::contract_broken("the rewritten gains file is refused", std::string(e.what()) + " in:\n" + written);
    }
    again.source = g.source;
    if (!same(g, again)) aerobat::fuzz::contract_broken("the rewritten gains file reads back otherwise", written);
    // Over a default scenario (default gains of both laws), the file applies and its values are set (an
    // attitude_deg that is subnormal may round to 0 rad, as the scenario reader rounds it).
    sim::Scenario scenario;
    sim::apply_tuned_gains(g, scenario);
    for (double v : sim::parameter_values(scenario, g.law)) {
      if (!(std::isfinite(v) && v >= 0.0)) aerobat::fuzz::contract_broken("applied gain not finite and >= 0", std::to_string(v));
    }
  });
  return 0;
}
