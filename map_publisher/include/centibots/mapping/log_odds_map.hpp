#pragma once
// Log-odds occupancy fusion of laser scans at their poses (Thrun, Burgard & Fox, Probabilistic
// Robotics, sec. 9.2): each beam lowers the log-odds of the cells it crosses ("miss") and
// raises the one it ends in ("hit"); values are clamped so a cell can still change its mind
// when a door opens or a noisy pose smeared a wall. The paper's mappers built the map the
// searchers later used (section 2); this is the map_publisher's half of that job.
#include <Eigen/Core>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "centibots/common/expected.hpp"
#include "centibots/common/occupancy_grid.hpp"
#include "centibots/mapping/scan_message.hpp"

namespace centibots::mapping {

struct LogOddsParams {
  /// log-odds added to the cell a beam ends in (p = 0.7)
  float hit = 0.85f;
  /// log-odds added to each cell a beam crosses (p = 0.4)
  float miss = -0.4f;
  float clamp_min = -2.0f;
  float clamp_max = 3.5f;
  /// a cell is occupied above this log-odds, free below its negation, unknown between
  float occupied_threshold = 0.5f;
  float free_threshold = -0.3f;
  /// Range-noise margin: the hit is taken this far beyond the return and the misses stop
  /// this far before it, so 1-sigma range noise does not mark the cell before a wall.
  double range_margin_m = 0.02;
  /// Beams longer than this are cut here (and fuse misses only); a far return is less sure.
  double usable_range_m = 8.0;
};

struct MappingError {
  enum class Kind {
    kBadScan,       ///< a scan's fields are inconsistent (no beams, negative increment)
    kIoFailed,      ///< the state file cannot be opened or written
    kCorruptState,  ///< the state file is truncated, has a wrong magic or checksum
    kGridMismatch,  ///< the state file's grid differs from the configured one
  };
  Kind kind = Kind::kBadScan;
  std::string file;
  std::string message;
  [[nodiscard]] std::string to_string() const;
};

/// Outcome of fusing one scan.
enum class FuseResult { kFused, kDuplicate };

class LogOddsMap {
 public:
  /// A blank (all unknown) map over the given extent.
  LogOddsMap(int width, int height, double resolution_m, Eigen::Vector2d origin_m,
             LogOddsParams params = {});
  /// Fuses `scan` at its pose unless its id was fused before.
  Expected<FuseResult, MappingError> fuse(const ScanMessage& scan);
  /// The same with a pose override (a corrected pose from scan matching).
  Expected<FuseResult, MappingError> fuse_at(const ScanMessage& scan, double x_m, double y_m,
                                             double yaw_rad);

  /// -1 unknown / 0 free / 100 occupied per the thresholds; a cell a robot stood on is free.
  [[nodiscard]] OccupancyGrid to_grid() const;
  /// Ground a teammate stood on is free for good, whatever the lasers returned from its body:
  /// robots waiting in the start room during mapping are seen by every mapper passing by and
  /// would otherwise stay in the map as walls (ours; seen in a 100-robot run, 2026-12-17).
  /// Marks the cells whose centres lie strictly within `radius_m` of `center_m`; with the
  /// robot's radius plus half a cell that covers the cells its outline's returns fall in,
  /// and no wall cell (a body never overlaps a wall, so a wall cell's centre is at least its
  /// radius plus half a cell away). Returns how many cells were newly marked.
  std::size_t mark_stood_on(const Eigen::Vector2d& center_m, double radius_m);
  /// mark_stood_on for a body of `body_radius_m` at `center_m`: its radius plus half a cell
  /// (nothing when the radius is 0: turned off).
  std::size_t mark_body(const Eigen::Vector2d& center_m, double body_radius_m) {
    return body_radius_m > 0.0 ? mark_stood_on(center_m, body_radius_m + 0.5 * geometry_.resolution_m()) : 0;
  }
  [[nodiscard]] bool stood_on(CellIndex c) const { return stood_on_[geometry_.index(c)] != 0; }
  [[nodiscard]] float log_odds(CellIndex c) const { return cells_[geometry_.index(c)]; }
  [[nodiscard]] const OccupancyGrid& geometry() const { return geometry_; }
  [[nodiscard]] std::size_t fused_count() const { return fused_.size(); }
  [[nodiscard]] bool has_fused(ScanId id) const { return fused_.count(id) != 0; }
  /// Scans of one robot fused so far.
  [[nodiscard]] std::size_t fused_count_of(std::uint32_t robot) const;
  /// Robots with at least one fused scan, ascending.
  [[nodiscard]] std::vector<std::uint32_t> fused_robots() const;
  [[nodiscard]] const LogOddsParams& params() const { return params_; }

  /// Writes the fusion state (grid geometry, log-odds, fused scan ids) atomically: to
  /// `path`.tmp, then renamed, so a crash mid-write leaves the previous state intact.
  Expected<bool, MappingError> save_state(const std::string& path) const;
  /// Reads a state written by save_state; the grid geometry must match this map's.
  Expected<bool, MappingError> load_state(const std::string& path);

 private:
  void update(std::size_t index, float delta);
  /// geometry only (its data vector is unused); the log-odds live in cells_
  OccupancyGrid geometry_;
  LogOddsParams params_;
  std::vector<float> cells_;
  std::vector<std::uint8_t> stood_on_;  ///< 1: a robot stood on the cell (mark_stood_on)
  std::set<ScanId> fused_;
};

}  // namespace centibots::mapping
