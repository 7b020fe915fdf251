"""Planning calls release the GIL, and a seed gives the same mission alone, in threads beside
others, and in batch worker processes."""

import sys
import threading
import time
from concurrent.futures import ThreadPoolExecutor

import numpy as np

import auvplan as ap
from auvplan.experiment import batch

FIELD = ap.LambVortexField.random(11, seed=4, peak_speed_ratio=0.5)
V = ap.Vehicle.paper()


def leg(seed):
    return ap.plan_local_path([500.0, 500.0, 10.0], [3500.0, 2500.0, 10.0], FIELD, V, seed=seed)


def route(seed):
    g = ap.OperatingGraph.random(300, seed=seed)
    return ap.plan_route(g, 0, 299, 40000.0, V, seed=seed, cost_model="paper")


def test_the_gil_is_released_while_planning():
    # Count in Python while another thread is inside one planning call. Were the GIL held through
    # the call, the count could move at most for about one switch interval (the interpreter hands
    # the GIL over at most that often); released, it moves for the whole call. The call is a leg
    # planned for a fixed 3 000 FOA iterations (about a second), so its length does not vary.
    def one_call():
        ap.plan_local_path([500.0, 500.0, 10.0], [3500.0, 2500.0, 10.0], FIELD, V, seed=1, iterations=3000)

    count = 0
    marks = {}
    done = threading.Event()

    def plan():
        marks["start"] = count
        one_call()
        marks["end"] = count
        done.set()

    never = threading.Event()
    rate_start = time.perf_counter()  # the counting rate of the same loop, to size the bound
    while not never.is_set() and count < 200000:
        count += 1
    per_second = count / (time.perf_counter() - rate_start)
    count = 0
    t = threading.Thread(target=plan)
    t.start()
    while not done.is_set():
        count += 1
    t.join()
    held_at_most = 2 * per_second * sys.getswitchinterval()
    assert marks["end"] - marks["start"] > 10 * held_at_most


def test_two_threads_plan_the_same_as_one_after_the_other():
    seeds = [3, 4, 5, 6]
    alone_legs = [leg(s) for s in seeds]
    alone_routes = [route(s) for s in seeds]
    with ThreadPoolExecutor(max_workers=2) as pool:
        threaded_legs = list(pool.map(leg, seeds))
        threaded_routes = list(pool.map(route, seeds))
    for a, b in zip(alone_legs, threaded_legs):
        assert a.travel_time == b.travel_time and np.array_equal(a.points, b.points)
    for a, b in zip(alone_routes, threaded_routes):
        assert a.nodes == b.nodes and a.time == b.time


def _mission(k):
    r = ap.run_mission(ap.Scenario.paper(k), seed=k)
    return list(r.visited), r.route_time, r.remaining_time, r.status


def test_missions_are_identical_alone_in_threads_and_in_batch_workers(tmp_path):
    alone = [_mission(k) for k in range(4)]
    with ThreadPoolExecutor(max_workers=2) as pool:
        threaded = list(pool.map(_mission, range(4)))
    assert threaded == alone
    data = batch(ap.Scenario.paper(0), 4, tmp_path, workers=2, progress=False)
    in_workers = [(m["visited"], m["route_time"], m["remaining_time"], m["status"]) for m in data["missions"]]
    assert in_workers == alone


def test_one_supervisor_shared_by_eight_threads_refuses_concurrent_calls():
    # Eight threads hammer one supervisor: every call either runs alone or is refused with the
    # in-use error; nothing crashes and the mission that results is the one a single thread flies.
    g = ap.OperatingGraph.random(40, seed=0)
    alone = ap.MissionSupervisor(g, FIELD, V, 7200.0, 0, 39).run(FIELD)
    shared = ap.MissionSupervisor(g, FIELD, V, 7200.0, 0, 39)
    refused, other = [], []
    stop = threading.Event()

    def poke():
        while not stop.is_set():
            for call in (shared.report, shared.done, lambda: shared.current_node, lambda: shared.planned_route):
                try:
                    call()
                except ap.AuvplanError as e:
                    (refused if "in use by another thread" in str(e) else other).append(str(e))

    pokers = [threading.Thread(target=poke) for _ in range(7)]
    for t in pokers:
        t.start()
    try:
        while True:
            try:
                report = shared.run(FIELD)
                break
            except ap.AuvplanError as e:  # a poker held it at that moment: try again
                assert "in use by another thread" in str(e)
    finally:
        stop.set()
        for t in pokers:
            t.join()
    assert not other
    assert report.status == alone.status and list(report.visited) == list(alone.visited)
    assert refused  # the pokers did meet the running mission


def _hammer(call, mutate, threads=8, calls_each=6):
    """`threads - 1` threads each make `calls_each` calls while the last one keeps mutating the
    shared arguments; the results, in no particular order."""
    results, errors = [], []
    stop = threading.Event()

    def caller():
        try:
            for _ in range(calls_each):
                results.append(call())
        except Exception as e:  # noqa: BLE001 - reported by the assertion below
            errors.append(repr(e))

    def mutator():
        k = 0
        while not stop.is_set():
            mutate(k)
            k += 1

    callers = [threading.Thread(target=caller) for _ in range(threads - 1)]
    m = threading.Thread(target=mutator)
    m.start()
    for t in callers:
        t.start()
    for t in callers:
        t.join()
    stop.set()
    m.join()
    assert not errors
    return results


def test_a_route_request_and_options_changed_by_another_thread_during_calls():
    # The bound planners copy their option structs before they release the GIL: while one thread
    # flips the request's budget and edge times and the options' objective, seven others plan;
    # each route is the one a single thread gets for one of the combinations, nothing crashes.
    from auvplan import _core

    g = ap.OperatingGraph.random(60, seed=2)
    request = ap.route.request(g, 0, 59, 9000.0, V, cost_model="paper")
    times = [np.array(request.edge_times), 1.1 * np.array(request.edge_times)]
    options = _core.RoutePlannerOptions()
    options.kicks = 20
    objectives = [options.objective, "score"]

    def setting(k):
        request.budget = (9000.0, 7000.0)[k % 2]
        request.edge_times = times[(k // 2) % 2]
        options.objective = objectives[(k // 4) % 2]

    expected = set()
    for k in range(8):
        setting(k)
        expected.add(tuple(_core._plan_route(g, request, options).nodes))
    found = _hammer(lambda: tuple(_core._plan_route(g, request, options).nodes), setting)
    assert set(found) <= expected


def test_local_path_options_changed_by_another_thread_during_calls():
    from auvplan import _core

    options = _core.LocalPathOptions()
    options.settings.foa.iterations = 8
    options.polish_evaluations = 50
    a, b = np.array([500.0, 500.0, 10.0]), np.array([3500.0, 2500.0, 10.0])

    def setting(k):
        options.problem.control_points = (6, 8)[k % 2]
        options.settings.foa.seed = (k // 2) % 2

    expected = set()
    for k in range(4):
        setting(k)
        expected.add(_core._plan_local_path(a, b, FIELD, V, options).travel_time)
    found = _hammer(lambda: _core._plan_local_path(a, b, FIELD, V, options).travel_time, setting, calls_each=3)
    assert set(found) <= expected


def test_shared_read_only_objects_answer_eight_threads_as_they_answer_one():
    # Graphs, fields, obstacles and problems are immutable after construction: eight threads
    # reading one of each get exactly the single-thread answers.
    g = ap.OperatingGraph.random(200, seed=3)
    edge_times = ap.expected_edge_times(g, V, cost_model="paper")
    zone = ap.NoGoZone([np.array([[1500.0, 1500.0], [2500.0, 1500.0], [2500.0, 2500.0], [1500.0, 2500.0]])])
    blocked = ap.ObstructedField(FIELD, ap.Obstacles([zone]))
    points = np.random.default_rng(0).uniform(0.0, 10000.0, (2000, 3))
    problem = ap.LocalPathProblem([500.0, 500.0, 10.0], [3500.0, 2500.0, 10.0], FIELD, V)
    x = np.random.default_rng(1).uniform(*np.array(problem.bounds).T)
    reads = {
        "field": lambda: FIELD.velocity(points[:, :2], 0.0).tobytes(),
        "obstructed field": lambda: blocked.velocity(points[:, :2], 0.0).tobytes(),
        "graph": lambda: tuple(g.shortest_times(0, edge_times)),
        "problem": lambda: repr(problem.evaluate(x).travel_time),
    }
    for name, read in reads.items():
        alone = read()
        found = _hammer(read, lambda k: None, calls_each=20)
        assert all(r == alone for r in found), name
