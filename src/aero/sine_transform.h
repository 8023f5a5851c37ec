// The discrete sine transform DST-I by the FFT, for the Newton solver's structured path
// (newton_solver.cc): y_m = sum_{i=1..n} x_i sin(pi i m / (n+1)), m = 1..n, which is y = S x with the
// sine matrix S of docs/lifting-line.md, section 2, in O(n log n) for every n. Private to src/aero/.
#pragma once

#include <unsupported/Eigen/FFT>

#include <Eigen/Core>
#include <cmath>
#include <complex>
#include <map>
#include <utility>
#include <vector>

#include "aerobat/math/scalar.h"

namespace aerobat::aero {

namespace sine_transform_detail {

/// Eigen's FFT (kissfft) works in radix stages; a length with a large prime factor p costs O(L p). Above
/// this factor the transform goes through Bluestein's chirp-z convolution instead, O(M log M) with M the
/// power of two >= 2L - 1 (L = 2(n+1): n = 640 gives L = 2 x 641, which kissfft takes 40 times longer
/// than the convolution).
constexpr int kLargestDirectPrimeFactor = 64;

inline int largest_prime_factor(int value) {
  int largest = 1;
  for (int p = 2; p * p <= value; ++p) {
    while (value % p == 0) {
      largest = p;
      value /= p;
    }
  }
  return value > 1 ? value : largest;
}

/// Bluestein's algorithm for the length-L DFT X_k = sum_j x_j exp(-2 pi i j k / L): with
/// j k = (j^2 + k^2 - (k - j)^2) / 2, X_k = c_k sum_j (x_j c_j) conj(c_{k-j}), c_j = exp(-i pi j^2 / L),
/// a convolution done by FFTs of length M (Bluestein 1970, docs/references.md).
struct Chirp {
  int length = 0, padded = 0;
  std::vector<std::complex<double>> chirp;            ///< c_j, j = 0..L-1 (j^2 reduced mod 2L: exact phase)
  std::vector<std::complex<double>> kernel_spectrum;  ///< FFT_M of conj(c_|m|), m wrapped to [0, M)
};

inline const Chirp& chirp_for(int length, Eigen::FFT<double>& fft) {
  thread_local std::map<int, Chirp> cache;
  if (const auto found = cache.find(length); found != cache.end()) return found->second;
  // Built whole before it enters the cache, so a throw (an allocation) leaves no half-built entry.
  Chirp c;
  c.length = length;
  c.padded = 1;
  while (c.padded < 2 * length - 1) c.padded *= 2;
  c.chirp.resize(length);
  for (long long j = 0; j < length; ++j) {
    const double phase = math::kPi * static_cast<double>((j * j) % (2LL * length)) / length;
    c.chirp[j] = std::complex<double>(std::cos(phase), -std::sin(phase));
  }
  std::vector<std::complex<double>> kernel(c.padded, 0.0);
  kernel[0] = std::conj(c.chirp[0]);
  for (int m = 1; m < length; ++m) kernel[m] = kernel[c.padded - m] = std::conj(c.chirp[m]);
  fft.fwd(c.kernel_spectrum, kernel);
  return cache.emplace(length, std::move(c)).first->second;
}

}  // namespace sine_transform_detail

/// y = S x, S_im = sin(i m pi / (n+1)) (i, m = 1..n), through one FFT of length L = 2(n+1): the odd
/// extension v = (0, x_1..x_n, 0, -x_n..-x_1) has V_m = sum_k v_k exp(-i pi k m / (n+1)) = -2i (S x)_m.
/// Thread-safe: each thread keeps its own FFT plans.
inline void sine_transform(const Eigen::VectorXd& x, Eigen::VectorXd& y) {
  namespace detail = sine_transform_detail;
  const int n = static_cast<int>(x.size());
  const int length = 2 * (n + 1);
  thread_local Eigen::FFT<double> real_fft, complex_fft;
  thread_local std::vector<double> extended;
  thread_local std::vector<std::complex<double>> work, spectrum;
  y.resize(n);
  if (detail::largest_prime_factor(length) <= detail::kLargestDirectPrimeFactor) {
    real_fft.SetFlag(Eigen::FFT<double>::HalfSpectrum);
    extended.assign(length, 0.0);
    for (int i = 0; i < n; ++i) {
      extended[i + 1] = x[i];
      extended[length - 1 - i] = -x[i];
    }
    real_fft.fwd(spectrum, extended);
    for (int m = 0; m < n; ++m) y[m] = -0.5 * spectrum[m + 1].imag();
    return;
  }
  const detail::Chirp& c = detail::chirp_for(length, complex_fft);
  work.assign(c.padded, 0.0);
  for (int i = 0; i < n; ++i) {
    work[i + 1] = x[i] * c.chirp[i + 1];
    work[length - 1 - i] = -x[i] * c.chirp[length - 1 - i];
  }
  complex_fft.fwd(spectrum, work);
  for (int k = 0; k < c.padded; ++k) spectrum[k] *= c.kernel_spectrum[k];
  complex_fft.inv(work, spectrum);  // scaled by 1/M
  for (int m = 0; m < n; ++m) y[m] = -0.5 * (c.chirp[m + 1] * work[m + 1]).imag();
}

}  // namespace aerobat::aero
