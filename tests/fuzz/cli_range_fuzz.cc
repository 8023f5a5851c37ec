// libFuzzer target: the command line's range and shard options (--alpha, --speed, ... and --shard).
#include "aerobat/io/range.h"
#include "aerobat/simulation/monte_carlo.h"
#include "fuzz_contract.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  aerobat::fuzz::run_contract(data, size, [](const std::string& text) {
    const aerobat::io::NumberRange r = aerobat::io::parse_range(text, "--speed", 0.0, 200.0, "m/s");
    const std::vector<double> values = r.values();
    if (values.empty() || values.size() > 100001) aerobat::fuzz::contract_broken("range with no or too many values", text);
    for (double v : values) {
      if (!(v >= 0.0 && v <= 200.0 + 1e-9 * 200.0)) aerobat::fuzz::contract_broken("range value out of bounds", text);
    }
  });
  aerobat::fuzz::run_contract(data, size, [](const std::string& text) {
    (void)aerobat::io::parse_alpha_range(text, "--alpha").angles_rad();
  });
  aerobat::fuzz::run_contract(data, size, [](const std::string& text) {
    const aerobat::simulation::Shard s = aerobat::simulation::parse_shard(text, "--shard");
    if (s.index < 1 || s.index > s.count || s.count > aerobat::simulation::kMaxShards) {
      aerobat::fuzz::contract_broken("shard accepted out of range", text);
    }
  });
  return 0;
}
