"""Type stubs of the private extension module auvplan._core (re-exported by auvplan)."""

from typing import Callable, Optional, Sequence, Union

import numpy as np
import numpy.typing as npt

from . import units as units

__version__: str
ArrayLike = npt.ArrayLike
FloatArray = npt.NDArray[np.float64]

class AuvplanError(RuntimeError): ...
class DomainError(AuvplanError): ...
class SolverError(AuvplanError): ...

class Vehicle:
    speed: float
    surge_max: float
    sway_max: float
    pitch_max: float
    yaw_rate_max: float
    crab_angle_max: float
    def __init__(
        self,
        speed: float = ...,
        surge_max: float = ...,
        sway_max: float = ...,
        pitch_max: float = ...,
        yaw_rate_max: float = ...,
        crab_angle_max: float = ...,
    ) -> None: ...
    @staticmethod
    def paper() -> Vehicle: ...
    @staticmethod
    def unconstrained(speed: float) -> Vehicle: ...

class CurrentField:
    @property
    def is_steady(self) -> bool: ...
    @property
    def has_gaps(self) -> bool: ...
    @property
    def time_span(self) -> tuple[float, float]: ...
    @property
    def out_of_domain(self) -> str: ...
    def velocity(self, points: ArrayLike, t: Union[float, ArrayLike] = 0.0) -> FloatArray: ...
    def sample(self, points: ArrayLike, t: Union[float, ArrayLike] = 0.0) -> FloatArray: ...

class UniformCurrentField(CurrentField):
    u: float
    v: float
    def __init__(self, u: float, v: float) -> None: ...

class LambVortexField(CurrentField):
    centers: FloatArray
    radii: FloatArray
    circulations: FloatArray
    def __init__(self, centers: ArrayLike, radii: ArrayLike, circulations: ArrayLike) -> None: ...
    @staticmethod
    def random(
        n_vortices: int = 11,
        extent: Sequence[float] = (10000.0, 10000.0),
        seed: int = 0,
        *,
        radius_range: Sequence[float] = (500.0, 1500.0),
        peak_speed_ratio: float = 0.5,
        vehicle_speed: float = ...,
    ) -> LambVortexField: ...
    @staticmethod
    def single_vortex_peak_speed(radius: float, circulation: float) -> float: ...
    @staticmethod
    def peak_radius_ratio() -> float: ...

class GridCurrentField(CurrentField):
    x: FloatArray
    y: FloatArray
    z: FloatArray
    t: FloatArray
    def __init__(
        self,
        x: ArrayLike,
        y: ArrayLike,
        u: ArrayLike,
        v: ArrayLike,
        t: Optional[ArrayLike] = None,
        *,
        z: Optional[ArrayLike] = None,
        out_of_domain: str = "clamp",
    ) -> None: ...

class CurvilinearCurrentField(CurrentField):
    px: FloatArray
    py: FloatArray
    z: FloatArray
    t: FloatArray
    def __init__(
        self,
        px: ArrayLike,
        py: ArrayLike,
        u: ArrayLike,
        v: ArrayLike,
        t: Optional[ArrayLike] = None,
        *,
        z: Optional[ArrayLike] = None,
        out_of_domain: str = "error",
    ) -> None: ...
    def grid_position(self, points: ArrayLike) -> FloatArray: ...

class Bathymetry:
    resolution: float
    px: FloatArray
    py: FloatArray
    depths: FloatArray
    def __init__(self, x: ArrayLike, y: ArrayLike, depth: ArrayLike) -> None: ...
    def depth(self, points: ArrayLike) -> Union[FloatArray, float]: ...

class NoGoZone:
    rings: list[FloatArray]
    min_depth: float
    max_depth: float
    name: str
    def __init__(
        self, rings: Sequence[ArrayLike], *, min_depth: float = ..., max_depth: float = ..., name: str = ""
    ) -> None: ...

class Obstacles:
    zones: list[NoGoZone]
    bathymetry: Optional[Bathymetry]
    min_altitude: float
    max_depth: float
    def __init__(
        self,
        zones: Sequence[NoGoZone] = (),
        *,
        bathymetry: Optional[Bathymetry] = None,
        min_altitude: float = 0.0,
        max_depth: float = ...,
    ) -> None: ...
    def blocked(self, points: ArrayLike) -> Union[npt.NDArray[np.bool_], bool]: ...
    def reason(self, point: ArrayLike) -> str: ...
    def segment_blocked(self, a: ArrayLike, b: ArrayLike) -> bool: ...

class ObstructedField(CurrentField):
    field: CurrentField
    obstacles: Obstacles
    def __init__(self, field: CurrentField, obstacles: Obstacles) -> None: ...

EdgeTimes = Union[ArrayLike, Callable[[int, int], float]]

class OperatingGraph:
    n_nodes: int
    n_edges: int
    positions: FloatArray
    edges: npt.NDArray[np.int32]
    scores: FloatArray
    def __init__(self, positions: ArrayLike, edges: ArrayLike, scores: Optional[ArrayLike] = None) -> None: ...
    @staticmethod
    def random(
        n_nodes: int = 40, extent: Sequence[float] = (10000.0, 10000.0, 100.0), seed: int = 0, *, k_nearest: int = 4
    ) -> OperatingGraph: ...
    def neighbors(self, node: int) -> list[int]: ...
    def edge_index(self, a: int, b: int) -> int: ...
    def has_edge(self, a: int, b: int) -> bool: ...
    def edge_lengths(self) -> FloatArray: ...
    def distance(self, a: int, b: int) -> float: ...
    def is_connected(self) -> bool: ...
    def shortest_times(self, source: int, edge_times: EdgeTimes) -> FloatArray: ...
    def shortest_path(self, source: int, target: int, edge_times: EdgeTimes) -> list[int]: ...

class BSpline:
    degree: int
    control_points: FloatArray
    knots: list[float]
    def __init__(self, control_points: ArrayLike, degree: int = 3) -> None: ...
    def evaluate(self, u: Union[float, ArrayLike]) -> FloatArray: ...
    def derivative(self, u: Union[float, ArrayLike], order: int = 1) -> FloatArray: ...
    def sample(self, m: int) -> FloatArray: ...
    def sample_arc_length(self, m: int) -> FloatArray: ...
    def length(self, u: float = 1.0) -> float: ...

class PathStates:
    time: FloatArray
    position: FloatArray
    yaw: FloatArray
    pitch: FloatArray
    yaw_rate: FloatArray
    ground_velocity: FloatArray
    water_velocity: FloatArray
    current: FloatArray

class PathCost:
    travel_time: float
    length: float
    cost: float
    feasible: bool
    violations: dict[str, float]
    no_data_at: FloatArray
    no_data_time: float

class PathEvaluation(PathCost):
    states: PathStates

class PathCostOptions:
    cost_model: str
    start_time: float
    weight_surge: float
    weight_sway: float
    weight_pitch: float
    weight_yaw_rate: float
    weight_crab: float
    weight_current: float
    def __init__(self) -> None: ...

def evaluate_path(
    points: ArrayLike,
    field: CurrentField,
    vehicle: Vehicle,
    *,
    cost_model: str = "physical",
    start_time: float = 0.0,
    weight_surge: float = 1000.0,
    weight_sway: float = 1000.0,
    weight_pitch: float = 1000.0,
    weight_yaw_rate: float = 1000.0,
    weight_crab: float = 1000.0,
    weight_current: float = 1000.0,
) -> PathEvaluation: ...
def straight_leg_time(
    a: ArrayLike, b: ArrayLike, field: CurrentField, speed: float, *, start_time: float = 0.0, samples: int = 32
) -> float: ...

class ReferencePath:
    reachable: bool
    message: str
    points: FloatArray
    travel_time: float
    lattice_nodes: int

class ReferencePlannerOptions:
    grid_cells: int
    stencil_radius: int
    window_margin: float
    start_time: float
    samples_per_move: int
    relax_sweeps: int
    clearance: float
    def __init__(self) -> None: ...

def reference_path(
    start: ArrayLike,
    goal: ArrayLike,
    field: CurrentField,
    speed: float,
    *,
    grid_cells: int = 160,
    stencil_radius: int = 4,
    window_margin: float = 0.5,
    start_time: float = 0.0,
    samples_per_move: int = 2,
    relax_sweeps: int = 40,
    clearance: float = 0.0,
) -> ReferencePath: ...

class IterationLog:
    iteration: npt.NDArray[np.int32]
    evaluations: npt.NDArray[np.int64]
    best: FloatArray
    best_violation: FloatArray
    mean: FloatArray
    q25: FloatArray
    median: FloatArray
    q75: FloatArray
    worst: FloatArray
    best_x: FloatArray
    def __len__(self) -> int: ...

class OptimizeResult:
    x: FloatArray
    cost: float
    violation: float
    status: str
    evaluations: int
    iterations: int
    seed: int
    wall_time: float
    solver: str
    log: IterationLog

class FireflyOptions:
    seed: int
    population: int
    iterations: int
    beta0: float
    gamma: float
    alpha0: float
    kappa: float
    time_limit: float
    max_evaluations: int
    initial_population: FloatArray
    callback: Optional[Callable[[IterationLog], Optional[bool]]]
    def __init__(self) -> None: ...

class NloptOptions:
    seed: int
    max_evaluations: int
    time_limit: float
    xtol_rel: float
    ftol_rel: float
    population: int
    log_interval: int
    initial_point: FloatArray
    callback: Optional[Callable[[IterationLog], Optional[bool]]]
    def __init__(self) -> None: ...

class SolverSettings:
    foa: FireflyOptions
    nlopt: NloptOptions
    def __init__(self) -> None: ...

class SolverEntry:
    @property
    def name(self) -> str: ...
    @property
    def planners(self) -> list[str]: ...
    @property
    def description(self) -> str: ...

def solver_registry() -> list[SolverEntry]: ...
def solver_names(planner: str = "") -> list[str]: ...
def nlopt_algorithms() -> list[str]: ...
def test_function_names() -> list[str]: ...
def _minimize(objective: object, bounds: ArrayLike, solver: str, settings: SolverSettings) -> OptimizeResult: ...

class MapBounds:
    x_min: float
    x_max: float
    y_min: float
    y_max: float
    z_min: float
    z_max: float
    def __init__(self) -> None: ...

class LocalPathProblemOptions:
    control_points: int
    degree: int
    samples: int
    along_margin: float
    cross_margin: float
    depth_margin: float
    map: MapBounds
    cost: PathCostOptions
    def __init__(self) -> None: ...

class LocalPathProblem:
    dimension: int
    bounds: FloatArray
    leg_length: float
    def __init__(
        self, start: ArrayLike, goal: ArrayLike, field: CurrentField, vehicle: Vehicle,
        options: LocalPathProblemOptions = ...,
    ) -> None: ...
    def evaluate(self, x: ArrayLike) -> PathCost: ...
    def control_points(self, x: ArrayLike) -> FloatArray: ...
    def path(self, x: ArrayLike, m: int = 201) -> FloatArray: ...
    def straight(self) -> FloatArray: ...
    def fit(self, polyline: ArrayLike) -> FloatArray: ...

class LocalPathOptions:
    solver: str
    settings: SolverSettings
    problem: LocalPathProblemOptions
    reference_seed: bool
    reference: ReferencePlannerOptions
    polish: str
    polish_evaluations: int
    spread_candidates: int
    initial_path: FloatArray
    output_samples: int
    def __init__(self) -> None: ...

class LocalPathLog:
    iteration: npt.NDArray[np.int32]
    evaluations: npt.NDArray[np.int64]
    best: FloatArray
    mean: FloatArray
    q25: FloatArray
    median: FloatArray
    q75: FloatArray
    worst: FloatArray
    travel_time: FloatArray
    violations: dict[str, FloatArray]
    def __len__(self) -> int: ...

class LocalPath:
    status: str
    message: str
    points: FloatArray
    control_points: FloatArray
    x: FloatArray
    travel_time: float
    cost: float
    length: float
    violations: dict[str, float]
    violation: float
    feasible: bool
    states: PathStates
    straight_time: float
    reference_time: float
    solver: str
    solver_status: str
    evaluations: int
    seed: int
    wall_time: float
    log: LocalPathLog

def _plan_local_path(
    start: ArrayLike, goal: ArrayLike, field: CurrentField, vehicle: Vehicle, options: LocalPathOptions
) -> LocalPath: ...

class LinearShearField(CurrentField):
    rate: float
    def __init__(self, rate: float) -> None: ...

class BrysonHoField(CurrentField):
    def __init__(self) -> None: ...

class ZermeloCase:
    name: str
    start: FloatArray
    goal: FloatArray
    field: CurrentField
    speed: float
    optimum: float
    trap: float

def zermelo_cases() -> list[ZermeloCase]: ...

class RouteRequest:
    start: int
    target: int
    budget: float
    edge_times: FloatArray
    removed_edges: list[int]
    collected: list[int]
    def __init__(self) -> None: ...

class RoutePlannerOptions:
    solver: str
    objective: str
    settings: SolverSettings
    memetic_iterations: int
    local_search_rounds: int
    kicks: int
    restarts: int
    threads: int
    def __init__(self) -> None: ...

class RouteProgress:
    seconds: float
    score: float
    time: float

class Route:
    status: str
    message: str
    nodes: list[int]
    expected_leg_times: FloatArray
    time: float
    score: float
    budget: float
    cost: float
    shortest_time: float
    solver: str
    solver_status: str
    evaluations: int
    seed: int
    wall_time: float
    log: IterationLog
    progress: list[RouteProgress]

def _plan_route(graph: OperatingGraph, request: RouteRequest, options: RoutePlannerOptions) -> Route: ...

class FleetRequest:
    vehicles: list[RouteRequest]
    collected: list[int]
    def __init__(self) -> None: ...

class FleetPlannerOptions:
    objective: str
    kicks: int
    restarts: int
    patience: int
    time_limit: float
    seed: int
    def __init__(self) -> None: ...

class FleetPlan:
    routes: list[Route]
    score: float
    owner: list[int]
    seed: int
    wall_time: float
    progress: list[RouteProgress]

def _plan_fleet(graph: OperatingGraph, request: FleetRequest, options: FleetPlannerOptions) -> FleetPlan: ...
def _check_fleet(graph: OperatingGraph, routes: Sequence[Sequence[int]], request: FleetRequest) -> str: ...
def expected_edge_times(
    graph: OperatingGraph, vehicle: Vehicle, *, cost_model: str = "physical", field: Optional[CurrentField] = None,
    delays: Optional[ArrayLike] = None,
) -> FloatArray: ...
class DroppedEdge:
    edge: int
    from_node: int
    to_node: int
    reason: str

def dropped_edges(
    graph: OperatingGraph, edge_times: ArrayLike, vehicle: Vehicle, *, field: Optional[CurrentField] = None,
) -> list[DroppedEdge]: ...
def check_route(graph: OperatingGraph, nodes: Sequence[int], request: RouteRequest) -> str: ...
def route_time_fit_cost(route_time: float, battery_time: float) -> float: ...

class FleetVehicle:
    vehicle: Vehicle
    battery_time: float
    start: int
    target: int
    options: MissionOptions
    def __init__(self) -> None: ...

class VehicleLoss:
    vehicle: int
    time: float
    def __init__(self, vehicle: int, time: float) -> None: ...

class FleetMissionOptions:
    planner: FleetPlannerOptions
    reallocate: bool
    losses: list[VehicleLoss]
    def __init__(self) -> None: ...

class ReallocationRecord:
    vehicle: int
    at_node: int
    time: float
    reason: str
    taken: list[int]

class FleetReport:
    vehicles: list[MissionReport]
    first_plan: FleetPlan
    reallocations: list[ReallocationRecord]
    lost: list[bool]
    collector: list[int]
    score: float

class FleetSupervisor:
    size: int
    def __init__(self, graph: OperatingGraph, field: CurrentField, vehicles: Sequence[FleetVehicle],
                 options: FleetMissionOptions = ..., forecast_members: Sequence[CurrentField] = ...) -> None: ...
    def done(self, vehicle: Optional[int] = None) -> bool: ...
    def next_vehicle(self) -> int: ...
    def plan_next_leg(self, vehicle: int) -> LocalPath: ...
    def report_leg(self, vehicle: int, measured_time: float) -> None: ...
    def lose(self, vehicle: int, reason: str = "lost") -> None: ...
    def current_node(self, vehicle: int) -> int: ...
    def clock(self, vehicle: int) -> float: ...
    def report(self) -> FleetReport: ...
    def run(self, truth: CurrentField) -> FleetReport: ...

class MissionOptions:
    route: RoutePlannerOptions
    path: LocalPathOptions
    edge_cost_model: str
    policy: str
    reserve: float
    early_gain: float
    forecast_margin: float
    learn_forecast_error: bool
    bias_prior_sd: float
    leg_error_sd: float
    unresolved_sd: float
    unresolved_seconds: float
    robust_sigmas: float
    robust_slack: float
    charge_compute_time: bool
    reroute_tolerance: float
    def __init__(self) -> None: ...

class LegRecord:
    from_node: int
    to_node: int
    expected_time: float
    actual_time: float
    planned_time: float
    start_time: float
    compute_time: float
    path_status: str
    path: FloatArray

class RerouteRecord:
    at_node: int
    reason: str
    old_route: list[int]
    new_route: list[int]
    remaining_time: float
    compute_time: float

class MissionReport:
    status: str
    message: str
    policy: str
    legs: list[LegRecord]
    reroutes: list[RerouteRecord]
    visited: list[int]
    first_route: list[int]
    battery_time: float
    route_time: float
    remaining_time: float
    route_compute_time: float
    path_compute_time: float
    compute_time: float
    mission_cost: float
    score: float
    warnings: list[str]
    dropped_edges: list[DroppedEdge]

class MissionSupervisor:
    current_node: int
    planned_route: list[int]
    n_forecast_members: int
    def __init__(
        self, graph: OperatingGraph, field: CurrentField, vehicle: Vehicle, battery_time: float, start: int,
        target: int, options: MissionOptions = ..., forecast_members: Sequence[CurrentField] = ...,
    ) -> None: ...
    def done(self) -> bool: ...
    def plan_next_leg(self) -> LocalPath: ...
    def report_leg(self, measured_time: float) -> None: ...
    def report(self) -> MissionReport: ...
    def run(self, truth: CurrentField) -> MissionReport: ...
