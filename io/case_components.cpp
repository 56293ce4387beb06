#include "io/case_components.hpp"

#include "io/case_reader_internal.hpp"
#include "io/yaml_access.hpp"

namespace floatsweep::io {

CaseComponents CaseComponents::from_yaml(const std::string& yaml, const std::string& label) {
  const YamlNode root(parse_yaml(yaml, label), label, "");
  CaseComponents c;
  if (auto types = root.find("line_types")) {
    const auto read = detail::read_line_types(*types);  // the case reader's checks
    for (std::size_t i = 0; i < read.size(); ++i) {
      ComponentFatigue k{"line type " + read[i].name, read[i].mbl_n, std::nullopt};
      if (auto f = types->item(i).find("fatigue")) k.fatigue = detail::read_fatigue(*f);
      c.types_[read[i].name] = std::move(k);
    }
  }
  if (auto lines = root.find("lines")) {
    for (const auto& item : lines->items("a list of lines")) {
      auto& segments = c.lines_[item.required_string("name", "the line's name")];
      for (const auto& s : item.at("segments").items("a list of segments"))
        segments.emplace_back(s.required_string("type", "a line type's name"),
                              static_cast<int>(s.required_integer("elements", 1, "elements")));
    }
  }
  if (auto connections = root.find("connections")) {
    for (const auto& item : connections->items("a list of connections")) {
      ComponentFatigue k;
      const std::string name = item.required_string("name", "the connection's name");
      k.component = "connection " + name;
      k.mbl_n = item.optional_positive("mbl", "N");
      if (auto f = item.find("fatigue")) k.fatigue = detail::read_fatigue(*f);
      c.connections_[name] = std::move(k);
    }
  }
  return c;
}

const ComponentFatigue* CaseComponents::of_channel(const std::string& channel) const {
  const std::size_t first = channel.find('/');
  const std::size_t last = channel.rfind('/');
  if (first == std::string::npos || first == last) return nullptr;
  const std::string kind = channel.substr(0, first);
  const std::string name = channel.substr(first + 1, last - first - 1);
  const std::string leaf = channel.substr(last + 1);
  if (kind == "connections") {
    auto it = connections_.find(name);
    return it == connections_.end() ? nullptr : &it->second;
  }
  if (kind != "lines") return nullptr;
  auto line = lines_.find(name);
  if (line == lines_.end() || line->second.empty()) return nullptr;
  const auto& segs = line->second;
  int total = 0;
  for (const auto& s : segs) total += s.second;
  int node = -1;
  if (leaf == "tension_a")
    node = 0;
  else if (leaf == "tension_b")
    node = total;
  else if (leaf.rfind("tension_node_", 0) == 0)
    node = std::stoi(leaf.substr(13));
  if (node < 0) return nullptr;
  // the element after the node (the last element for end b)
  int element = std::min(node, total - 1);
  for (const auto& [type, elements] : segs) {
    if (element < elements) {
      auto it = types_.find(type);
      return it == types_.end() ? nullptr : &it->second;
    }
    element -= elements;
  }
  return nullptr;
}

}  // namespace floatsweep::io
