#include "fuse_mode.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "centibots/common/map_io.hpp"
#include "centibots/common/radio_addresses.hpp"
#include "centibots/mapping/fusion_core.hpp"
#include "centibots/mapping/scan_sync.hpp"
#include "centibots/robot/messages.hpp"
#include "centibots/services/base_radios.hpp"
#include "centibots/services/topic_names.hpp"
#include "centibots/twin/wired_messages.hpp"
#include "grid_topic.hpp"

namespace centibots {
namespace {

constexpr double kTickWallS = 0.05;
/// The digest of the scans held goes to every mapper this often (sim seconds); it carries
/// `final` once mapping is over, which tells the mappers to stop and start searching.
constexpr double kSyncPeriodS = 2.0;
/// Scans sent at most in answer to one mapper's digest.
constexpr std::size_t kSyncMaxScans = 120;
/// How long after the end the periodic digests (saying `final`) go on, sim seconds.
constexpr double kFinalAnnounceS = 20.0;

/// Robot ids of the mappers in the registry now (robot_agent with capability role:mapper).
std::set<std::uint32_t> live_mappers(const ServiceRegistry& registry) {
  std::set<std::uint32_t> out;
  for (const auto& e : registry.list()) {
    if (e.info.kind != "robot_agent" || e.info.id < 0) continue;
    const auto& caps = e.info.capabilities;
    if (std::find(caps.begin(), caps.end(), "role:mapper") != caps.end()) out.insert(static_cast<std::uint32_t>(e.info.id));
  }
  return out;
}

double known_fraction(const OccupancyGrid& g) {
  if (g.cell_count() == 0) return 0.0;
  const auto known = std::count_if(g.data().begin(), g.data().end(), [](std::int8_t v) { return v >= 0; });
  return static_cast<double>(known) / static_cast<double>(g.cell_count());
}

class FusePublisher {
 public:
  FusePublisher(ProcessContext& ctx, ServiceRegistry& registry, const MapPublisherConfig& config,
                mapping::FusionCore core)
      : ctx_(ctx), registry_(registry), config_(config), dir_(*config.state_dir), core_(std::move(core)),
        radios_(ctx, radio::kMapPublisherAddress, /*with_radio=*/true), topic_(ctx.participant()) {
    if (!topic_.ok()) ctx_.log().warn("no writer for {}: the map goes out on the wired network only", topics::kOccupancyGrid);
    auto& rad = radios_.radio();
    rad.on<mapping::ScanMessage>([this](const radio::Envelope& e, const mapping::ScanMessage& s) { on_scan(e, s); });
    rad.on<mapping::ScanBatch>([this](const radio::Envelope& e, const mapping::ScanBatch& b) {
      for (const auto& s : b.scans) on_carried_scan(e, s);
    });
    rad.on<mapping::ScanDigest>([this](const radio::Envelope& e, const mapping::ScanDigest& d) {
      if (core_.mapping_over()) {
        // A mapper still mapping (it was out of range when the map became final): tell it.
        mapping::ScanDigest over;
        over.final = true;
        radios_.radio().send(e.source, over);
      } else if (config_.relay) {
        answer_digest(e.source, d);
      }
    });
    // Every robot's status reaches the base services (paper 4.2): where an explorer stands
    // is free ground, not the wall the mappers' lasers saw of it.
    rad.on<robot::RobotStatusMsg>([this](const radio::Envelope&, const robot::RobotStatusMsg& m) {
      const bool mapper = registry_mappers_.count(m.robot) != 0;
      const double r = mapper ? config_.mapper_radius_m : config_.explorer_radius_m;
      core_.on_robot_at({m.position_m.x_m, m.position_m.y_m}, r);
    });
    rad.on<mapping::FrontierClaim>([this](const radio::Envelope& e, const mapping::FrontierClaim& c) {
      heard_[c.robot] = e.source;
      if (config_.relay) relay(e.source, c);
    });
    rad.on<mapping::MapperDone>([this](const radio::Envelope& e, const mapping::MapperDone& d) {
      heard_[d.robot] = e.source;
      const bool was = core_.mappers().count(d.robot) != 0 && core_.mappers().at(d.robot).complete;
      auto ack = core_.on_done(d, now());
      if (ack.complete && !was)
        ctx_.log().info("mapper {} done ({}), all {} of its scans fused", d.robot, d.reason, d.scans_sent);
      radios_.radio().send(e.source, ack);
    });
    auto& wired = radios_.wired();
    wired.on<twin::MapRequest>([this](const radio::Envelope& e, const twin::MapRequest& r) {
      if (!core_.mapping_over()) return;  // the fetchers wait for the final map
      const auto& offer = current_offer();
      if (!offer || r.have_version >= offer->version) return;
      radios_.wired().send(e.source, *offer);
      ++served_;
    });
    wired.on<twin::MappingStatusRequest>([this](const radio::Envelope& e, const twin::MappingStatusRequest& r) {
      auto s = status();
      s.request = r.request;
      radios_.wired().send(e.source, s);
    });
  }

  int run() {
    WallClock wall;
    double next_progress_wall = wall.now_s() + config_.progress_period_s;
    if (core_.mapping_over()) announce_final();
    while (!ctx_.stop_requested()) {
      wall.sleep_for(kTickWallS, ctx_.stop_flag());
      radios_.pump();
      flush_acks();
      const double t = now();
      if (!core_.mapping_over() && core_.update_end(live_mappers(registry_), t)) announce_final();
      periodic(t);
      if (wall.now_s() >= next_progress_wall) {
        next_progress_wall = wall.now_s() + config_.progress_period_s;
        progress();
      }
    }
    persist();
    save_map();
    const auto st = radios_.radio().stats();
    ctx_.log().info("stopped: {} scans fused, {} duplicates, {} relayed, map served {} times; radio sent {} received {}",
                    core_.map().fused_count(), duplicates_, relayed_, served_, st.sent, st.received);
    return 0;
  }

 private:
  double now() const { return ctx_.clock().now_s(); }

  void on_scan(const radio::Envelope& e, const mapping::ScanMessage& s) {
    heard_[s.robot] = e.source;
    auto r = core_.on_scan(s, now());
    if (!r) {
      ctx_.log().warn("scan {}/{} from {} refused: {}", s.robot, s.sequence, e.source, r.error().to_string());
      return;
    }
    core_.on_robot_at({s.x_m, s.y_m}, config_.mapper_radius_m);
    acks_[e.source].robot = s.robot;
    acks_[e.source].sequences.push_back(s.sequence);
    if (*r == mapping::FuseResult::kDuplicate) ++duplicates_;
    store_.add(s);
  }

  /// A scan another mapper carried here (digest exchange): fused and kept, not acked (its
  /// own mapper's uplink still sends it and gets the ack).
  void on_carried_scan(const radio::Envelope& e, const mapping::ScanMessage& s) {
    if (store_.has(s.id())) return;
    auto r = core_.on_scan(s, now());
    if (!r) {
      ctx_.log().warn("carried scan {}/{} from {} refused: {}", s.robot, s.sequence, e.source, r.error().to_string());
      return;
    }
    ++carried_;
    core_.on_robot_at({s.x_m, s.y_m}, config_.mapper_radius_m);
    store_.add(s);
  }

  /// The scans of the other mappers the sender of `d` lacks (a relay that is made up for
  /// when a mapper comes back in range, where a fire-and-forget relay was lost).
  void answer_digest(int from, const mapping::ScanDigest& d) {
    auto scans = store_.missing(d, kSyncMaxScans);
    relayed_ += scans.size();
    for (const auto& b : mapping::pack_batches(std::move(scans), ctx_.services_config().radio.max_body_bytes))
      radios_.radio().send(from, b);
  }

  void send_digests() {
    mapping::ScanDigest d = store_.digest();
    d.final = core_.mapping_over();
    std::set<int> to;
    for (const auto& [robot, address] : heard_) to.insert(address);
    for (std::uint32_t id : registry_mappers_) to.insert(static_cast<int>(id));
    for (int address : to) radios_.radio().send(address, d);
  }

  template <class M>
  void relay(int from, const M& m) {
    for (const auto& [robot, address] : heard_) {
      if (address == from) continue;
      radios_.radio().send(address, m);
      ++relayed_;
    }
    for (std::uint32_t id : registry_mappers_) {
      const int address = static_cast<int>(id);
      if (address == from || heard_.count(id) != 0) continue;
      radios_.radio().send(address, m);
      ++relayed_;
    }
  }

  /// One ack per mapper per tick, however many of its scans came in.
  void flush_acks() {
    for (auto& [address, ack] : acks_) radios_.radio().send(address, ack);
    acks_.clear();
  }

  const std::optional<twin::MapOffer>& current_offer() {
    const std::uint64_t changes = core_.changes();
    if (!offer_ || offer_changes_ != changes || offer_->final != core_.mapping_over()) {
      auto o = twin::encode_map(core_.map().to_grid(), ++version_, core_.mapping_over());
      if (o) {
        offer_ = std::move(*o);
        offer_changes_ = changes;
      } else {
        ctx_.log().error("encoding the map: {}", o.error());
      }
    }
    return offer_;
  }

  twin::MappingStatus status() {
    twin::MappingStatus s;
    s.fusing = true;
    s.final = core_.mapping_over();
    s.version = version_;
    s.scans_fused = core_.map().fused_count();
    s.mappers_heard = static_cast<std::uint32_t>(core_.mappers().size());
    s.mappers_done = static_cast<std::uint32_t>(core_.complete_mappers());
    s.known_fraction = last_known_fraction_;
    s.mapping_s = core_.first_scan_s() ? now() - *core_.first_scan_s() : 0.0;
    s.end_reason = core_.end_reason();
    return s;
  }

  void periodic(double t) {
    if (t >= next_registry_s_) {
      next_registry_s_ = t + 1.0;
      registry_mappers_ = live_mappers(registry_);
    }
    // After the end, `final` goes out a while longer (then only in answer to a digest: a
    // mapper turned explorer has no use for it).
    const bool announcing = !final_since_s_ || t - *final_since_s_ <= kFinalAnnounceS;
    if (t >= next_sync_s_ && announcing) {
      next_sync_s_ = t + kSyncPeriodS;
      send_digests();
    }
    const std::uint64_t changes = core_.changes();
    if (changes != published_changes_ && t >= next_publish_s_) {
      next_publish_s_ = t + config_.publish_period_s;
      publish(t);
    }
    if (changes != persisted_changes_ && t >= next_persist_s_) {
      next_persist_s_ = t + config_.persist_period_s;
      persist();
    }
    if (changes != saved_changes_ && t >= next_save_s_) {
      next_save_s_ = t + config_.save_map_period_s;
      save_map();
    }
  }

  void publish(double t) {
    const auto& offer = current_offer();
    if (!offer) return;
    published_changes_ = offer_changes_;
    if (topic_.ok() && !topic_.publish(*offer, t, core_.map().fused_count()))
      ctx_.log().warn("writing map v{} to {} failed", offer->version, topics::kOccupancyGrid);
  }

  void persist() {
    if (auto r = core_.save(dir_); !r) {
      ctx_.log().error("persisting the map: {}", r.error().to_string());
      return;
    }
    persisted_changes_ = core_.changes();
  }

  void save_map() {
    const auto grid = core_.map().to_grid();
    last_known_fraction_ = known_fraction(grid);
    if (auto r = save_map_server(grid, dir_ + "/map.yaml"); !r) {
      ctx_.log().error("saving {}/map.yaml: {}", dir_, r.error().message);
      return;
    }
    saved_changes_ = core_.changes();
  }

  void announce_final() {
    final_since_s_ = now();
    save_map();
    persist();
    publish(now());
    const auto& offer = current_offer();
    ctx_.log().info("mapping over ({}): map v{} final, {} scans from {} mappers, {:.1f} % of the grid known; saved {}/map.yaml",
                    core_.end_reason(), offer ? offer->version : 0, core_.map().fused_count(), core_.mappers().size(),
                    100.0 * last_known_fraction_, dir_);
  }

  void progress() {
    last_known_fraction_ = known_fraction(core_.map().to_grid());
    const auto st = radios_.radio().stats();
    ctx_.log().info("progress: {} scans fused ({} duplicates, {} carried by others) from {} mappers, {} done | {:.1f} % known | relayed {} | radio refused {} | {}",
                    core_.map().fused_count(), duplicates_, carried_, core_.mappers().size(), core_.complete_mappers(),
                    100.0 * last_known_fraction_, relayed_, st.refused_oversize + st.refused_rate + st.refused_transport,
                    core_.mapping_over() ? "final" : "mapping");
  }

  ProcessContext& ctx_;
  ServiceRegistry& registry_;
  const MapPublisherConfig& config_;
  std::string dir_;
  mapping::FusionCore core_;
  BaseRadios radios_;
  GridTopic topic_;
  /// robot id -> radio address it sends from
  std::map<std::uint32_t, int> heard_;
  std::set<std::uint32_t> registry_mappers_;
  std::map<int, mapping::ScanAck> acks_;
  std::optional<twin::MapOffer> offer_;
  std::uint64_t offer_changes_ = 0;
  std::uint32_t version_ = 0;
  std::uint64_t published_changes_ = UINT64_MAX;
  std::uint64_t persisted_changes_ = UINT64_MAX;
  std::uint64_t saved_changes_ = UINT64_MAX;
  double next_publish_s_ = 0.0;
  double next_persist_s_ = 0.0;
  double next_save_s_ = 0.0;
  double next_registry_s_ = 0.0;
  double next_sync_s_ = 0.0;
  std::optional<double> final_since_s_;
  mapping::ScanStore store_;
  std::uint64_t carried_ = 0;
  double last_known_fraction_ = 0.0;
  std::uint64_t duplicates_ = 0;
  std::uint64_t relayed_ = 0;
  std::uint64_t served_ = 0;
};

}  // namespace

int run_fuse_mode(ProcessContext& ctx, ServiceRegistry& registry, const twin::MissionConfig& mission,
                  const MapPublisherConfig& config) {
  // The building's extent is known (the site's outline), its content is not: the fusion grid
  // takes the mission map's geometry and none of its cells.
  const std::string file = twin::mission_map_file(mission);
  auto site = load_map_server(file);
  if (!site) {
    ctx.log().error("{}: {}", file, site.error().message);
    return 2;
  }
  mapping::LogOddsMap map(site->width(), site->height(), site->resolution_m(), site->origin_m());
  mapping::FusionEndParams end;
  end.min_mappers = config.min_mappers;
  end.max_mapping_s = config.max_mapping_s;
  end.done_grace_s = config.done_grace_s;
  mapping::FusionCore core(std::move(map), end);
  auto loaded = core.load(*config.state_dir);
  if (!loaded) {
    ctx.log().error("restoring the map: {} (move it away to start afresh)", loaded.error().to_string());
    return 2;
  }
  if (*loaded) {
    ctx.log().info("restored {}: {} scans from {} mappers{}", *config.state_dir, core.map().fused_count(),
                   core.mappers().size(), core.mapping_over() ? ", mapping over" : "");
  } else {
    ctx.log().info("fusing scans on a blank {}x{} grid at {} m (extent of {}); state in {}", site->width(),
                   site->height(), site->resolution_m(), file, *config.state_dir);
  }
  FusePublisher publisher(ctx, registry, config, std::move(core));
  return publisher.run();
}

}  // namespace centibots
