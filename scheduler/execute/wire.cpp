#include "scheduler/execute/wire.hpp"

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "engine/core/statistics_fields.hpp"

namespace floatsweep::scheduler::wire {
namespace {

class Writer {
 public:
  template <typename T>
  void pod(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    out_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  void size(std::size_t n) { pod(static_cast<std::uint64_t>(n)); }
  void text(const std::string& s) {
    size(s.size());
    out_.append(s);
  }
  void doubles(const std::vector<double>& v) {
    size(v.size());
    out_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  }
  void texts(const std::vector<std::string>& v) {
    size(v.size());
    for (const auto& s : v) text(s);
  }
  void map(const std::map<std::string, std::string>& m) {
    size(m.size());
    for (const auto& [k, v] : m) {
      text(k);
      text(v);
    }
  }
  std::string take() { return std::move(out_); }

 private:
  std::string out_;
};

class Reader {
 public:
  explicit Reader(const std::string& in) : in_(in) {}
  template <typename T>
  T pod() {
    T value;
    std::memcpy(&value, take(sizeof value), sizeof value);
    return value;
  }
  std::size_t size() { return static_cast<std::size_t>(pod<std::uint64_t>()); }
  std::string text() {
    const std::size_t n = size();
    return std::string(take(n), n);
  }
  std::vector<double> doubles() {
    const std::size_t n = size();
    if (n > (in_.size() - at_) / sizeof(double)) malformed();
    std::vector<double> v(n);
    if (n > 0) std::memcpy(v.data(), take(n * sizeof(double)), n * sizeof(double));
    return v;
  }
  std::vector<std::string> texts() {
    std::vector<std::string> v(bounded(size()));
    for (auto& s : v) s = text();
    return v;
  }
  std::map<std::string, std::string> map() {
    std::map<std::string, std::string> m;
    for (std::size_t n = bounded(size()); n > 0; --n) {
      std::string k = text();
      m.emplace(std::move(k), text());
    }
    return m;
  }
  /// A count of items, each at least 8 bytes: more than the bytes left is malformed.
  std::size_t bounded(std::size_t n) {
    if (n > (in_.size() - at_) / 8) malformed();
    return n;
  }
  void finish() const {
    if (at_ != in_.size()) malformed();
  }

 private:
  const char* take(std::size_t n) {
    if (n > in_.size() - at_) malformed();
    const char* p = in_.data() + at_;
    at_ += n;
    return p;
  }
  [[noreturn]] static void malformed() {
    throw std::runtime_error("malformed message between MPI ranks");
  }
  const std::string& in_;
  std::size_t at_ = 0;
};

void put(Writer& w, double value) {
  w.pod(value);
}
void put(Writer& w, std::size_t count) {
  w.size(count);
}
void get(Reader& r, double& value) {
  value = r.pod<double>();
}
void get(Reader& r, std::size_t& count) {
  count = r.size();
}

/// Every field of the table, in its order: doubles as their 8 bytes, counts as uint64.
void put(Writer& w, const core::Statistics& s) {
  for (const core::StatisticField& field : core::kStatisticFields)
    std::visit([&](auto member) { put(w, s.*member); }, field.member);
}

core::Statistics get_statistics(Reader& r) {
  core::Statistics s;
  for (const core::StatisticField& field : core::kStatisticFields)
    std::visit([&](auto member) { get(r, s.*member); }, field.member);
  return s;
}

}  // namespace

std::string encode(const CaseTask& task) {
  Writer w;
  w.size(task.index);
  w.text(task.id);
  w.map(task.parameters);
  w.text(task.yaml);
  w.text(task.label);
  w.text(task.base_dir);
  w.pod(task.cost);
  return w.take();
}

CaseTask decode_task(const std::string& bytes) {
  Reader r(bytes);
  CaseTask t;
  t.index = r.size();
  t.id = r.text();
  t.parameters = r.map();
  t.yaml = r.text();
  t.label = r.text();
  t.base_dir = r.text();
  t.cost = r.pod<double>();
  r.finish();
  return t;
}

std::string encode(const core::CaseResults& c) {
  Writer w;
  w.text(c.id);
  w.pod(static_cast<std::uint8_t>(c.status == core::CaseStatus::done ? 0 : 1));
  w.text(c.error);
  w.pod(c.wall_time_s);
  w.map(c.parameters);
  w.text(c.input_yaml);
  w.doubles(c.time_s);
  w.size(c.datasets.size());
  for (const auto& d : c.datasets) {
    w.text(d.path);
    w.texts(d.column_names);
    w.texts(d.column_units);
    w.doubles(d.values);
  }
  w.size(c.channels.size());
  for (const auto& ch : c.channels) {
    w.text(ch.name);
    w.text(ch.units);
    put(w, ch.statistics);
    w.doubles(ch.spectrum.omega_rad_s);
    w.doubles(ch.spectrum.density);
  }
  // tables (a decay's cycles, an offset curve): path, then index, columns and scalars
  auto put_column = [&](const core::TableColumn& col) {
    w.text(col.name);
    w.text(col.units);
    w.doubles(col.values);
  };
  w.size(c.tables.size());
  for (const auto& t : c.tables) {
    w.text(t.path);
    put_column(t.index);
    w.size(t.columns.size());
    for (const auto& col : t.columns) put_column(col);
    w.size(t.scalars.size());
    for (const auto& s : t.scalars) put_column(s);
  }
  return w.take();
}

core::CaseResults decode_results(const std::string& bytes) {
  Reader r(bytes);
  core::CaseResults c;
  c.id = r.text();
  c.status = r.pod<std::uint8_t>() == 0 ? core::CaseStatus::done : core::CaseStatus::failed;
  c.error = r.text();
  c.wall_time_s = r.pod<double>();
  c.parameters = r.map();
  c.input_yaml = r.text();
  c.time_s = r.doubles();
  c.datasets.resize(r.bounded(r.size()));
  for (auto& d : c.datasets) {
    d.path = r.text();
    d.column_names = r.texts();
    d.column_units = r.texts();
    d.values = r.doubles();
  }
  c.channels.resize(r.bounded(r.size()));
  for (auto& ch : c.channels) {
    ch.name = r.text();
    ch.units = r.text();
    ch.statistics = get_statistics(r);
    ch.spectrum.omega_rad_s = r.doubles();
    ch.spectrum.density = r.doubles();
  }
  auto get_column = [&](core::TableColumn& col) {
    col.name = r.text();
    col.units = r.text();
    col.values = r.doubles();
  };
  c.tables.resize(r.bounded(r.size()));
  for (auto& t : c.tables) {
    t.path = r.text();
    get_column(t.index);
    t.columns.resize(r.bounded(r.size()));
    for (auto& col : t.columns) get_column(col);
    t.scalars.resize(r.bounded(r.size()));
    for (auto& s : t.scalars) get_column(s);
  }
  r.finish();
  return c;
}

}  // namespace floatsweep::scheduler::wire
