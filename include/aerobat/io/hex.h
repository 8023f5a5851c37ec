// The 64-bit fingerprints every file records (planform, campaign, Monte Carlo spec, tuning inputs): the
// hash, and its text form of 16 lower-case hexadecimal digits. One hash, one writer and one reader, so
// the files cannot disagree on them.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace aerobat::io {

/// The 64-bit FNV-1a hash of the bytes of `text` (offset basis 14695981039346656037, prime
/// 1099511628211): not cryptographic, a fingerprint that tells two inputs apart.
std::uint64_t fnv1a_64(std::string_view text);

/// v as 16 lower-case hexadecimal digits, zero-padded ("%016llx").
std::string hex16(std::uint64_t v);

/// The value of exactly 16 hexadecimal digits (either case); nothing for any other text (a sign, a
/// "0x" prefix, fewer or more digits), which std::stoull alone would accept or misread.
std::optional<std::uint64_t> parse_hex16(const std::string& text);

}  // namespace aerobat::io
