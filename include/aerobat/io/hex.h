// The text form of the 64-bit fingerprints every file records (planform, campaign, Monte Carlo spec):
// 16 lower-case hexadecimal digits. One writer and one reader, so the files cannot disagree on it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace aerobat::io {

/// v as 16 lower-case hexadecimal digits, zero-padded ("%016llx").
std::string hex16(std::uint64_t v);

/// The value of exactly 16 hexadecimal digits (either case); nothing for any other text (a sign, a
/// "0x" prefix, fewer or more digits), which std::stoull alone would accept or misread.
std::optional<std::uint64_t> parse_hex16(const std::string& text);

}  // namespace aerobat::io
