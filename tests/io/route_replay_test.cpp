// The replay page (io/route_replay.hpp): its embedded data, a title that cannot end the script
// element, and bad options. The page in a browser: tests/replay (route_replay_chromium).
#include "dqsd/io/route_replay.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "dqsd/io/scenario_file.hpp"
#include "straight_route.hpp"

namespace dqsd::io {
namespace {

using testing::straight_route;

nlohmann::json embedded_data(const std::string& html) {
  const std::string open = "<script type=\"application/json\" id=\"replay-data\">";
  const std::size_t from = html.find(open);
  EXPECT_NE(from, std::string::npos);
  const std::size_t begin = from + open.size();
  const std::size_t end = html.find("</script>", begin);
  EXPECT_NE(end, std::string::npos);
  return nlohmann::json::parse(html.substr(begin, end - begin));
}

TEST(RouteReplay, EmbedsTheChartTheShipsFramesAndTheEncounters) {
  const smooth::Problem sc = read_scenario(std::string(DQSD_MAPS) + "/strait-crossing.yaml");
  const world::World w(sc);
  const plan::Trajectory route = straight_route(w, 100);  // 1980 s
  const colregs::Evaluation ev =
      colregs::evaluate(w.scenario(), sc.colregs, plan::states_of(route));
  ReplayOptions o;
  o.title = "a </script><!-- title";
  const std::string html = route_replay_html(w, sc.planner, route, ev, o);
  EXPECT_EQ(html.find("</script><!--"), std::string::npos) << "the title ended the script";
  EXPECT_EQ(html.find("http://", html.find("<body")), html.find("http://www.w3.org/2000/svg"));
  const nlohmann::json d = embedded_data(html);
  EXPECT_EQ(d["title"], o.title);
  EXPECT_EQ(d["target_tracks"], "predicted");
  const auto& times = d["times"];
  ASSERT_GE(times.size(), 2u);
  EXPECT_DOUBLE_EQ(times.front().get<double>(), 0.0);
  EXPECT_NEAR(times.back().get<double>(), route.back().state.t_s, 1e-9);
  ASSERT_EQ(d["targets"].size(), w.scenario().targets.size());
  EXPECT_EQ(d["own"]["frames"].size(), times.size());
  for (const auto& t : d["targets"]) {
    EXPECT_EQ(t["frames"].size(), times.size());
    // Every frame's domain is one of the target's stored polygons.
    for (const auto& f : t["frames"]) EXPECT_LT(f[3].get<std::size_t>(), t["domains"].size());
  }
  EXPECT_EQ(d["encounters"].size(), ev.targets.size());
  EXPECT_EQ(d["chart"]["areas"].size(), w.scenario().map.polygons.size());
  // The own ship's first frame is the start, as [east, north], heading in degrees.
  const auto& f0 = d["own"]["frames"][0];
  EXPECT_NEAR(f0[0].get<double>(), w.scenario().own.start_W.y(), 0.05);
  EXPECT_NEAR(f0[1].get<double>(), w.scenario().own.start_W.x(), 0.05);
  // A frame half-way between two knots lies between them.
  o.frame_interval_s = 10.0;
  const nlohmann::json d10 = embedded_data(route_replay_html(w, sc.planner, route, ev, o));
  const auto& f1 = d10["own"]["frames"][1];  // t = 10 s, between the knots at 0 and 20 s
  EXPECT_NEAR(f1[1].get<double>(), 0.5 * (route[0].state.x_W_m + route[1].state.x_W_m), 0.1);
}

// A chart with a traffic separation scheme: its routeing objects, the direction arrows of its
// lanes and the route's own rule 10 faults are in the page's data.
TEST(RouteReplay, EmbedsTheSchemeAndTheRoutesRule10Faults) {
  const smooth::Problem sc = read_scenario(std::string(DQSD_MAPS) + "/gibraltar-strait.yaml");
  const world::World w(sc);
  const plan::Trajectory route = straight_route(w, 200);
  const colregs::Evaluation ev =
      colregs::evaluate(w.scenario(), sc.colregs, plan::states_of(route));
  const nlohmann::json d = embedded_data(route_replay_html(w, sc.planner, route, ev, {}));
  EXPECT_EQ(d["chart"]["routeing"].size(), sc.map.routeing.size());
  EXPECT_GE(d["chart"]["arrows"].size(), 2u);  // the two lanes, each with one arrow at least
  EXPECT_EQ(d["traffic_separation"].size(), ev.traffic_separation.size());
  // A fault is listed with its rule, area, time and detail.
  colregs::Evaluation with_fault = ev;
  with_fault.traffic_separation.push_back(
      {"near_scheme", "10(h)", "lane", 600.0, 900.0, "15.0 min within 1 nm"});
  const nlohmann::json f = embedded_data(route_replay_html(w, sc.planner, route, with_fault, {}));
  ASSERT_EQ(f["traffic_separation"].size(), ev.traffic_separation.size() + 1);
  EXPECT_EQ(f["traffic_separation"].back()["check"], "near_scheme");
  EXPECT_EQ(f["traffic_separation"].back()["rule"], "10(h)");
  EXPECT_DOUBLE_EQ(f["traffic_separation"].back()["t_s"].get<double>(), 600.0);
}

TEST(RouteReplay, AnEmptyRouteGivesOneFrameAndABadIntervalIsRefused) {
  const smooth::Problem sc = read_scenario(std::string(DQSD_MAPS) + "/open-sea-head-on.yaml");
  const world::World w(sc);
  const nlohmann::json d = embedded_data(route_replay_html(w, sc.planner, {}, {}));
  EXPECT_EQ(d["times"].size(), 1u);
  EXPECT_TRUE(d["own"]["frames"][0][3].is_null());
  ReplayOptions o;
  o.frame_interval_s = -1.0;
  EXPECT_THROW(route_replay_html(w, sc.planner, straight_route(w, 3), {}, o),
               std::invalid_argument);
}

}  // namespace
}  // namespace dqsd::io
