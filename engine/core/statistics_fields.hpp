#pragma once
// The fields of core::Statistics as every writer and reader names them: the results file
// (/cases/<id>/statistics/<channel>/<name>), its reader, `floatsweep summary` (table and
// JSON) and the MPI wire format all iterate kStatisticFields. A new statistic is one member
// of Statistics and one row here; the static_asserts below refuse a member without a row.

#include <array>
#include <cstddef>
#include <string_view>
#include <variant>

#include "engine/core/results.hpp"

namespace floatsweep::core {

struct StatisticField {
  std::string_view name;   ///< dataset name in the results file and key in the summary JSON
  bool in_channel_units;   ///< true: in the channel's own units (mean, std ...)
  std::string_view units;  ///< the fixed units when not in the channel's ("1": dimensionless)
  /// The member: a real number, or a count (stored as a 64-bit integer).
  std::variant<double Statistics::*, std::size_t Statistics::*> member;
  std::string_view summary_heading;  ///< column of the `floatsweep summary` table; "" = none
  bool in_summary_json;              ///< a key of `floatsweep summary --json`
};

/// In the order of the struct, which is the order the results file and the wire carry them.
inline constexpr std::array<StatisticField, 8> kStatisticFields{{
    {"mean", true, "", &Statistics::mean, "mean", true},
    {"std", true, "", &Statistics::std, "std", true},
    {"min", true, "", &Statistics::min, "min", true},
    {"max", true, "", &Statistics::max, "max", true},
    {"skewness", false, "1", &Statistics::skewness, "", true},
    {"kurtosis", false, "1", &Statistics::kurtosis, "", true},
    {"zero_upcrossing_period", false, "s", &Statistics::zero_upcrossing_period_s, "Tz [s]", true},
    {"samples", false, "1", &Statistics::samples, "", false},
}};

/// The field's value as a double (a count converts exactly below 2^53).
inline double value_of(const Statistics& s, const StatisticField& field) {
  return std::visit([&](auto member) { return static_cast<double>(s.*member); }, field.member);
}

/// The row named `name`, or nullptr.
constexpr const StatisticField* find_statistic_field(std::string_view name) {
  for (const StatisticField& field : kStatisticFields) {
    if (field.name == name) return &field;
  }
  return nullptr;
}

namespace detail {

/// Converts to any member type: counts an aggregate's members by brace-initialising it.
struct AnyMember {
  template <typename T>
  constexpr operator T() const noexcept {
    return T{};
  }
};

template <typename T, typename... Members>
constexpr std::size_t member_count() {
  if constexpr (requires { T{Members{}..., AnyMember{}}; }) {
    return member_count<T, Members..., AnyMember>();
  } else {
    return sizeof...(Members);
  }
}

constexpr bool rows_distinct() {
  for (std::size_t i = 0; i < kStatisticFields.size(); ++i) {
    for (std::size_t j = i + 1; j < kStatisticFields.size(); ++j) {
      if (kStatisticFields[i].name == kStatisticFields[j].name) return false;
      if (kStatisticFields[i].member == kStatisticFields[j].member) return false;
    }
  }
  return true;
}

}  // namespace detail

static_assert(detail::member_count<Statistics>() == kStatisticFields.size(),
              "every member of core::Statistics needs its row in kStatisticFields");
static_assert(detail::rows_distinct(), "kStatisticFields names each member once");

}  // namespace floatsweep::core
