#pragma once
// The map_publisher's state, sans-IO: the log-odds map the scans are fused into, which
// mappers it heard and which of them ended with every scan received, whether mapping is
// over, and the persistence of all of it (issue 6: "restarting it loses nothing it had
// received"). The process feeds it radio messages and the registry's mappers; it answers
// with the acks to send and when the map is final.
#include <map>
#include <optional>
#include <set>
#include <string>

#include "centibots/common/expected.hpp"
#include "centibots/mapping/log_odds_map.hpp"
#include "centibots/mapping/mapping_messages.hpp"
#include "centibots/mapping/scan_message.hpp"

namespace centibots::mapping {

struct FusionEndParams {
  /// mapping cannot end before this many mappers ended with all their scans in
  int min_mappers = 1;
  /// sim seconds after the first scan when mapping ends whatever the mappers say; unset: never
  std::optional<double> max_mapping_s;
  /// Mapping also ends this long (sim seconds) after the last live mapper said it is done,
  /// even with some of their scans still on the way: a mapper wedged out of radio range may
  /// hold its queue for good (and a done mapper still scans on its way home, so "every scan
  /// in" can stay out of reach), while what its scans saw its peers have mostly seen too.
  /// Unset: wait for every scan (or the limit).
  std::optional<double> done_grace_s;
};

struct MapperRecord {
  std::uint32_t scans_fused = 0;
  double last_heard_s = 0.0;
  /// set when the mapper said it is done: how many scans it had sent, and why
  std::optional<std::uint32_t> done_scans;
  std::string done_reason;
  /// when this run of map_publisher first heard it is done (not persisted: a restart hears
  /// the mapper's repeated MapperDone again)
  std::optional<double> done_heard_s;
  /// done and every scan 0..done_scans-1 fused
  bool complete = false;
};

class FusionCore {
 public:
  explicit FusionCore(LogOddsMap map, FusionEndParams end = {});

  /// Fuses a scan (a duplicate is not fused again but is acknowledged all the same).
  Expected<FuseResult, MappingError> on_scan(const ScanMessage& scan, double now_s);
  /// A robot of `body_radius_m` was at `position_m` (its status, or a scan's pose): the
  /// ground under it is free (LogOddsMap::mark_body). Ignored once mapping is over, so the
  /// final map stays what it was. Returns whether any cell changed.
  bool on_robot_at(const Eigen::Vector2d& position_m, double body_radius_m);
  /// Records a mapper's end; the reply says whether every scan it sent is in.
  MapperDoneAck on_done(const MapperDone& done, double now_s);

  /// Decides whether mapping is over (then it stays over): the sim-time limit passed, or at
  /// least min_mappers mappers are complete and every mapper still `live` is, or every live
  /// mapper has been done for done_grace_s.
  /// `live`: robot ids of the mappers in the registry now (a mapper that left cannot end).
  bool update_end(const std::set<std::uint32_t>& live, double now_s);
  [[nodiscard]] bool mapping_over() const { return over_; }
  [[nodiscard]] const std::string& end_reason() const { return end_reason_; }

  /// Bumped by every fused scan; the publisher offers grid versions from it.
  [[nodiscard]] std::uint64_t changes() const { return changes_; }
  [[nodiscard]] const LogOddsMap& map() const { return map_; }
  [[nodiscard]] const std::map<std::uint32_t, MapperRecord>& mappers() const { return mappers_; }
  [[nodiscard]] std::optional<double> first_scan_s() const { return first_scan_s_; }
  [[nodiscard]] std::size_t complete_mappers() const;

  /// Writes `dir`/fusion.state (LogOddsMap::save_state) and `dir`/mappers.json, both by
  /// temp + rename; the directory is created.
  Expected<bool, MappingError> save(const std::string& dir) const;
  /// Reads what save wrote. No state in `dir` is not an error (returns false: fresh start).
  Expected<bool, MappingError> load(const std::string& dir);

 private:
  void refresh_complete(std::uint32_t robot);
  LogOddsMap map_;
  FusionEndParams end_;
  std::map<std::uint32_t, MapperRecord> mappers_;
  std::optional<double> first_scan_s_;
  std::uint64_t changes_ = 0;
  bool over_ = false;
  std::string end_reason_;
};

}  // namespace centibots::mapping
