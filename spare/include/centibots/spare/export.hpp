#pragma once
// TG and placements out, for dispatchers, notebooks and graph tools: JSON (nlohmann) and
// GraphML (yEd, Gephi, networkx.read_graphml).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "centibots/spare/planner.hpp"

namespace centibots::spare {

/// {"vertices": [{id, x_m, y_m, cell: [x, y], kind, type, clearance_m, degree, articulation}],
///  "edges": [{id, a, b, length_m, type, min_clearance_m, mean_clearance_m, cells: [[x, y]...]}],
///  "max_degree", "articulation_points"}
nlohmann::json graph_to_json(const TopoGraph& g, const GraphFacts& facts, bool with_cells = true);

/// {"mission", "vertices": [ids], "positions_m": [[x, y]...], "cost", "costs": {c1..c10},
///  "backbone", "ooi_vertex", "random_cost", "greedy_cost", "anneal_ms"}
nlohmann::json placement_to_json(const TopoGraph& g, const Placement& p);

/// GraphML with vertex attributes x_m, y_m, kind, type, clearance_m, articulation and, per
/// placement, allocated_<mission>; edge attributes length_m, type.
std::string graph_to_graphml(const TopoGraph& g, const GraphFacts& facts,
                             const std::vector<Placement>& placements = {});

/// Writes text to a file; an error message naming the file on failure.
std::optional<std::string> write_text_file(const std::string& path, const std::string& text);

const char* to_string(AreaType t);
const char* to_string(VertexKind k);

}  // namespace centibots::spare
