#pragma once
// The radio connectivity graph: who hears whom, connected components and hop-count routes.
// Scale: nodes are binned into square radio cells. For each pair of cells the static part of
// the link rule (walls crossed between the cell centres, so the reduced range) is computed
// once, lazily, and the pair is classified: "full" when every point of one cell is within
// range of every point of the other (all their nodes are linked, handled as one cell-level
// edge), "partial" when only some node pairs are (checked one by one), or never linked.
// A rebuild therefore costs about (occupied cells x cells in range) + (node pairs of the thin
// partial ring), never O(N^2) node pairs; BFS floods a full cell once.
#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "centibots/world/radio_config.hpp"
#include "centibots/world/wall_map.hpp"

namespace centibots::world {

class Connectivity {
 public:
  struct Tree {
    std::vector<int> hops;    ///< per node; -1 when unreachable
    std::vector<int> parent;  ///< previous node on a shortest route; -1 for root/unreachable
  };

  Connectivity(const WallMap& walls, const RadioConfig& config);

  /// Recomputes the graph for nodes at `positions`; nodes with alive[i] == 0 take no part.
  void rebuild(const std::vector<Eigen::Vector2d>& positions,
               const std::vector<std::uint8_t>& alive);

  [[nodiscard]] std::size_t node_count() const { return positions_.size(); }
  [[nodiscard]] bool alive(int node) const { return alive_[static_cast<std::size_t>(node)] != 0; }
  [[nodiscard]] bool linked(int a, int b) const;
  /// Component id of a node, -1 when dead.
  [[nodiscard]] int component(int node) const { return component_[static_cast<std::size_t>(node)]; }
  [[nodiscard]] int component_count() const { return component_count_; }
  /// Every link (a < b), enumerated from the last rebuild.
  [[nodiscard]] std::vector<std::pair<int, int>> links() const;
  /// Shortest-hop tree from `root` over the last rebuild; cached until the next rebuild.
  const Tree& bfs(int root);

  /// Computes the static cell-pair table for every cell that can hold a robot now, instead
  /// of lazily during the first rebuilds that reach each cell (a predictable step time).
  void precompute();

  /// The link rule for two places, whether nodes stand there or not: the walls between their
  /// cells' centres, the distance between the places themselves. Independent of rebuild().
  [[nodiscard]] bool in_reach(const Eigen::Vector2d& a, const Eigen::Vector2d& b);

  /// Range left after crossing `walls`; 0 when the walls cut the link.
  [[nodiscard]] double effective_range_m(int walls) const;

 private:
  struct CellLink {
    int cell;
    float range_m;
    bool full;
  };
  int cell_of(const Eigen::Vector2d& p) const;
  Eigen::Vector2d cell_center(int cell) const;
  const std::vector<CellLink>& cell_links(int cell);
  void make_hostable(int cell);
  int find(int i);
  void unite(int a, int b);
  template <class F>
  void for_each_node_in(int slot, F&& f) const;

  const WallMap* walls_;
  RadioConfig config_;
  int ncx_ = 1;
  int ncy_ = 1;
  std::vector<std::uint8_t> hostable_;  ///< cell holds a free grid cell or a node
  std::vector<std::vector<CellLink>> links_;
  std::vector<std::uint8_t> links_ready_;

  // last rebuild
  std::vector<Eigen::Vector2d> positions_;
  std::vector<std::uint8_t> alive_;
  std::vector<int> node_cell_;
  std::vector<int> sorted_nodes_;           ///< alive nodes grouped by cell
  std::vector<Eigen::Vector2d> sorted_positions_;  ///< their positions, in that order
  std::vector<int> occupied_;               ///< occupied cells
  std::vector<int> occupied_start_;         ///< offsets into sorted_nodes_, size occupied + 1
  std::vector<int> cell_slot_;              ///< per cell: index into occupied_, or -1
  std::vector<std::vector<int>> full_adj_;  ///< per occupied slot: other fully linked slots
  std::vector<std::uint8_t> self_full_;     ///< per occupied slot: all its nodes linked
  std::vector<int> partial_start_;          ///< CSR of node-level partial links
  std::vector<int> partial_adj_;
  std::vector<std::pair<int, int>> partial_;  ///< scratch: partial links as found
  std::vector<int> partial_fill_;             ///< scratch: CSR fill positions
  std::vector<int> uf_;                       ///< union-find over occupied slots
  std::vector<int> slot_component_;           ///< scratch: component of each root slot
  std::vector<int> component_;
  int component_count_ = 0;
  std::unordered_map<int, Tree> trees_;
};

}  // namespace centibots::world
