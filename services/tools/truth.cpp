// centibots_truth: records sim_world's ground truth stream (poses, batteries, life, the OOI)
// to a CSV file a spreadsheet, pandas or matplotlib reads directly (DESIGN.md, "Formats users
// already have"). One row per robot per kept sample, flushed per sample so that a killed
// recorder leaves every row written so far intact. Used to look at a run (where is everyone
// now?) and to draw its animation.
#include <centibots_idl/Body.h>
#include <centibots_idl/BodyPubSubTypes.h>
#include <spdlog/fmt/fmt.h>

#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fstream>
#include <iostream>

#include "centibots/services/process.hpp"
#include "centibots/services/topic_names.hpp"

using namespace centibots;

int main(int argc, char** argv) {
  std::string out_path;
  double every_sim_s = 1.0;
  double duration_wall_s = 0.0;
  int samples = 0;
  ProcessDefinition def;
  def.kind = "centibots_truth";
  def.description = "Record sim_world's ground truth (poses, batteries, OOI) to CSV.";
  def.add_flags = [&](CLI::App& app) {
    app.add_option("--out", out_path, "CSV file to append to ('-' for stdout)")->required();
    app.add_option("--every", every_sim_s, "Keep one sample per this many sim seconds")
        ->check(CLI::NonNegativeNumber)->capture_default_str();
    app.add_option("--duration", duration_wall_s, "Stop after this many wall seconds (0: until stopped)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--samples", samples, "Stop after keeping this many samples (0: no limit)")
        ->check(CLI::NonNegativeNumber);
  };
  def.run = [&](ProcessContext& ctx) {
    std::ofstream file;
    std::ostream* out = &std::cout;
    if (out_path != "-") {
      const bool fresh = !std::ifstream(out_path).good();
      file.open(out_path, std::ios::app);
      if (!file) {
        ctx.log().error("{}: cannot open for writing", out_path);
        return 2;
      }
      out = &file;
      if (fresh) *out << "sim_s,robot,x_m,y_m,yaw_rad,battery,alive\n";
    } else {
      *out << "sim_s,robot,x_m,y_m,yaw_rad,battery,alive\n";
    }
    auto& p = ctx.participant();
    auto* topic = p.topic<msg::GroundTruthMsgPubSubType>(topics::kGroundTruth);
    auto* reader = p.make_reader(topic, "ground_truth_reader", nullptr, 1);
    WallClock wall;
    const double end_s = duration_wall_s > 0 ? wall.now_s() + duration_wall_s : 0.0;
    double next_keep_s = -1.0;
    int kept = 0;
    bool ooi_written = false;
    while (!ctx.stop_requested() && (end_s == 0.0 || wall.now_s() < end_s) && (samples == 0 || kept < samples)) {
      msg::GroundTruthMsg m;
      eprosima::fastdds::dds::SampleInfo info;
      bool any = false;
      while (reader->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data || m.stamp_s() < next_keep_s) continue;
        next_keep_s = m.stamp_s() + every_sim_s;
        any = true;
        ++kept;
        // The OOI as robot -1, once: it does not move.
        if (m.has_ooi() && !ooi_written) {
          *out << fmt::format("{:.2f},-1,{:.3f},{:.3f},0,1,1\n", m.stamp_s(), m.ooi_x_m(), m.ooi_y_m());
          ooi_written = true;
        }
        for (const auto& r : m.robots())
          *out << fmt::format("{:.2f},{},{:.3f},{:.3f},{:.3f},{:.3f},{}\n", m.stamp_s(), r.robot_id(), r.x_m(),
                              r.y_m(), r.yaw_rad(), r.battery_level(), r.alive() ? 1 : 0);
        out->flush();
        if (samples != 0 && kept >= samples) break;
      }
      if (!any) wall.sleep_for(0.1, ctx.stop_flag());
    }
    p.delete_reader(reader);
    return 0;
  };
  return run_process(argc, argv, std::move(def));
}
