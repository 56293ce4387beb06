#pragma once
// Latin hypercube sampling, identical on every platform: std::mt19937_64's sequence is
// fixed by the standard, but its distributions (uniform_real_distribution, shuffle's
// uniform_int_distribution) are not, so the mappings to [0, 1) and to an index are ours.

#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

namespace floatsweep::scheduler {

/// [0, 1) from the top 53 bits of a 64-bit integer: k * 2^-53.
double unit_interval(std::uint64_t bits);

/// Uniform in 0..n-1 (n > 0), without modulo bias: draws are rejected below 2^64 mod n.
std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t n);

/// `samples` points in [0, 1)^dimensions, as [sample][dimension]. Each dimension is cut
/// into `samples` equal strata and each stratum holds exactly one point. The draws, from
/// std::mt19937_64(seed), are, per dimension in order: a Fisher-Yates shuffle of the
/// strata 0..n-1 (for i = n-1 down to 1, swap i with uniform_below(i + 1)), then for each
/// sample k in order u = unit_interval(draw), point (stratum[k] + u) / n.
std::vector<std::vector<double>> latin_hypercube(std::size_t samples, std::size_t dimensions,
                                                 std::uint64_t seed);

}  // namespace floatsweep::scheduler
