"""dqsd.simulate (sim/, docs/simulate.md): a short closed loop, checked with NumPy on the returned
tracks rather than against the binding's own figures."""
import os

import numpy as np

import dqsd

MAPS = os.environ.get("DQSD_MAPS", os.path.join(os.path.dirname(__file__), "..", "..", "maps"))


def test_simulate_reaches_the_goal_and_its_figures_match_the_tracks():
    path = os.path.join(MAPS, "simulate", "crossing-port-give-way.yaml")
    sc = dqsd.read_scenario(path)
    r = dqsd.simulate(path, replan_s=300.0, iterations=100)
    assert r.status == "reached_goal"
    assert r.contact is None
    own = r.own_track
    assert own.shape[1] == len(dqsd.TRACK_COLUMNS)
    goal = np.array(sc.goal)
    assert np.hypot(*(own[-1, 1:3] - goal)) <= sc.goal_radius_m
    # The target's actual track has the own track's times; the least distance is theirs.
    tt = r.target_tracks["from-port"]
    assert tt.shape == (own.shape[0], 5)
    np.testing.assert_allclose(tt[:, 0], own[:, 0])
    d = np.hypot(tt[:, 1] - own[:, 1], tt[:, 2] - own[:, 2])
    assert abs(d.min() - r.least_distance_m) < 1e-6
    assert r.targets[0].behaviour == "give_way"
    assert r.targets[0].altered_at_s is not None
    # It altered 40 degrees to starboard of 090 (0.5 deg/s: 130 degrees after 80 s).
    t80 = np.searchsorted(tt[:, 0], r.targets[0].altered_at_s + 80.0)
    assert abs(np.degrees(tt[t80, 3]) - 130.0) < 0.5
    assert r.passage_ratio == r.passage_time_s / r.straight_time_s
    assert r.replans >= 2


def test_simulate_plans_for_the_ship_it_sails_unless_asked():
    path = os.path.join(MAPS, "simulate", "crossing-port-give-way.yaml")
    r = dqsd.simulate(path, replan_s=600.0, iterations=50, time_limit_s=120.0)
    assert r.planner_ship == "sailed"
    assert r.own_ship == "kvlcc2-linearised"
    other = dqsd.simulate(path, replan_s=600.0, iterations=50, time_limit_s=120.0,
                          planner_ship="scenario")
    assert other.planner_ship == "scenario"
    assert other.own_ship == "esso-osaka"  # the scenario's preset
    try:
        dqsd.simulate(path, planner_ship="bogus")
    except ValueError as e:
        assert "planner_ship" in str(e)
    else:
        raise AssertionError("an unknown planner_ship was accepted")
