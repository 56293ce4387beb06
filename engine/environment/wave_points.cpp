#include "engine/environment/wave_points.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace floatsweep::engine::environment {

namespace {

// The two kernels are compiled for AVX-512 as well as FLOATSWEEP_VECTOR_CLONES' AVX2 and
// baseline: their loops run over the kLanes = 8 points of a batch, one register of AVX-512.
// Each lane does the same operations in every version, so the AVX-512 and AVX2 versions give
// the same bits (both with FMA), the baseline the same to round-off.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define FLOATSWEEP_LANE_CLONES \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define FLOATSWEEP_LANE_CLONES
#endif

constexpr int kLanes = WavePoints::kLanes;
constexpr double kInf = std::numeric_limits<double>::infinity();

// The Taylor series below are cut where the Lagrange remainder is below 2^-54 of the result
// (half the rounding of the result itself). Tier 1, |x| <= 2^-8: e^x to x^5 (remainder
// x^6/6! e^x < 5e-18), cos to x^4 (x^6/6!), sin to x^5 (x^7/7!). Tier 2, |x| <= 2^-5: e^x to x^7
// (x^8/8! e^x < 2.4e-17), cos to x^6 (x^8/8! < 2.3e-17), sin to x^7 (x^9/9!). Tier 3,
// |x| <= 2^-3: e^x to x^10 (x^11/11! e^x < 4e-18), cos to x^10 (x^12/12!), sin to x^9
// (x^11/11! < 3e-18). A larger step is computed afresh. Tier 0: no step.
constexpr double kLargeStep = 1.0 / 8.0;

int tier(double x_max) {
  if (x_max == 0.0) return 0;
  if (x_max <= 1.0 / 256.0) return 1;
  return x_max <= 1.0 / 32.0 ? 2 : 3;
}

/// cos x and sin x of the tier.
template <int Tier>
[[gnu::always_inline]] inline void cos_sin(double x, double& c, double& s) {
  const double x2 = x * x;
  if constexpr (Tier == 1) {
    c = 1.0 + x2 * (-1.0 / 2 + x2 * (1.0 / 24));
    s = x * (1.0 + x2 * (-1.0 / 6 + x2 * (1.0 / 120)));
  } else if constexpr (Tier == 2) {
    c = 1.0 + x2 * (-1.0 / 2 + x2 * (1.0 / 24 + x2 * (-1.0 / 720)));
    s = x * (1.0 + x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040))));
  } else {
    c = 1.0 + x2 * (-1.0 / 2 + x2 * (1.0 / 24 + x2 * (-1.0 / 720 +
                                                      x2 * (1.0 / 40320 + x2 * (-1.0 / 3628800)))));
    s = x * (1.0 + x2 * (-1.0 / 6 + x2 * (1.0 / 120 + x2 * (-1.0 / 5040 + x2 * (1.0 / 362880)))));
  }
}

/// e^x and e^-x of the tier, from the even and odd parts of the series.
template <int Tier>
[[gnu::always_inline]] inline void exp_pair(double x, double& plus, double& minus) {
  const double x2 = x * x;
  double even, odd;
  if constexpr (Tier == 1) {
    even = 1.0 + x2 * (1.0 / 2 + x2 * (1.0 / 24));
    odd = x * (1.0 + x2 * (1.0 / 6 + x2 * (1.0 / 120)));
  } else if constexpr (Tier == 2) {
    even = 1.0 + x2 * (1.0 / 2 + x2 * (1.0 / 24 + x2 * (1.0 / 720)));
    odd = x * (1.0 + x2 * (1.0 / 6 + x2 * (1.0 / 120 + x2 * (1.0 / 5040))));
  } else {
    even =
        1.0 + x2 * (1.0 / 2 +
                    x2 * (1.0 / 24 + x2 * (1.0 / 720 + x2 * (1.0 / 40320 + x2 * (1.0 / 3628800)))));
    odd = x * (1.0 + x2 * (1.0 / 6 + x2 * (1.0 / 120 + x2 * (1.0 / 5040 + x2 * (1.0 / 362880)))));
  }
  plus = even + odd;
  minus = even - odd;
}

// The sea floor's image term against the direct one, Q / E = e^{-2k(z' + h)}, is below 2^-60
// for 2 k (z' + h) > 60 ln 2: Q is left out there, which changes nothing in double.
constexpr double kBottomNegligible = 30.0 * std::numbers::ln2;
// Components with k h above this have e^{-2kh} < 1e-304: Q is left out for them too (the
// whole component is then below 2 e^{-kh} of its amplitude at the sea floor).
constexpr double kBottomKh = 350.0;
// E is kept only where k |z'| <= 600, far from the subnormal range (e^-708).
constexpr double kLargestDecay = 600.0;
// T is carried by e^{i omega dt} (1 + i omega (dt' - dt)) when the step dt' differs from dt by
// omega_max |dt' - dt| <= 1e-8: the linear factor is then exact to (1e-8)^2 / 2.
constexpr double kStepChange = 1e-8;
constexpr int kTimeResync = 64;

template <int Tier>
[[gnu::always_inline]] inline void carry_phase_loop(
    int from, int to, const double* __restrict k, const double* __restrict t_re,
    const double* __restrict t_im, double* __restrict h_re, double* __restrict h_im,
    const double* __restrict ds, double* __restrict eta) {
  double acc[kLanes];
  for (int l = 0; l < kLanes; ++l) acc[l] = eta[l];
  for (int j = from; j < to; ++j) {
    const double kj = k[j], tr = t_re[j], ti = t_im[j];
    double* __restrict hr = h_re + j * kLanes;
    double* __restrict hi = h_im + j * kLanes;
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
      double a = hr[l], b = hi[l];
      if constexpr (Tier > 0) {
        // H e^{-i x}, x = k ds
        double c, s;
        cos_sin<Tier>(kj * ds[l], c, s);
        const double ar = a * c + b * s, bi = b * c - a * s;
        hr[l] = ar;
        hi[l] = bi;
        a = ar;
        b = bi;
      }
      acc[l] += a * tr - b * ti;
    }
  }
  for (int l = 0; l < kLanes; ++l) eta[l] = acc[l];
}

/// Carries H (per component, lane) by e^{-i k ds} and sums eta = Re sum H T per lane.
FLOATSWEEP_LANE_CLONES void carry_phase(int n, int tier, const double* k, const double* t_re,
                                        const double* t_im, double* h_re, double* h_im,
                                        const double* ds, double* eta) {
  for (int l = 0; l < kLanes; ++l) eta[l] = 0.0;
  switch (tier) {
    case 0:
      carry_phase_loop<0>(0, n, k, t_re, t_im, h_re, h_im, ds, eta);
      break;
    case 1:
      carry_phase_loop<1>(0, n, k, t_re, t_im, h_re, h_im, ds, eta);
      break;
    case 2:
      carry_phase_loop<2>(0, n, k, t_re, t_im, h_re, h_im, ds, eta);
      break;
    default:
      carry_phase_loop<3>(0, n, k, t_re, t_im, h_re, h_im, ds, eta);
  }
}

struct Sums {
  double u_h[kLanes] = {}, w[kLanes] = {}, a_h[kLanes] = {}, a_w[kLanes] = {};
};

template <int Tier, bool Image>
[[gnu::always_inline]] inline void carry_depth_loop(
    int from, int to, const double* __restrict k, const double* __restrict omega,
    const double* __restrict t_re, const double* __restrict t_im, const double* __restrict h_re,
    const double* __restrict h_im, double* __restrict e_all, double* __restrict q_all,
    const double* __restrict dz, Sums& out) {
  double u_h[kLanes], w[kLanes], a_h[kLanes], a_w[kLanes];
  for (int l = 0; l < kLanes; ++l) {
    u_h[l] = out.u_h[l];
    w[l] = out.w[l];
    a_h[l] = out.a_h[l];
    a_w[l] = out.a_w[l];
  }
  for (int j = from; j < to; ++j) {
    const double kj = k[j], om = omega[j], tr = t_re[j], ti = t_im[j];
    const double* __restrict hr = h_re + j * kLanes;
    const double* __restrict hi = h_im + j * kLanes;
    double* __restrict e = e_all + j * kLanes;
    double* __restrict q = q_all + j * kLanes;
#pragma omp simd
    for (int l = 0; l < kLanes; ++l) {
      // E e^{x} and Q e^{-x}, x = k dz'
      double en = e[l], qn = 0.0;
      if constexpr (Image) qn = q[l];
      if constexpr (Tier > 0) {
        double plus, minus;
        exp_pair<Tier>(kj * dz[l], plus, minus);
        en *= plus;
        e[l] = en;
        if constexpr (Image) {
          qn *= minus;
          q[l] = qn;
        }
      }
      // omega times the cosh and sinh depth factors (E and Q carry omega / (1 - e^{-2kh}))
      const double f = en + qn, g = en - qn;
      const double yr = hr[l] * tr - hi[l] * ti, yi = hr[l] * ti + hi[l] * tr;
      u_h[l] += f * yr;
      a_h[l] -= (om * f) * yi;
      w[l] -= g * yi;
      a_w[l] -= (om * g) * yr;
    }
  }
  for (int l = 0; l < kLanes; ++l) {
    out.u_h[l] = u_h[l];
    out.w[l] = w[l];
    out.a_h[l] = a_h[l];
    out.a_w[l] = a_w[l];
  }
}

/// Carries E of components [0, n) by e^{k dz'}, Q of [0, n_image) by e^{-k dz'}, and sums the
/// kinematics (the image term Q only below n_image).
FLOATSWEEP_LANE_CLONES void carry_depth(int n, int n_image, int tier, const double* k,
                                        const double* omega, const double* t_re, const double* t_im,
                                        const double* h_re, const double* h_im, double* e,
                                        double* q, const double* dz, Sums& out) {
  // (written out, not in a lambda: the loops must be inlined into each clone)
#define FLOATSWEEP_DEPTH_TIER(T)                                                          \
  carry_depth_loop<T, true>(0, n_image, k, omega, t_re, t_im, h_re, h_im, e, q, dz, out); \
  carry_depth_loop<T, false>(n_image, n, k, omega, t_re, t_im, h_re, h_im, e, q, dz, out);
  switch (tier) {
    case 0:
      FLOATSWEEP_DEPTH_TIER(0)
      break;
    case 1:
      FLOATSWEEP_DEPTH_TIER(1)
      break;
    case 2:
      FLOATSWEEP_DEPTH_TIER(2)
      break;
    default:
      FLOATSWEEP_DEPTH_TIER(3)
  }
#undef FLOATSWEEP_DEPTH_TIER
}

/// cosh k(z+h) / sinh kh as wave_kinematics.cpp computes it (e^{kz} in deep water).
double cosh_ratio(double k, double z, double h) {
  const double e_kz = std::exp(k * z);
  if (std::isinf(h)) return e_kz;
  return (e_kz + std::exp(-k * (z + 2.0 * h))) / -std::expm1(-2.0 * k * h);
}

/// The stretched height at or below which a component with depth factor bound `limit`
/// (cosh_ratio <= limit there) is negligible: -infinity if nowhere, +infinity if everywhere.
double negligible_below(double k, double h, double limit) {
  if (k == 0.0) return 1.0 > limit ? -kInf : kInf;
  if (std::isinf(h)) return std::log(limit) / k;
  if (cosh_ratio(k, -h, h) > limit) return -kInf;
  if (cosh_ratio(k, 0.0, h) <= limit) return kInf;
  double lo = -h, hi = 0.0;  // cosh_ratio(lo) <= limit < cosh_ratio(hi); it grows with z
  for (int i = 0; i < 200 && hi - lo > 1e-12 * h; ++i) {
    const double mid = 0.5 * (lo + hi);
    (cosh_ratio(k, mid, h) <= limit ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

WavePoints::WavePoints(const WaveField& field)
    : depth_m_(field.water_depth_m()), deep_(std::isinf(field.water_depth_m())) {
  const double beta = field.heading_deg() * std::numbers::pi / 180.0;
  cos_heading_ = std::cos(beta);  // as WaveField does
  sin_heading_ = std::sin(beta);
  auto comps = field.components();
  std::stable_sort(comps.begin(), comps.end(), [](const auto& a, const auto& b) {
    return a.wavenumber_rad_m < b.wavenumber_rad_m;
  });
  n_ = static_cast<int>(comps.size());
  double sum_v = 0.0, sum_a = 0.0;  // the sea's sum a omega and sum a omega^2
  for (const auto& c : comps) {
    k_.push_back(c.wavenumber_rad_m);
    omega_.push_back(c.omega_rad_s);
    amplitude_.push_back(c.amplitude_m);
    phase_.push_back(c.phase_rad);
    const double kh = c.wavenumber_rad_m * depth_m_;
    depth_scale_.push_back(c.omega_rad_s * (deep_ ? 1.0 : 1.0 / -std::expm1(-2.0 * kh)));
    sum_v += std::abs(c.amplitude_m * c.omega_rad_s);
    sum_a += std::abs(c.amplitude_m * c.omega_rad_s * c.omega_rad_s);
    k_max_ = std::max(k_max_, c.wavenumber_rad_m);
    omega_max_ = std::max(omega_max_, std::abs(c.omega_rad_s));
  }
  // component j is left out at z' where a omega cosh_ratio <= kTolerance sum_v / N and
  // a omega^2 cosh_ratio <= kTolerance sum_a / N (cosh_ratio bounds the sinh ratio too)
  needed_.assign(static_cast<std::size_t>(n_) + 1, kInf);
  for (int j = n_ - 1; j >= 0; --j) {
    const auto u = static_cast<std::size_t>(j);
    const double av = std::abs(amplitude_[u] * omega_[u]), aa = av * std::abs(omega_[u]);
    double below = kInf;
    if (av > 0.0) {
      const double limit =
          std::min(kTolerance * sum_v / n_ / av, aa > 0.0 ? kTolerance * sum_a / n_ / aa : kInf);
      below = negligible_below(k_[u], depth_m_, limit);
    }
    needed_[u] = std::min(below, needed_[u + 1]);
  }
  t_re_.resize(comps.size());
  t_im_.resize(comps.size());
  r_re_.resize(comps.size());
  r_im_.resize(comps.size());
}

int WavePoints::components_needed(double z_m) const {
  return static_cast<int>(std::lower_bound(needed_.begin(), needed_.end(), z_m) - needed_.begin());
}

void WavePoints::update_time(double t) {
  const double dt = t - t_s_;
  if (time_valid_ && dt == 0.0) return;
  if (time_valid_ && dt_s_ != 0.0 && time_age_ < kTimeResync &&
      omega_max_ * std::abs(dt - dt_s_) <= kStepChange) {
    const double change = dt - dt_s_;
    for (std::size_t j = 0; j < t_re_.size(); ++j) {
      const double wc = omega_[j] * change;
      const double rr = r_re_[j] - r_im_[j] * wc, ri = r_im_[j] + r_re_[j] * wc;
      const double tr = t_re_[j] * rr - t_im_[j] * ri, ti = t_re_[j] * ri + t_im_[j] * rr;
      t_re_[j] = tr;
      t_im_[j] = ti;
    }
    t_s_ = t;
    ++time_age_;
    return;
  }
  if (time_valid_ && dt != 0.0) {
    dt_s_ = dt;
    for (std::size_t j = 0; j < t_re_.size(); ++j) {
      r_re_[j] = std::cos(omega_[j] * dt);
      r_im_[j] = std::sin(omega_[j] * dt);
    }
  }
  for (std::size_t j = 0; j < t_re_.size(); ++j) {
    const double theta = omega_[j] * t + phase_[j];
    t_re_[j] = std::cos(theta);
    t_im_[j] = std::sin(theta);
  }
  t_s_ = t;
  time_valid_ = true;
  time_age_ = 0;
}

void WavePoints::exact_phase(int b, int lane, double s_m) {
  double* hr = phase_re(b);
  double* hi = phase_im(b);
  for (int j = 0; j < n_; ++j) {
    const auto u = static_cast<std::size_t>(j);
    const double x = k_[u] * s_m;
    hr[j * kLanes + lane] = amplitude_[u] * std::cos(x);
    hi[j * kLanes + lane] = -amplitude_[u] * std::sin(x);
  }
}

void WavePoints::exact_depth(int b, int lane, int from, int to, double zs_m) {
  double* e = depth(b);
  for (int j = from; j < to; ++j) {
    const auto u = static_cast<std::size_t>(j);
    e[j * kLanes + lane] = depth_scale_[u] * std::exp(k_[u] * zs_m);
  }
}

void WavePoints::exact_image(int b, int lane, int from, int to, double zs_m) {
  double* q = image(b);
  for (int j = from; j < to; ++j) {
    const auto u = static_cast<std::size_t>(j);
    q[j * kLanes + lane] = depth_scale_[u] * std::exp(-k_[u] * (zs_m + 2.0 * depth_m_));
  }
}

void WavePoints::evaluate(std::span<const core::Vec3> points_m, double t_s,
                          std::span<Kinematics> out) {
  if (out.size() != points_m.size())
    throw std::invalid_argument("WavePoints::evaluate: as many results as points");
  const std::size_t count = points_m.size();
  if (count != points_) {
    points_ = count;
    const std::size_t nb = (count + kLanes - 1) / kLanes;
    batch_stride_ = 4 * static_cast<std::size_t>(n_) * kLanes;
    batches_.assign(nb, Batch{});
    state_.assign(nb * batch_stride_, 0.0);
    // spread the exact recomputations of the batches over the interval
    for (std::size_t b = 0; b < nb; ++b)
      batches_[b].age = static_cast<int>((b * kResyncEvaluations) / nb);
  }
  if (n_ == 0) {
    std::fill(out.begin(), out.end(), Kinematics{});
    return;
  }
  update_time(t_s);
  for (std::size_t b = 0; b < batches_.size(); ++b) {
    const std::size_t first = b * kLanes;
    evaluate_batch(static_cast<int>(b), points_m.data() + first,
                   static_cast<int>(std::min<std::size_t>(kLanes, count - first)),
                   out.data() + first);
  }
}

void WavePoints::forget(Batch& bt) {
  bt.phase_valid = false;
  bt.depth_count = bt.image_count = 0;
}

void WavePoints::evaluate_batch(int b, const core::Vec3* points_m, int count, Kinematics* out) {
  Batch& bt = batches_[static_cast<std::size_t>(b)];
  const double h = depth_m_;
  // (the lane loops have no branches, so that they are vector instructions too; the rare
  // exact recomputations are apart)
  double s[kLanes], z[kLanes];
  for (int l = 0; l < kLanes; ++l) {
    const core::Vec3& p = points_m[l < count ? l : count - 1];  // spare lanes repeat the last
    s[l] = p.x() * cos_heading_ + p.y() * sin_heading_;
    z[l] = p.z();
  }
  const bool resync = ++bt.age >= kResyncEvaluations;
  if (resync) bt.age = 0;
  if (!deep_ && *std::max_element(z, z + kLanes) < -h) {
    // all below the sea floor, no water: the states wait (the next move is carried from here)
    for (int l = 0; l < count; ++l) out[l] = Kinematics{};
    if (resync) forget(bt);
    return;
  }

  // H to s: carried, or afresh (the first time, to resync, after a long move)
  double ds[kLanes];
  double ds_max = 0.0;
  for (int l = 0; l < kLanes; ++l) {
    ds[l] = s[l] - bt.s_m[l];
    ds_max = std::max(ds_max, std::abs(ds[l]));
  }
  if (!bt.phase_valid || resync || k_max_ * ds_max > kLargeStep) {
    ds_max = 0.0;
    for (int l = 0; l < kLanes; ++l) {
      if (!bt.phase_valid || resync || k_max_ * std::abs(ds[l]) > kLargeStep) {
        exact_phase(b, l, s[l]);
        ds[l] = 0.0;
      }
      ds_max = std::max(ds_max, std::abs(ds[l]));
    }
    bt.phase_valid = true;
  }
  for (int l = 0; l < kLanes; ++l) bt.s_m[l] = s[l];
  double eta[kLanes];
  carry_phase(n_, tier(k_max_ * ds_max), k_.data(), t_re_.data(), t_im_.data(), phase_re(b),
              phase_im(b), ds, eta);

  // Wheeler stretching, as WaveField::stretched_z: z', or no water at the point
  bool wet[kLanes];
  double zs[kLanes];
  bool any_wet = false;
  for (int l = 0; l < kLanes; ++l) {
    const double column = h + eta[l];
    wet[l] = deep_ ? z[l] <= eta[l] : ((z[l] >= -h) & (z[l] <= eta[l]) & (column > 0.0));
    zs[l] = deep_ ? z[l] - eta[l] : h * ((z[l] - eta[l]) / column);
    any_wet |= wet[l];
  }
  if (!any_wet) {  // all dry: the depth state waits where it is
    for (int l = 0; l < count; ++l) out[l] = Kinematics{};
    if (resync) bt.depth_count = bt.image_count = 0;
    return;
  }
  // a dry lane keeps its E where it is (before any, it takes a wet lane's)
  const double z_wet = zs[std::find(wet, wet + kLanes, true) - wet];
  for (int l = 0; l < kLanes; ++l)
    zs[l] = wet[l] ? zs[l] : (bt.depth_count > 0 ? bt.zs_m[l] : z_wet);

  // The components to carry: those needed at some wet lane (the last count first, as z' moves
  // little), and those already carried while none of them decays below e^-600 at any lane.
  int needed = 0;
  double z_low = 0.0;
  for (int l = 0; l < kLanes; ++l) {
    z_low = std::min(z_low, zs[l]);
    if (!wet[l]) continue;
    int& j = bt.needed[l];
    const auto u = static_cast<std::size_t>(j);
    if (!((j == 0 || needed_[u - 1] < zs[l]) && needed_[u] >= zs[l])) j = components_needed(zs[l]);
    needed = std::max(needed, j);
  }
  const bool fresh = bt.depth_count == 0 || resync;
  int carried = fresh ? needed : std::max(needed, bt.depth_count);
  if (k_max_ * -z_low > kLargestDecay) {
    const auto below = std::upper_bound(k_.begin(), k_.end(), kLargestDecay / -z_low);
    carried = std::max(needed, std::min(carried, static_cast<int>(below - k_.begin())));
  }
  // Q for the components whose image term counts at the lowest lane, and those carried
  int imaged = 0;
  if (!deep_) {
    double k_limit = kBottomKh / h;
    if (z_low + h > 0.0) k_limit = std::min(k_limit, kBottomNegligible / (z_low + h));
    imaged = bt.image_count;  // the last count first
    const auto last = static_cast<std::size_t>(imaged);
    if (fresh ||
        !((imaged == 0 || k_[last - 1] < k_limit) && (last == k_.size() || k_[last] >= k_limit)))
      imaged = static_cast<int>(std::lower_bound(k_.begin(), k_.end(), k_limit) - k_.begin());
    if (!fresh) imaged = std::max(imaged, bt.image_count);
    imaged = std::min(imaged, carried);
  }
  // E and Q to z': carried, or afresh; components new to the batch start at the old z'
  double dz[kLanes];
  double dz_max = 0.0;
  const double k_top = carried > 0 ? k_[static_cast<std::size_t>(carried - 1)] : 0.0;
  for (int l = 0; l < kLanes; ++l) {
    dz[l] = zs[l] - bt.zs_m[l];
    dz_max = std::max(dz_max, std::abs(dz[l]));
  }
  if (fresh || k_top * dz_max > kLargeStep || carried > bt.depth_count || imaged > bt.image_count) {
    dz_max = 0.0;
    for (int l = 0; l < kLanes; ++l) {
      if (fresh || k_top * std::abs(dz[l]) > kLargeStep) {
        exact_depth(b, l, 0, carried, zs[l]);
        exact_image(b, l, 0, imaged, zs[l]);
        dz[l] = 0.0;
      } else {
        if (carried > bt.depth_count) exact_depth(b, l, bt.depth_count, carried, bt.zs_m[l]);
        if (imaged > bt.image_count) exact_image(b, l, bt.image_count, imaged, bt.zs_m[l]);
      }
      dz_max = std::max(dz_max, std::abs(dz[l]));
    }
  }
  for (int l = 0; l < kLanes; ++l) bt.zs_m[l] = zs[l];
  bt.depth_count = carried;
  bt.image_count = imaged;
  Sums sums;
  if (carried > 0)
    carry_depth(carried, imaged, tier(k_top * dz_max), k_.data(), omega_.data(), t_re_.data(),
                t_im_.data(), phase_re(b), phase_im(b), depth(b), image(b), dz, sums);
  for (int l = 0; l < count; ++l) {
    out[l] = Kinematics{};  // zero in air and below the floor
    if (!wet[l]) continue;
    out[l].velocity = core::Vec3(sums.u_h[l] * cos_heading_, sums.u_h[l] * sin_heading_, sums.w[l]);
    out[l].acceleration =
        core::Vec3(sums.a_h[l] * cos_heading_, sums.a_h[l] * sin_heading_, sums.a_w[l]);
  }
}

}  // namespace floatsweep::engine::environment
