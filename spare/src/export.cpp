#include "centibots/spare/export.hpp"

#include <fstream>
#include <sstream>

namespace centibots::spare {

const char* to_string(AreaType t) { return t == AreaType::kCorridor ? "corridor" : "room"; }

const char* to_string(VertexKind k) {
  switch (k) {
    case VertexKind::kEnd: return "end";
    case VertexKind::kJunction: return "junction";
    case VertexKind::kLoop: return "loop";
    case VertexKind::kAdded: return "added";
    case VertexKind::kCoverage: return "coverage";
  }
  return "?";
}

nlohmann::json graph_to_json(const TopoGraph& g, const GraphFacts& facts, bool with_cells) {
  nlohmann::json j;
  j["vertices"] = nlohmann::json::array();
  const bool have_facts = facts.size() == g.vertex_count();
  for (int v = 0; v < g.vertex_count(); ++v) {
    const TgVertex& tv = g.vertex(v);
    j["vertices"].push_back({{"id", v},
                             {"x_m", tv.position_m.x()},
                             {"y_m", tv.position_m.y()},
                             {"cell", {tv.cell.x, tv.cell.y}},
                             {"kind", to_string(tv.kind)},
                             {"type", to_string(tv.type)},
                             {"clearance_m", tv.clearance_m},
                             {"degree", g.degree(v)},
                             {"articulation", have_facts && facts.is_articulation(v)}});
  }
  j["edges"] = nlohmann::json::array();
  for (int e = 0; e < g.edge_count(); ++e) {
    const TgEdge& te = g.edge(e);
    nlohmann::json je = {{"id", e},
                         {"a", te.a},
                         {"b", te.b},
                         {"length_m", te.length_m},
                         {"type", to_string(te.type)},
                         {"min_clearance_m", te.min_clearance_m},
                         {"mean_clearance_m", te.mean_clearance_m}};
    if (with_cells) {
      nlohmann::json cells = nlohmann::json::array();
      for (const CellIndex& c : te.cells) cells.push_back({c.x, c.y});
      je["cells"] = std::move(cells);
    }
    j["edges"].push_back(std::move(je));
  }
  j["max_degree"] = g.max_degree();
  j["articulation_points"] = have_facts ? facts.articulation_count() : 0;
  return j;
}

nlohmann::json placement_to_json(const TopoGraph& g, const Placement& p) {
  nlohmann::json j;
  j["mission"] = p.mission;
  j["vertices"] = p.vertices;
  nlohmann::json pos = nlohmann::json::array();
  for (const int v : p.vertices) pos.push_back({g.vertex(v).position_m.x(), g.vertex(v).position_m.y()});
  j["positions_m"] = std::move(pos);
  j["cost"] = p.cost;
  nlohmann::json costs;
  for (int i = 0; i < kCostCount; ++i) costs["c" + std::to_string(i + 1)] = p.breakdown[static_cast<std::size_t>(i)];
  j["costs"] = std::move(costs);
  j["backbone"] = p.backbone;
  j["ooi_vertex"] = p.ooi_vertex ? nlohmann::json(*p.ooi_vertex) : nlohmann::json(nullptr);
  j["random_cost"] = p.random_cost;
  j["greedy_cost"] = p.greedy_cost;
  j["anneal_ms"] = p.anneal_ms;
  j["deadline_reached"] = p.deadline_reached;
  return j;
}

std::string graph_to_graphml(const TopoGraph& g, const GraphFacts& facts, const std::vector<Placement>& placements) {
  std::ostringstream s;
  s.precision(10);
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<graphml xmlns=\"http://graphml.graphdrawing.org/xmlns\">\n"
    << "  <key id=\"x\" for=\"node\" attr.name=\"x_m\" attr.type=\"double\"/>\n"
    << "  <key id=\"y\" for=\"node\" attr.name=\"y_m\" attr.type=\"double\"/>\n"
    << "  <key id=\"kind\" for=\"node\" attr.name=\"kind\" attr.type=\"string\"/>\n"
    << "  <key id=\"vtype\" for=\"node\" attr.name=\"type\" attr.type=\"string\"/>\n"
    << "  <key id=\"clear\" for=\"node\" attr.name=\"clearance_m\" attr.type=\"double\"/>\n"
    << "  <key id=\"ap\" for=\"node\" attr.name=\"articulation\" attr.type=\"boolean\"/>\n";
  for (std::size_t i = 0; i < placements.size(); ++i) {
    s << "  <key id=\"p" << i << "\" for=\"node\" attr.name=\"allocated_" << placements[i].mission
      << "\" attr.type=\"boolean\"/>\n";
  }
  s << "  <key id=\"len\" for=\"edge\" attr.name=\"length_m\" attr.type=\"double\"/>\n"
    << "  <key id=\"etype\" for=\"edge\" attr.name=\"type\" attr.type=\"string\"/>\n"
    << "  <graph id=\"TG\" edgedefault=\"undirected\">\n";
  std::vector<std::vector<std::uint8_t>> on(placements.size(), std::vector<std::uint8_t>(static_cast<std::size_t>(g.vertex_count()), 0));
  for (std::size_t i = 0; i < placements.size(); ++i) {
    for (const int v : placements[i].vertices) on[i][static_cast<std::size_t>(v)] = 1;
  }
  const bool have_facts = facts.size() == g.vertex_count();
  for (int v = 0; v < g.vertex_count(); ++v) {
    const TgVertex& tv = g.vertex(v);
    s << "    <node id=\"n" << v << "\"><data key=\"x\">" << tv.position_m.x() << "</data><data key=\"y\">"
      << tv.position_m.y() << "</data><data key=\"kind\">" << to_string(tv.kind) << "</data><data key=\"vtype\">"
      << to_string(tv.type) << "</data><data key=\"clear\">" << tv.clearance_m << "</data><data key=\"ap\">"
      << ((have_facts && facts.is_articulation(v)) ? "true" : "false") << "</data>";
    for (std::size_t i = 0; i < placements.size(); ++i) {
      s << "<data key=\"p" << i << "\">" << (on[i][static_cast<std::size_t>(v)] != 0 ? "true" : "false") << "</data>";
    }
    s << "</node>\n";
  }
  for (int e = 0; e < g.edge_count(); ++e) {
    const TgEdge& te = g.edge(e);
    s << "    <edge id=\"e" << e << "\" source=\"n" << te.a << "\" target=\"n" << te.b << "\"><data key=\"len\">"
      << te.length_m << "</data><data key=\"etype\">" << to_string(te.type) << "</data></edge>\n";
  }
  s << "  </graph>\n</graphml>\n";
  return s.str();
}

std::optional<std::string> write_text_file(const std::string& path, const std::string& text) {
  std::ofstream out(path);
  if (!out) return path + ": cannot open for writing";
  out << text;
  out.close();
  if (!out) return path + ": write failed";
  return std::nullopt;
}

}  // namespace centibots::spare
