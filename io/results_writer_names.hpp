#pragma once
// What the results writer calls things for netCDF readers (xarray, h5netcdf): the
// `long_name` of each dataset and the dimension along the columns of a 2-D series (the
// body's DOFs, a line's output nodes, ...). The paths and units are the contract's; these
// only describe them.

#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/results.hpp"

namespace floatsweep::io {

/// The second dimension of a [nt, columns] series and its coordinate values.
struct ColumnDimension {
  std::string name;                   ///< "dof", "node", else "<dataset>_column"
  std::string long_name;              ///< of the coordinate
  std::string units;                  ///< of the coordinate: "" for labels
  std::vector<std::string> labels;    ///< one per column, unless numeric
  std::vector<std::int64_t> numbers;  ///< one per column when the columns are nodes
  bool numeric() const { return !numbers.empty(); }
};

/// motion -> dof (surge ... yaw); columns all "<x>_node_<n>" with one prefix and distinct n
/// -> node (n); anything else -> "<leaf>_column" labelled by the column names.
ColumnDimension column_dimension(const core::Dataset& data);

/// "motion of body fpso's reference point" for "bodies/fpso/motion"; the path itself for
/// a dataset it does not know.
std::string series_long_name(const std::string& path);

/// "mean of bodies/fpso/surge" ...
std::string statistic_long_name(const std::string& field, const std::string& channel);

/// A decay or offset table's column or scalar ("period" -> "period of the cycle"); the name
/// with spaces for '_' when it does not know it.
std::string table_long_name(const std::string& name);

}  // namespace floatsweep::io
