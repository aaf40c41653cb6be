// robot_agent --id N --role mapper|explorer|link: one robot's brain as its own process.
// Today it runs the skeleton and announces itself; behaviours come with the search issue.
#include "centibots/services/process.hpp"

using namespace centibots;

int main(int argc, char** argv) {
  int id = -1;
  std::string role = "explorer";
  ProcessDefinition def;
  def.kind = "robot_agent";
  def.description = "One robot's brain: behaviours, path planner, radio.";
  def.add_flags = [&](CLI::App& app) {
    app.add_option("--id", id, "Robot id (also its radio address)")->required()->check(CLI::Range(0, 100000));
    app.add_option("--role", role, "Agent role")->check(CLI::IsMember({"mapper", "explorer", "link"}));
  };
  def.flags_to_config = [&](YAML::Node& root) { root["_process_name"] = "robot-" + std::to_string(id); };
  def.run = [&](ProcessContext& ctx) {
    ServiceInfo info;
    info.id = id;
    info.name = "robot-" + std::to_string(id);
    info.capabilities = {"role:" + role, role == "mapper" ? "laser" : "camera"};
    info.radio_location = RadioLocation::kRobot;
    info.radio_id = id;
    ctx.announce(info);
    ctx.log().info("robot {} up as {}", id, role);
    ctx.wait_for_stop();
    return 0;
  };
  return run_process(argc, argv, std::move(def));
}
