import math
from pathlib import Path

import numpy as np
import pytest

import auvplan as ap

QUICK = dict(path_iterations=15, path_polish_evaluations=100, route_kicks=100)
DATA = Path(__file__).resolve().parents[2] / "data" / "ocean"


def test_paper_scenario_is_the_papers_set_up():
    s = ap.Scenario.paper(3)
    assert (s.n_nodes, s.n_vortices, s.grid, s.battery_time) == (40, 11, 100, 7200.0)
    assert (s.extent_x, s.extent_y, s.extent_z) == (10000.0, 10000.0, 100.0)
    assert s.vehicle().speed == pytest.approx(ap.units.knots_to_mps(5.5))
    g = s.graph()
    assert g.n_nodes == 40 and g.is_connected()
    field = s.truth_field()
    assert field.x.shape == (100,) and field.y.shape == (100,)
    start, target = s.endpoints(g)
    assert start != target


def test_toml_round_trip_and_errors(tmp_path):
    s = ap.Scenario.paper(7)
    s.forecast_error = 0.1
    s.policy = "reserve"
    path = tmp_path / "mission.toml"
    s.save(path)
    assert ap.Scenario.load(path) == s
    with pytest.raises(ValueError, match="no such file"):
        ap.Scenario.load(tmp_path / "missing.toml")
    with pytest.raises(ValueError, match="TOML"):
        ap.Scenario.from_toml("[scenario\nseed = ")
    with pytest.raises(ValueError, match="scenario.warp"):
        ap.Scenario.from_toml("[scenario]\nwarp = 9\n")
    with pytest.raises(ValueError, match="scenario.n_nodes"):
        ap.Scenario.from_toml('[scenario]\nn_nodes = "forty"\n')
    with pytest.raises(ValueError, match="battery_time"):
        ap.Scenario.from_toml("[scenario]\nbattery_time = -5.0\n")
    with pytest.raises(ValueError, match="policy"):
        ap.Scenario.from_toml('[scenario]\npolicy = "lazy"\n')
    with pytest.raises(ValueError, match="\\[scenario\\]"):
        ap.Scenario.from_toml("seed = 1\n")


def test_run_mission_completes_and_is_reproducible():
    s = ap.Scenario.paper(1)
    a = ap.run_mission(s, seed=2, **QUICK)
    assert a.status == "completed", a.message
    assert a.remaining_time >= 0 and a.route_time <= 7200.0
    assert a.route_time == pytest.approx(sum(leg.actual_time for leg in a.legs))
    b = ap.run_mission(s, seed=2, **QUICK)
    assert a.visited == b.visited and [r.at_node for r in a.reroutes] == [r.at_node for r in b.reroutes]


def test_forecast_error_and_reserve_policy():
    s = ap.Scenario.paper(1)
    s.forecast_error = 0.3
    s.policy = "reserve"
    r = ap.run_mission(s, seed=0, reserve=300.0, **QUICK)
    assert r.policy == "reserve"
    assert r.status in ("completed", "battery_exhausted")
    for reroute in r.reroutes:
        assert reroute.remaining_time >= 0.0 and reroute.reason
    assert not math.isnan(r.remaining_time)


def test_mission_route_objective_and_margins():
    # A mission's routes fill the battery by default (score_fill); score is selectable. Compared
    # under the paper's policy, which spends no margin on an exact forecast.
    assert ap.MissionOptions().route.objective == "score_fill"
    assert ap.MissionOptions().reserve == 300.0 and ap.MissionOptions().forecast_margin == 0.03
    s = ap.Scenario.paper(3)
    filled = ap.run_mission(s, seed=3, policy="paper", **QUICK)
    plain = ap.run_mission(s, seed=3, policy="paper", route_objective="score", **QUICK)
    assert len(set(filled.visited)) >= len(set(plain.visited)) - 1
    assert filled.route_time >= plain.route_time - 1.0
    s.policy = "reserve"
    s.forecast_error = 0.2
    r = ap.run_mission(s, seed=3, forecast_margin=0.05, learn_forecast_error=True, **QUICK)
    assert r.status in ("completed", "infeasible_start")
    with pytest.raises(ValueError, match="forecast_margin"):
        ap.run_mission(s, forecast_margin=-0.5)
    with pytest.raises(ValueError, match="objective"):
        ap.run_mission(s, route_objective="most")


def test_run_mission_bad_options():
    with pytest.raises(ValueError, match="warp"):
        ap.run_mission(ap.Scenario.paper(0), warp=1)
    with pytest.raises(ValueError, match="reserve"):
        ap.run_mission(ap.Scenario.paper(0), reserve=-1.0)


def test_policy_settings_are_scenario_keys(tmp_path):
    s = ap.Scenario.paper(2)
    s.policy = "robust"
    s.robust_sigmas = 2.5
    s.leg_error_sd = 0.08
    s.learn_forecast_error = False
    s.reserve = 120.0
    path = tmp_path / "robust.toml"
    s.save(path)
    assert "learn_forecast_error = false" in path.read_text()
    assert ap.Scenario.load(path) == s
    defaults = ap.MissionOptions()
    for name in ("reserve", "early_gain", "forecast_margin", "learn_forecast_error", "bias_prior_sd", "leg_error_sd",
                 "unresolved_sd", "unresolved_seconds", "robust_sigmas", "robust_slack", "reroute_tolerance"):
        assert getattr(ap.Scenario(), name) == getattr(defaults, name), name
    # The robust policy is the default, in the scenario and in C++'s MissionOptions.
    assert ap.Scenario().policy == "robust" and defaults.policy == "robust"
    with pytest.raises(ValueError, match="unresolved_seconds"):
        ap.Scenario.from_toml("[scenario]\nunresolved_seconds = -2\n")
    with pytest.raises(ValueError, match="robust_sigmas"):
        ap.Scenario.from_toml("[scenario]\nrobust_sigmas = -1.0\n")
    with pytest.raises(ValueError, match="leg_error_sd"):
        ap.Scenario.from_toml("[scenario]\nleg_error_sd = 0.0\n")
    with pytest.raises(ValueError, match="learn_forecast_error"):
        ap.Scenario.from_toml("[scenario]\nlearn_forecast_error = 1\n")
    # The scenario's settings reach the supervisor; run_mission's options override them.
    r = ap.run_mission(s, seed=2, **QUICK)
    assert r.policy == "robust"
    with pytest.raises(ValueError, match="robust_sigmas"):
        ap.run_mission(s, robust_sigmas=-2.0, **QUICK)


def test_forecast_ensemble_scatters_about_the_forecast():
    # The members are the forecast perturbed again by the scenario's error model: seeded, as many as
    # forecast_members, none for an exact forecast; the robust policy reads them, the others not.
    s = ap.Scenario.paper(4)
    assert s.forecast_ensemble(4) == []  # forecast_error 0: the forecast is the truth
    s.forecast_error = 0.2
    members = s.forecast_ensemble(4, members=3)
    assert len(members) == 3 and len(s.forecast_ensemble(4)) == s.forecast_members == 64
    graph, vehicle = s.graph(), s.vehicle()
    forecast = ap.expected_edge_times(graph, vehicle, field=s.forecast_field(4))
    truth = ap.expected_edge_times(graph, vehicle, field=s.truth_field())
    times = [ap.expected_edge_times(graph, vehicle, field=m) for m in s.forecast_ensemble(4, members=8)]
    again = ap.expected_edge_times(graph, vehicle, field=s.forecast_ensemble(4, members=1)[0])
    np.testing.assert_array_equal(again, times[0])  # seeded
    ok = np.isfinite(forecast) & np.isfinite(truth) & np.all(np.isfinite(times), axis=0)
    spread = np.std(np.log(np.array(times)[:, ok] / forecast[ok]), axis=0)
    error = np.abs(np.log(truth[ok] / forecast[ok]))
    # The members' spread is the size of the forecast's error (same model, same amplitude) ...
    assert 0.5 < np.median(spread) / np.median(error) < 3.0
    # ... and larger where the error is: the legs with the widest spread have the largest errors.
    wide = spread > np.median(spread)
    assert np.mean(error[wide]) > 1.3 * np.mean(error[~wide])
    with pytest.raises(ValueError, match="forecast_members"):
        ap.Scenario.from_toml("[scenario]\nforecast_members = 1\n")
    with pytest.raises(ValueError, match="forecast_members"):
        ap.run_mission(s, forecast_members=-3, **QUICK)
    with pytest.raises(ValueError, match="members"):
        s.forecast_ensemble(4, members=-1)
    with pytest.raises(ValueError, match="unresolved_sd"):
        ap.Scenario.from_toml("[scenario]\nunresolved_sd = -0.1\n")
    sup = ap.MissionSupervisor(graph, s.forecast_field(4), vehicle, s.battery_time, *s.endpoints(graph),
                               _robust(), forecast_members=members)
    assert sup.n_forecast_members == 3
    r = ap.run_mission(s, seed=4, policy="robust", forecast_members=4, **QUICK)
    assert r.status in ("completed", "infeasible_start")


def test_forecast_error_on_real_data_is_the_gridded_model():
    # With a currents file, forecast_error perturbs the data (auvplan.currents.perturbed): seeded,
    # on a regular grid only, and its members are that model applied again.
    s = ap.Scenario(waypoints=str(DATA / "wa_waypoints.csv"), currents=str(DATA / "gridded_current.nc"),
                    start="A", target="H", battery_time=90000.0, forecast_error=0.3)
    with pytest.raises(ValueError, match="currents_resolution"):
        s.forecast_field(1)
    s.currents_resolution = 2000.0
    truth = s.truth_field()
    pts = np.column_stack([truth.x[5:-5:7], truth.y[5:-5:7][:len(truth.x[5:-5:7])], np.zeros(len(truth.x[5:-5:7]))])
    pts = pts[np.all(np.isfinite(truth.velocity(pts)), axis=1)]
    assert len(pts) > 3
    one, again, two = (s.forecast_field(k).velocity(pts) for k in (1, 1, 2))
    np.testing.assert_array_equal(one, again)
    assert not np.allclose(one, two) and not np.allclose(one, truth.velocity(pts))
    members = s.forecast_ensemble(1, members=3)
    assert len(members) == 3 and not np.allclose(members[0].velocity(pts), one)
    with pytest.raises(ValueError, match="forecast_correlation_length"):
        ap.Scenario.from_toml("[scenario]\nforecast_correlation_length = 0\n")
    with pytest.raises(ValueError, match="forecast_displacement"):
        ap.Scenario.from_toml("[scenario]\nforecast_displacement = -1\n")


def _robust():
    o = ap.MissionOptions()
    o.policy = "robust"
    return o


def test_planner_options_are_a_scenario_table(tmp_path):
    s = ap.Scenario.paper(2)
    s.planners = {"route_objective": "score", "route_kicks": 100, "path_iterations": 15,
                  "path_polish_evaluations": 100}
    path = tmp_path / "planners.toml"
    s.save(path)
    text = path.read_text()
    assert "\n[planners]\n" in text and 'route_objective = "score"' in text and "route_kicks = 100" in text
    back = ap.Scenario.load(path)
    assert back == s
    from_table = ap.run_mission(back, seed=2)
    from_call = ap.run_mission(ap.Scenario.paper(2), seed=2, **s.planners)
    assert from_table.visited == from_call.visited and from_table.route_time == from_call.route_time
    overridden = ap.run_mission(back, seed=2, route_objective="score_fill")  # the call's options win
    assert overridden.route_time == ap.run_mission(ap.Scenario.paper(2), seed=2,
                                                   **{**s.planners, "route_objective": "score_fill"}).route_time
    for text, match in [("[scenario]\n[planners]\nroute_kiks = 3\n", "route_kiks.*not an option of the scenario"),
                        ("[scenario]\n[planners]\nroute_kicks = -3\n", "route_kicks = -3"),
                        ("[scenario]\n[planners]\npath_solver = 3\n", "path_solver"),
                        ("[scenario]\n[planners]\nroute_kicks = [1, 2]\n", "planners.route_kicks"),
                        ("[scenario]\n[planners]\npolicy = 'robust'\n", r"planners.policy: a policy setting"),
                        ("[scenario]\n[planner]\nroute_kicks = 3\n", r"unknown table \[planner\]"),
                        ("[scenario]\nplanners = 3\n", "planners: unknown setting"),
                        ("planners = 3\n[scenario]\n", "planners: must be a table")]:
        with pytest.raises(ValueError, match=match):
            ap.Scenario.from_toml(text)


def test_robust_policy_over_seeded_missions():
    # A statistical test on fixed seeds (not a timing test): 24 missions with a forecast error of
    # 0.2, each policy on the same missions. The robust policy exhausts no battery and still uses
    # most of it; the paper policy, which trusts the forecast, runs out on some.
    runs = {}
    for policy in ("paper", "robust"):
        out = []
        for k in range(24):
            s = ap.Scenario.paper(k)
            s.forecast_error = 0.2
            s.policy = policy
            out.append(ap.run_mission(s, seed=k))
        runs[policy] = out
    robust = runs["robust"]
    assert not any(r.status == "battery_exhausted" for r in robust), [r.message for r in robust]
    completed = [r for r in robust if r.status == "completed"]
    assert len(completed) >= 20 and all(r.remaining_time >= 0 for r in completed)
    # A mission that does not set out says why: its way home does not fit at the quantile.
    assert all("pessimistic quantile" in r.message for r in robust if r.status == "infeasible_start")
    assert sum(r.route_time / r.battery_time for r in completed) / len(completed) >= 0.95
    assert any(r.status == "battery_exhausted" for r in runs["paper"])
