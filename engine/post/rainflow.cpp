#include "engine/post/rainflow.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace floatsweep::engine::post {

std::vector<double> reversals(std::span<const double> x) {
  std::vector<double> out;
  if (x.empty()) return out;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]))
      throw std::invalid_argument("rainflow: non-finite sample at index " + std::to_string(i));
  }
  out.push_back(x[0]);
  // direction: +1 rising, -1 falling, 0 not yet known (a flat start)
  int direction = 0;
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double step = x[i] - out.back();
    if (step == 0.0) continue;
    const int d = step > 0.0 ? 1 : -1;
    if (d == direction) {
      out.back() = x[i];  // still going the same way: the last point was not a reversal
    } else {
      out.push_back(x[i]);  // the first move, or a turn at out.back()
      direction = d;
    }
  }
  return out;
}

std::vector<RainflowCycle> rainflow_of_reversals(std::span<const double> points) {
  std::vector<RainflowCycle> cycles;
  // The points not yet discarded: stack[base ..]. The starting point S of the standard is
  // always stack[base] (only step 5 discards it, and it moves S to the next point).
  std::vector<double> stack;
  stack.reserve(points.size());
  std::size_t base = 0;
  auto count = [&](double a, double b, double n) {
    cycles.push_back({std::abs(b - a), 0.5 * (a + b), n});
  };
  for (const double point : points) {
    stack.push_back(point);             // step 1
    while (stack.size() - base >= 3) {  // step 2
      const std::size_t n = stack.size();
      const double x = std::abs(stack[n - 1] - stack[n - 2]);
      const double y = std::abs(stack[n - 2] - stack[n - 3]);
      if (x < y) break;  // step 3a
      if (n - base == 3) {
        // step 5: Y holds S: a half cycle; S moves to Y's second point
        count(stack[base], stack[base + 1], 0.5);
        ++base;
      } else {
        // step 4: a full cycle; Y's peak and valley are discarded
        count(stack[n - 3], stack[n - 2], 1.0);
        stack[n - 3] = stack[n - 1];
        stack.resize(n - 2);
      }
    }
  }
  // step 6: the residue, every range not yet counted, as half cycles
  for (std::size_t i = base; i + 1 < stack.size(); ++i) count(stack[i], stack[i + 1], 0.5);
  return cycles;
}

std::vector<RainflowCycle> rainflow(std::span<const double> x) {
  const std::vector<double> r = reversals(x);
  return rainflow_of_reversals(r);
}

RangeHistogram range_histogram(std::span<const RainflowCycle> cycles, std::size_t bins) {
  RangeHistogram h;
  if (cycles.empty() || bins == 0) return h;
  double largest = 0.0;
  for (const auto& c : cycles) largest = std::max(largest, c.range);
  if (!(largest > 0.0)) largest = 1.0;  // only zero ranges: one unit-wide set of bins
  const double width = largest / static_cast<double>(bins);
  h.cycles.assign(bins, 0.0);
  for (std::size_t b = 0; b < bins; ++b) {
    h.range_lower.push_back(width * static_cast<double>(b));
    h.range_upper.push_back(b + 1 == bins ? largest : width * static_cast<double>(b + 1));
  }
  for (const auto& c : cycles) {
    auto b = static_cast<std::size_t>(std::ceil(c.range / width));
    b = b == 0 ? 0 : std::min(b - 1, bins - 1);
    h.cycles[b] += c.count;
  }
  return h;
}

}  // namespace floatsweep::engine::post
