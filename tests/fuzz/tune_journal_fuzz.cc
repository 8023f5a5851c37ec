// libFuzzer target: the tune journal reader (docs/tuning.md, "The journal, and resuming"), what
// `aerobat tune` replays from --journal. The inputs id is taken from the input's own first line (else a
// fixed one), so the fuzzer reaches the evaluation lines. An accepted journal must hold at most budget + 1
// evaluations of n finite log-gains and a finite cost, each number a C hexadecimal float that strtod reads
// whole to the same double (the sign read is the sign written); rewritten as tune rewrites it before
// appending (its first line, then each kept line), it must read back the same.
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <vector>

#include "aerobat/simulation/tune.h"
#include "fuzz_contract.h"

namespace {

constexpr const char* kFirstLine = "# aerobat tune journal: inputs=";
constexpr std::size_t kParameters = 8;  // both laws' parameter count (tuned_parameters)
constexpr int kBudget = 60;             // tune's default budget

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace sim = aerobat::simulation;
  aerobat::fuzz::run_contract(data, size, [](const std::string& text) {
    std::string id = "0123456789abcdef";
    const std::size_t prefix = std::strlen(kFirstLine);
    if (text.compare(0, prefix, kFirstLine) == 0) id = text.substr(prefix, 16);
    const sim::TuneJournal j = sim::parse_tune_journal(text, "fuzz.journal", id, kParameters, kBudget);
    if (j.lines.size() > static_cast<std::size_t>(kBudget) + 1) {
      aerobat::fuzz::contract_broken("journal accepted beyond the budget", std::to_string(j.lines.size()));
    }
    if (j.costs.size() > j.lines.size()) aerobat::fuzz::contract_broken("more costs than lines", "");
    for (const auto& [key, cost] : j.costs) {
      if (key.size() != kParameters) aerobat::fuzz::contract_broken("cost keyed by a vector of the wrong size", "");
      for (std::uint64_t bits : key) {
        double x = 0.0;
        std::memcpy(&x, &bits, sizeof x);
        if (!std::isfinite(x)) aerobat::fuzz::contract_broken("non-finite log-gain accepted", std::to_string(x));
      }
      if (!std::isfinite(cost)) aerobat::fuzz::contract_broken("non-finite cost accepted", std::to_string(cost));
    }
    // Each kept line's numbers as strtod, C's own reader of what %a writes, reads them.
    for (const std::string& line : j.lines) {
      std::istringstream words(line);
      std::vector<double> values;
      for (std::string word; words >> word;) {
        char* end = nullptr;
        values.push_back(std::strtod(word.c_str(), &end));
        if (end != word.c_str() + word.size()) aerobat::fuzz::contract_broken("number accepted that strtod does not read whole", word);
      }
      if (values.size() != kParameters + 1) aerobat::fuzz::contract_broken("line kept without n + 1 numbers", line);
      std::vector<std::uint64_t> key(kParameters);
      for (std::size_t i = 0; i < kParameters; ++i) std::memcpy(&key[i], &values[i], sizeof(double));
      const auto it = j.costs.find(key);
      if (it == j.costs.end()) aerobat::fuzz::contract_broken("log-gains read otherwise than strtod reads them", line);
      if (std::memcmp(&it->second, &values[kParameters], sizeof(double)) != 0) {
        aerobat::fuzz::contract_broken("cost read otherwise than strtod reads it", line);
      }
    }
    if (j.lines.empty() && text.find('\n') == std::string::npos) return;  // read as a new journal
    std::string rewritten = std::string(kFirstLine) + id + "; law=backstepping; budget=60; parameters=8\n";
    for (const std::string& line : j.lines) rewritten += line + "\n";
    sim::TuneJournal again;
    try {
      again = sim::parse_tune_journal(rewritten, "fuzz-rewritten.journal", id, kParameters, kBudget);
    } catch (const aerobat::InputError& e) {
      aerobat::fuzz::contract_broken("the rewritten journal is refused", e.what());
    }
    if (again.lines != j.lines || again.costs.size() != j.costs.size()) {
      aerobat::fuzz::contract_broken("the rewritten journal reads back otherwise", rewritten);
    }
    for (const auto& [key, cost] : j.costs) {
      const auto it = again.costs.find(key);
      if (it == again.costs.end() || std::memcmp(&it->second, &cost, sizeof cost) != 0) {
        aerobat::fuzz::contract_broken("the rewritten journal's costs differ", rewritten);
      }
    }
  });
  return 0;
}
