"""The Python module `dqsd` (src/python): each figure is checked against a computation of its own
here (NumPy on the returned track, the shipped scenario file's numbers, the paper's closed forms)
rather than against the binding's output alone. Run by CTest (tests/CMakeLists.txt) with PYTHONPATH
at the built module and DQSD_MAPS at the shipped maps."""
import math
import os
import threading

import numpy as np
import pytest

import dqsd

MAPS = os.environ.get("DQSD_MAPS", os.path.join(os.path.dirname(__file__), "..", "..", "maps"))
KNOT = 1852.0 / 3600.0


def head_on_dict():
    """maps/open-sea-head-on.yaml written out by hand as a dict (a second route to the same problem)."""
    return {
        "name": "open-sea-head-on",
        "own_ship": {
            "preset": "esso-osaka",
            "start": {"lat": 1.2, "lon": 103.8, "heading_deg": 0, "speed_kn": 12},
            "navigator": {"skill": -0.2, "physical": -0.1, "mental": -0.2},
        },
        "goal": {"lat": 1.3339917, "lon": 103.8, "radius_m": 600},
        "conditions": {"visibility": 1.0, "wind": 0.2, "wave": 0.1, "congestion": 0.3},
        "targets": [
            {"id": "head-on", "position": {"lat": 1.3172428, "lon": 103.8008985}, "course_deg": 180,
             "speed_kn": 12, "length_m": 200, "beam_m": 32},
        ],
        "planner": {"name": "sst", "time_s": 5, "seed": 1},
        "smoothing": {"enabled": True},
    }


def budgeted(scenario, iterations=400, seed=3):
    """The scenario with an iteration budget: the same route on any machine and any load."""
    s = scenario.copy()
    s.planner.iterations = iterations
    s.planner.seed = seed
    return s


def test_a_shipped_scenario_reads_with_its_numbers():
    s = dqsd.read_scenario(os.path.join(MAPS, "open-sea-head-on.yaml"))
    assert s.name == "open-sea-head-on"
    assert s.start == pytest.approx((0.0, 0.0), abs=1e-6)  # no origin key: the start is the origin
    # The goal is 0.1339917° of latitude north: about 14.8 km on the WGS 84 meridian at 1.2° N
    # (meridian arc per degree ≈ 110 574 m there).
    assert s.goal[0] == pytest.approx(0.1339917 * 110574.0, rel=2e-3)
    assert abs(s.goal[1]) < 1.0
    assert s.goal_radius_m == 600.0
    assert s.heading_rad == pytest.approx(0.0)
    assert s.speed_mps == pytest.approx(12 * KNOT)
    assert [t.id for t in s.targets] == ["head-on"]
    assert s.targets[0].course_rad == pytest.approx(math.pi)
    assert s.targets[0].speed_mps == pytest.approx(12 * KNOT)
    assert s.planner.name == "sst"


def test_a_dict_gives_the_same_scenario_as_the_file():
    f = dqsd.read_scenario(os.path.join(MAPS, "open-sea-head-on.yaml"))
    d = dqsd.scenario_from_dict(head_on_dict(), base_dir=MAPS)
    assert d.source == "<dict>"
    assert d.goal == pytest.approx(f.goal, abs=1e-6)
    assert d.targets[0].position == pytest.approx(f.targets[0].position, abs=1e-6)
    assert d.ship_length_m == f.ship_length_m


def test_bad_input_names_the_key_and_value():
    bad = head_on_dict()
    bad["goal"]["radius_m"] = -5
    with pytest.raises(ValueError, match=r"goal\.radius_m"):
        dqsd.scenario_from_dict(bad)
    unknown = head_on_dict()
    unknown["planner"]["colour"] = "red"
    with pytest.raises(ValueError, match=r"planner\.colour"):
        dqsd.scenario_from_dict(unknown)
    with pytest.raises(ValueError, match=r"no-such-file\.yaml"):
        dqsd.read_scenario("no-such-file.yaml")
    # An in-memory change is checked by the library exactly as the file reader checks it.
    s = dqsd.scenario_from_dict(head_on_dict())
    s.planner.w_domain = -1.0
    with pytest.raises(ValueError, match=r"w_domain"):
        dqsd.Planner(s)


def test_a_plan_reaches_the_goal_and_its_figures_match_the_track():
    s = budgeted(dqsd.read_scenario(os.path.join(MAPS, "open-sea-head-on.yaml")))
    r = dqsd.Planner(s).plan(10.0)
    assert r.status == "exact" and r.has_route
    track = r.track
    assert track.shape[1] == len(dqsd.TRACK_COLUMNS) == 10
    col = {name: i for i, name in enumerate(dqsd.TRACK_COLUMNS)}
    xy = track[:, [col["x_m"], col["y_m"]]]
    assert xy[0] == pytest.approx(s.start, abs=1e-6)
    assert np.all(np.diff(track[:, col["t_s"]]) > 0.0)
    # Inside the goal region at the end.
    assert np.hypot(*(xy[-1] - np.array(s.goal))) <= s.goal_radius_m + 1e-6
    # Length and duration recomputed from the knots.
    assert r.length_m == pytest.approx(np.sum(np.hypot(*np.diff(xy, axis=0).T)), rel=1e-9)
    assert r.duration_s == pytest.approx(track[-1, col["t_s"]] - track[0, col["t_s"]], rel=1e-9)
    assert r.quality.length_m == pytest.approx(r.length_m, rel=1e-6)
    assert r.quality.length_ratio >= 1.0
    # Course control: the waypoints start at the start.
    assert r.waypoints.shape[1] == 2 and r.waypoints[0] == pytest.approx(s.start, abs=1e-6)
    # The head-on target is judged: one evaluation, with its rule 14.
    assert [e.target for e in r.colregs.targets] == ["head-on"]
    assert 14 in r.colregs.targets[0].rules
    assert r.colregs.least_dcpa_m > 0.0
    # The brief report (plan::brief_report) is str() and names the status and the figures.
    report = str(r)
    assert report == r.brief_report()
    lines = report.splitlines()
    assert lines[0].startswith("exact (" + r.planner + ", seed %d, " % r.seed)
    length, duration = lines[1].split(" m in ")
    assert float(length) == pytest.approx(r.length_m, rel=1e-5)
    assert float(duration.split(" s,")[0]) == pytest.approx(r.duration_s, rel=1e-5)
    assert lines[2].startswith("  COLREGs: compliance ")
    assert "least DCPA " in lines[2]


def test_the_same_budget_and_seed_give_the_same_route_also_from_two_threads():
    s = budgeted(dqsd.read_scenario(os.path.join(MAPS, "open-sea-head-on.yaml")), iterations=200)
    alone = dqsd.Planner(s).plan(10.0).track
    results = [None, None]

    def run(i):
        results[i] = dqsd.Planner(s).plan(10.0).track

    threads = [threading.Thread(target=run, args=(i,)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for tr in results:
        np.testing.assert_array_equal(tr, alone)


def test_a_planner_on_another_planners_chart_shares_it_and_plans_the_same_route():
    s = budgeted(dqsd.read_scenario(os.path.join(MAPS, "strait-crossing.yaml")), iterations=200)
    first = dqsd.Planner(s)
    second = dqsd.Planner(s, first)  # plan::Planner(problem, same_chart)
    alone = dqsd.Planner(s)
    # One geometry, built once: the sharing planner's is the first one's; a planner of its own
    # builds another.
    assert second.shares_chart_with(first) and first.shares_chart_with(second)
    assert not alone.shares_chart_with(first)
    reference = alone.plan(10.0)
    assert reference.has_route
    del first  # the shared geometry outlives the planner that built it
    shared = second.plan(10.0)
    np.testing.assert_array_equal(shared.track, reference.track)
    assert shared.cost == reference.cost
    # Other traffic on the same chart is a planner of its own that still shares the chart.
    quiet = s.copy()
    quiet.targets = []
    third = dqsd.Planner(quiet, second)
    assert third.shares_chart_with(second)
    assert [t.id for t in third.scenario.targets] == []
    # Another chart is refused, naming what differs.
    with pytest.raises(ValueError, match="map differs"):
        dqsd.Planner(os.path.join(MAPS, "open-sea-head-on.yaml"), second)


def test_a_planner_in_use_in_another_thread_is_refused_not_raced():
    s = dqsd.read_scenario(os.path.join(MAPS, "open-sea-head-on.yaml"))
    s.planner.iterations = 0  # the wall clock: SST improves its route until the 2 s deadline
    p = dqsd.Planner(s)
    result = []

    def work():  # retried while one of the polls below holds the planner
        while not result:
            try:
                result.append(p.plan(2.0))
            except RuntimeError:
                pass

    worker = threading.Thread(target=work)
    worker.start()
    refused = set()
    while worker.is_alive() and len(refused) < 3:  # each use polled until seen refused
        for name, use in (("scenario", lambda: p.scenario), ("plan", lambda: p.plan(0.1)),
                          ("share", lambda: dqsd.Planner(s, p))):
            try:
                use()
            except RuntimeError as e:
                assert "planning in another thread" in str(e)
                refused.add(name)
    worker.join()
    assert refused == {"scenario", "plan", "share"}
    assert result[0].has_route  # the plan that was running was not disturbed
    assert dqsd.Planner(s, p).shares_chart_with(p)  # and once it is done, p is free again


def test_replan_starts_from_the_given_state_with_the_new_traffic():
    s = budgeted(dqsd.read_scenario(os.path.join(MAPS, "open-sea-head-on.yaml")))
    p = dqsd.Planner(s)
    first = p.plan(10.0)
    col = {name: i for i, name in enumerate(dqsd.TRACK_COLUMNS)}
    row = first.track[len(first.track) // 3]
    own = dqsd.ShipState(t_s=row[col["t_s"]], x_m=row[col["x_m"]], y_m=row[col["y_m"]],
                         psi_rad=row[col["psi_rad"]], u_mps=row[col["u_mps"]], v_mps=row[col["v_mps"]],
                         r_radps=row[col["r_radps"]])
    # The target has altered 30° to its starboard at the replanning time: its position at t = 0
    # of the planning clock is projected back along the new course (what Planner.replan expects).
    t0 = s.targets[0]
    tx, ty, _ = t0.at(own.t_s)
    course = t0.course_rad + math.radians(30.0)
    back = own.t_s * t0.speed_mps
    moved = dqsd.Target("head-on", tx - back * math.cos(course), ty - back * math.sin(course), course,
                        t0.speed_mps, t0.length_m, t0.beam_m)
    assert moved.at(own.t_s)[:2] == pytest.approx((tx, ty), abs=1e-6)
    again = p.replan(own, [moved], 10.0)
    assert again.has_route
    assert again.track[0, [col["t_s"], col["x_m"], col["y_m"]]] == pytest.approx((own.t_s, own.x_m, own.y_m), abs=1e-6)
    end = again.track[-1, [col["x_m"], col["y_m"]]]
    assert np.hypot(*(end - np.array(s.goal))) <= s.goal_radius_m + 1e-6


def test_plan_route_smooths_or_says_why_not():
    s = budgeted(dqsd.read_scenario(os.path.join(MAPS, "open-sea-head-on.yaml")), iterations=200)
    s.smoothing.max_iterations = 30
    f = dqsd.plan_route(s, 20.0)
    assert f.has_route
    assert f.smoothing_status in {"smoothed", "not_better", "solver_failed", "check_failed"}
    # The route to sail is the smoothed one exactly when smoothing won.
    if f.smoothed:
        assert f.cost <= f.plan.cost
    else:
        np.testing.assert_array_equal(f.track, f.plan.track)
    assert f.track[0, 1:3] == pytest.approx(s.start, abs=1e-6)
    # What `dqsd plan` prints (smooth::brief_report): the smoothing line names its status.
    lines = str(f).splitlines()
    assert lines[0].startswith("exact (")
    assert lines[2].startswith("  smoothing: " + f.smoothing_status + " (cost ")
    assert lines[3].startswith("  COLREGs: ")


def test_the_domain_has_the_papers_closed_forms():
    d = dqsd.domain(speed_kn=15, rudder_deg=20, human=(-1, -1, -1), env=(0.5, 0.5, 0.5, 0.5))
    assert d["k"] == pytest.approx(math.exp(1.0 - math.exp(-1.0)), abs=1e-9)  # eq. (21) at R = e^-1
    assert d["C"] == pytest.approx(1.0, abs=1e-9)  # eq. (24): the rule table's middle
    for side in ("fore", "aft", "starb", "port"):
        assert d["R_%s_m" % side] == pytest.approx(d["C"] * d["Q_%s_m" % side])
    # eq. (15) from the manoeuvre figures: L + A_d, L + D/2, B + D/2, B + αD/2 (α = 0.75 default).
    L, B, A, D = d["length_m"], d["beam_m"], d["advance_m"], d["turning_diameter_m"]
    assert (d["Q_fore_m"], d["Q_aft_m"], d["Q_starb_m"], d["Q_port_m"]) == pytest.approx(
        (L + A, L + D / 2, B + D / 2, B + 0.75 * D / 2), rel=1e-9)
    calm = dqsd.domain(speed_kn=15, rudder_deg=20, human=(0, 0, 0))
    assert calm["k"] == pytest.approx(1.0)  # eq. (21): a navigator in the best state, reliability 1
    with pytest.raises(ValueError, match="speed_kn"):
        dqsd.domain(speed_kn=-3, rudder_deg=0)
    with pytest.raises(ValueError, match="rudder"):
        dqsd.domain(speed_kn=10, rudder_deg=80)


def test_a_bench_run_and_its_config_survive_pickling():
    """What benchmarks/distributed sends between processes: the config to a worker and the record
    back. The record is carried by its runs.csv cells (17 digits), so every field comes back
    exactly; a run of the list is the one of its slot (scenario-major, then planner, then run)."""
    import pickle
    head_on = os.path.abspath(os.path.join(MAPS, "open-sea-head-on.yaml"))
    config = dqsd.BenchConfig([head_on], ["sst", "grid-astar"], runs=2, iterations=200,
                              seed_base=11, smooth=False)
    assert config.run_count() == 4
    assert config.slot(2) == (head_on, "grid-astar", 0)
    back = pickle.loads(pickle.dumps(config))
    assert (back.scenarios, back.planners, back.runs, back.iterations, back.seed_base,
            back.smooth) == ([head_on], ["sst", "grid-astar"], 2, 200, 11, False)
    record = dqsd.bench_run(back, 3)
    assert (record.index, record.planner, record.seed) == (3, "grid-astar", 12)
    assert record.scenario == "open-sea-head-on"
    again = pickle.loads(pickle.dumps(record))
    assert again.as_dict() == record.as_dict()
    assert list(record.as_dict()) == list(dqsd.BENCH_COLUMNS)
    assert float(again.as_dict()["cost"]) == record.cost and again.time_s == record.time_s
    with pytest.raises(ValueError, match="is not a planner"):
        dqsd.bench_check(dqsd.BenchConfig([head_on], ["warp"]))
    with pytest.raises(ValueError, match="runs = 0"):
        dqsd.BenchConfig([head_on], runs=0)
    with pytest.raises(ValueError, match="the run list has 4 runs"):
        dqsd.bench_run(config, 4)


def test_a_traffic_situation_reads_as_its_yaml(tmp_path):
    """maps/imazu/imazu-05.json (DNV maritime-schema 0.2.0) against its YAML: the same ships."""
    y = dqsd.read_scenario(os.path.join(MAPS, "imazu", "imazu-05.yaml"))
    j = dqsd.read_scenario(os.path.join(MAPS, "imazu", "imazu-05.json"))
    assert j.name == y.name == "imazu-05"
    assert j.start == pytest.approx(y.start, abs=0.05)
    assert j.goal == pytest.approx(y.goal, abs=0.05)
    assert j.heading_rad == pytest.approx(y.heading_rad)
    assert j.speed_mps == pytest.approx(y.speed_mps)
    assert len(j.targets) == len(y.targets) == 2
    for a, b in zip(j.targets, y.targets):
        assert a.position == pytest.approx(b.position, abs=0.05)
    s, notes = dqsd.read_traffic_situation(os.path.join(MAPS, "imazu", "imazu-05.json"))
    assert s.goal == pytest.approx(j.goal)
    assert any("preset 'esso-osaka'" in n for n in notes), notes
    bad = tmp_path / "bad.json"
    bad.write_text('{"version": "0.2.0", "ownShip": {"static": {"id": 1}, "waypoints": "none"}}')
    with pytest.raises(ValueError, match=r"/ownShip/waypoints.*expected an array"):
        dqsd.read_scenario(str(bad))
