#include "robot_agent_config.hpp"

namespace centibots {

RobotAgentConfig read_robot_agent_config(const YAML::Node& root, ConfigErrors& errors) {
  RobotAgentConfig c;
  ConfigReader r(root["robot_agent"], "robot_agent", errors);
  r.get("robot_type", c.robot_type);
  r.get_enum("radio", c.radio, {{"sim", RadioTransportKind::kSim}, {"direct", RadioTransportKind::kDirect}});
  r.get("body", c.body);
  r.get_enum("behaviour", c.behaviour, {{"mission", RobotBehaviour::kMission}, {"idle", RobotBehaviour::kIdle}});
  r.get("hello_period_s", c.hello_period_s);
  r.require(c.hello_period_s > 0, "hello_period_s", "must be > 0");
  if (const auto node = r.raw("script"); node && !node.IsNull()) {
    RobotScript s;
    ConfigReader sr(node, "robot_agent.script", errors);
    std::vector<std::vector<double>> wps;
    sr.get("waypoints_m", wps);
    for (std::size_t i = 0; i < wps.size(); ++i) {
      if (wps[i].size() != 2) {
        errors.add("robot_agent.script.waypoints_m[" + std::to_string(i) + "]", "expected [dx_m, dy_m]");
      } else {
        s.waypoints_m.emplace_back(wps[i][0], wps[i][1]);
      }
    }
    sr.get("loop", s.loop);
    sr.get("ping_targets", s.ping_targets);
    sr.get("ping_period_s", s.ping_period_s);
    sr.require(s.ping_period_s > 0, "ping_period_s", "must be > 0");
    c.script = s;
  }
  return c;
}

}  // namespace centibots
