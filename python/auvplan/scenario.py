"""Scenarios: everything a mission needs, built from a few numbers, saved to and loaded from TOML.

``Scenario.paper(seed)`` is the paper's set-up: a 10 000 x 10 000 x 100 m volume, a seeded operating
graph of 40 nodes (each joined to its 4 nearest, then connected), 11 Lamb vortices (radii 500-1500 m,
peak current half the vehicle speed) sampled on a 100 x 100 grid, the paper's vehicle (5.5 kn and its
limits), a battery of 7 200 s, the start the node nearest the south-west corner and the target the one
nearest the north-east corner. ``run_mission(scenario, seed)`` flies it with the mission supervisor.
"""

from __future__ import annotations

import dataclasses
import math
import sys
from pathlib import Path
from typing import Any, Optional, Union

import numpy as np

from . import _core, _options

if sys.version_info >= (3, 11):
    import tomllib
else:  # pragma: no cover - older Pythons
    import tomli as tomllib


def _toml_string(text: str) -> str:
    """A TOML basic string: quotes and backslashes escaped, control characters as \\u escapes."""
    out = []
    for ch in text:
        if ch in '"\\':
            out.append("\\" + ch)
        elif ord(ch) < 0x20 or ord(ch) == 0x7F:
            out.append(f"\\u{ord(ch):04X}")
        else:
            out.append(ch)
    return '"' + "".join(out) + '"'


def _toml_value(value: Any) -> str:
    if isinstance(value, str):
        return _toml_string(value)
    if isinstance(value, bool):
        return "true" if value else "false"
    return repr(value)


_MISSION_DEFAULTS = _core.MissionOptions()
#: The scenario keys that set MissionOptions fields of the same name.
POLICY_SETTINGS = ("reserve", "early_gain", "forecast_margin", "learn_forecast_error", "bias_prior_sd",
                   "leg_error_sd", "unresolved_sd", "unresolved_seconds", "robust_sigmas", "robust_slack",
                   "reroute_tolerance")


@dataclasses.dataclass
class Scenario:
    """A mission set-up; every field is a plain number or string (planners: a table of them) so that it
    round-trips through TOML."""

    n_nodes: int = 40
    extent_x: float = 10000.0
    extent_y: float = 10000.0
    extent_z: float = 100.0
    k_nearest: int = 4
    n_vortices: int = 11
    radius_min: float = 500.0
    radius_max: float = 1500.0
    peak_speed_ratio: float = 0.5
    grid: int = 100
    speed_knots: float = 5.5
    battery_time: float = 7200.0
    seed: int = 0
    #: Forecast error of the planners' field: the truth's vortex centres move by this fraction of
    #: their radius and their radii and circulations change by this fraction (normal, seeded).
    #: 0: the planners see the truth, as in the paper.
    forecast_error: float = 0.0
    #: With a currents file, forecast_error is the forecast's error as a fraction of the data's RMS
    #: speed: a seeded, divergence-free perturbation correlated over forecast_correlation_length
    #: metres, the features first moved by forecast_displacement metres (sd per axis); see
    #: auvplan.currents.perturbed. It needs a regular grid (currents_resolution > 0).
    forecast_correlation_length: float = 10000.0
    forecast_displacement: float = 0.0
    #: The re-routing policy (docs/mission.md): "robust" (default), "reserve", or "paper" (the
    #: paper's rule, which auvplan reproduce flies).
    policy: str = "robust"
    #: Robust policy: the forecast members it reads (forecast_ensemble: with forecast_error > 0 the
    #: forecast perturbed again by the same error model, seeded); 0, or forecast_error 0: none, and
    #: leg_error_sd stands for the forecast's error.
    forecast_members: int = 64
    #: The supervisor's policy settings (MissionOptions; docs/mission.md): reserve policy reserve,
    #: early_gain, forecast_margin, learn_forecast_error; robust policy bias_prior_sd, leg_error_sd,
    #: unresolved_sd, unresolved_seconds, robust_sigmas, robust_slack; paper policy
    #: reroute_tolerance. run_mission's options override them.
    reserve: float = _MISSION_DEFAULTS.reserve
    early_gain: float = _MISSION_DEFAULTS.early_gain
    forecast_margin: float = _MISSION_DEFAULTS.forecast_margin
    learn_forecast_error: bool = _MISSION_DEFAULTS.learn_forecast_error
    bias_prior_sd: float = _MISSION_DEFAULTS.bias_prior_sd
    leg_error_sd: float = _MISSION_DEFAULTS.leg_error_sd
    unresolved_sd: float = _MISSION_DEFAULTS.unresolved_sd
    unresolved_seconds: float = _MISSION_DEFAULTS.unresolved_seconds
    robust_sigmas: float = _MISSION_DEFAULTS.robust_sigmas
    robust_slack: float = _MISSION_DEFAULTS.robust_slack
    reroute_tolerance: float = _MISSION_DEFAULTS.reroute_tolerance
    #: Real data instead of the synthetic set-up (paths relative to the TOML file): waypoints (CSV or
    #: GeoJSON, see auvplan.waypoints) replace the random graph; currents (NetCDF, see
    #: auvplan.currents) replace the vortices as the truth and the forecast. origin "lat, lon" of the
    #: local frame (default the waypoints' centre, else the data's); start and target waypoint names
    #: (default the waypoints nearest the south-west and north-east corners).
    waypoints: str = ""
    currents: str = ""
    origin: str = ""
    start: str = ""
    target: str = ""
    #: How the currents file is read (see auvplan.currents.from_dataset; "" = found or default):
    #: velocity variable names; a grid file beside it (ROMS/CROCO masks, positions, angle, h);
    #: depths "0, 10, 25" for s-levels, or one s_level ("-1" the top); resolution in m (0 keeps the
    #: data's own grid); time_origin (a date, or a number in the data's time unit) is mission time 0;
    #: out_of_domain "error" | "clamp" | "zero"; components "auto" | "east_north" | "grid".
    #: currents_window "auto" reads only the waypoints' box plus currents_margin metres, the
    #: mission's time span and the waypoints' depths; "all" reads the whole file.
    currents_u: str = ""
    currents_v: str = ""
    currents_grid: str = ""
    currents_depths: str = ""
    currents_s_level: str = ""
    currents_resolution: float = 0.0
    currents_time_origin: str = ""
    currents_out_of_domain: str = "error"
    currents_components: str = "auto"
    currents_window: str = "auto"
    currents_margin: float = 20000.0
    #: Obstacles (paths relative to the TOML file): a GeoJSON of no-go polygons (coastlines,
    #: islands, zones with optional min_depth / max_depth properties), a bathymetry grid (NetCDF,
    #: GEBCO elevation or a depth variable) with the minimum altitude above the seabed (m), and the
    #: maximum operating depth (m, 0: no limit). See auvplan.obstacles.
    obstacles: str = ""
    bathymetry: str = ""
    min_altitude: float = 0.0
    max_depth: float = 0.0
    #: The planners' options, named as run_mission takes them (route_objective, route_kicks,
    #: route_time_limit, path_solver, path_iterations, ...; see run_mission): the TOML table
    #: [planners]. run_mission's own options override them.
    planners: dict = dataclasses.field(default_factory=dict)
    #: A fleet: one table per vehicle (TOML [[vehicle]]), each with any of start and target (a node
    #: index, or a waypoint's name; default the scenario's start and target), battery_time (s) and
    #: speed_knots (default the scenario's), policy (default the scenario's) and lost_at (s: the
    #: vehicle is lost then, an event of the simulated mission). Empty: one vehicle, run_mission.
    vehicles: list = dataclasses.field(default_factory=list)
    #: A fleet's offered nodes (a late vehicle's, a lost one's) are re-planned for by the others at
    #: their next arrivals; false: they stay unserved.
    fleet_reallocate: bool = True

    @staticmethod
    def paper(seed: int = 0) -> Scenario:
        """The paper's set-up with this seed: a seeded 40-node operating graph in 10 km x 10 km x 100 m,
        11 seeded Lamb vortices, the paper's vehicle, a 7 200 s battery, the start nearest the
        south-west corner and the target nearest the north-east one."""
        return Scenario(seed=_options.seed_value(seed))

    # -- validation and construction -------------------------------------------------------------
    def validate(self) -> None:
        """Raise ValueError naming the first setting that is out of range (and its value)."""
        for name in ("n_nodes", "k_nearest", "n_vortices", "grid", "seed"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int):
                raise ValueError(f"{name} = {_options.shown(value)}: must be an integer")
        # Bounds keep a typo from exhausting the machine (a graph's rows of fastest times grow
        # with n_nodes², a sampled field with grid²).
        for name, low, high in (("n_nodes", 2, 100_000), ("grid", 2, 2_000), ("n_vortices", 1, 10_000),
                                ("k_nearest", 1, 1_000)):
            value = getattr(self, name)
            if not low <= value <= high:
                raise ValueError(f"{name} = {value}: must be between {low} and {high}")
        for name in ("extent_x", "extent_y", "extent_z", "radius_min", "radius_max", "speed_knots", "battery_time"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not (math.isfinite(value) and value > 0):
                raise ValueError(f"{name} = {_options.shown(value)}: must be positive and finite")
        if self.radius_max < self.radius_min:
            raise ValueError(f"radius_max = {self.radius_max}: must be at least radius_min = {self.radius_min}")
        policy_numbers = tuple(n for n in POLICY_SETTINGS if n != "learn_forecast_error")
        for name in ("peak_speed_ratio", "forecast_error") + policy_numbers:
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not (math.isfinite(value) and value >= 0):
                raise ValueError(f"{name} = {_options.shown(value)}: must be non-negative and finite")
        if self.policy not in ("paper", "reserve", "robust"):
            raise ValueError(f"policy = {self.policy!r}: must be 'paper', 'reserve' or 'robust'")
        if not isinstance(self.learn_forecast_error, bool):
            raise ValueError(f"learn_forecast_error = {_options.shown(self.learn_forecast_error)}: must be true or false")
        if isinstance(self.forecast_members, bool) or not isinstance(self.forecast_members, int) or not (
                self.forecast_members == 0 or 2 <= self.forecast_members <= 1000):
            raise ValueError(f"forecast_members = {_options.shown(self.forecast_members)}: must be 0 (none) or an "
                             "integer from 2 to 1000")
        if not self.leg_error_sd > 0:
            raise ValueError(f"leg_error_sd = {self.leg_error_sd}: must be positive")
        _options.seed_value(self.seed)
        for name in ("waypoints", "currents", "origin", "start", "target", "currents_u", "currents_v",
                     "currents_grid", "currents_depths", "currents_s_level", "currents_time_origin",
                     "currents_out_of_domain", "currents_components", "currents_window"):
            if not isinstance(getattr(self, name), str):
                raise ValueError(f"{name} = {_options.shown(getattr(self, name))}: must be a string")
        for name in ("obstacles", "bathymetry"):
            if not isinstance(getattr(self, name), str):
                raise ValueError(f"{name} = {_options.shown(getattr(self, name))}: must be a string")
        for name in ("currents_resolution", "currents_margin", "min_altitude", "max_depth"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not (math.isfinite(value) and value >= 0):
                raise ValueError(f"{name} = {_options.shown(value)}: must be non-negative and finite")
        for name, known in (("currents_out_of_domain", ("error", "clamp", "zero")),
                            ("currents_components", ("auto", "east_north", "grid")),
                            ("currents_window", ("auto", "all"))):
            if getattr(self, name) not in known:
                raise ValueError(f"{name} = {_options.shown(getattr(self, name))}: must be one of {list(known)}")
        self._reader_options()  # checks depths, s_level and time_origin
        if self.origin:
            self._origin()
        if (self.start or self.target) and not self.waypoints:
            raise ValueError("start / target name waypoints: set waypoints too")
        if not isinstance(self.planners, dict):
            raise ValueError(f"planners = {_options.shown(self.planners)}: must be a table of run_mission options")
        for name, value in self.planners.items():
            if name == "policy" or name in POLICY_SETTINGS:
                raise ValueError(f"planners.{name}: a policy setting; set it in [scenario]")
            if isinstance(value, (list, dict)) or not isinstance(value, (str, bool, int, float)):
                raise ValueError(f"planners.{name} = {_options.shown(value)}: must be a number, a string or true/false")
        mission_options(self, 0, self.planners, "the scenario's [planners]", planners_only=True)  # names, values
        if not isinstance(self.fleet_reallocate, bool):
            raise ValueError(f"fleet_reallocate = {_options.shown(self.fleet_reallocate)}: must be true or false")
        if not isinstance(self.vehicles, list):
            raise ValueError(f"vehicles = {_options.shown(self.vehicles)}: must be a list of [[vehicle]] tables")
        for k, entry in enumerate(self.vehicles):
            _check_vehicle_entry(self, k, entry)
        for name in ("forecast_correlation_length", "forecast_displacement"):
            value = getattr(self, name)
            positive = name == "forecast_correlation_length"
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or (
                    value <= 0 if positive else value < 0):
                raise ValueError(f"{name} = {_options.shown(value)}: must be "
                                 f"{'positive' if positive else 'non-negative'} and finite")

    # -- files -------------------------------------------------------------------------------------
    def _path(self, name: str) -> Path:
        """A file the scenario names, relative to the scenario's folder. A scenario loaded from a
        file may only name files under its own folder (they are shared between people): anything
        else needs Scenario.load(..., allow_outside=True) or the CLI's --allow-outside."""
        value = getattr(self, name)
        p = Path(value)
        base = getattr(self, "_base", None)
        if base is None:
            return p
        full = p if p.is_absolute() else base / p
        if not getattr(self, "_allow_outside", False) and not full.resolve().is_relative_to(base):
            raise ValueError(f"{name} = {value!r}: outside the scenario's folder {str(base)!r}; a scenario file may "
                             "only name files under its own folder (Scenario.load(path, allow_outside=True) or "
                             "--allow-outside lifts this)")
        return full

    def _origin(self) -> Optional[tuple]:
        if not self.origin:
            return None
        try:
            lat, lon = (float(v) for v in self.origin.split(","))
        except ValueError:
            raise ValueError(f"origin = {self.origin!r}: must be \"lat, lon\" in degrees") from None
        from .frame import LocalFrame

        LocalFrame(lat, lon)  # checks the ranges
        return lat, lon

    def _waypoints(self):
        from . import waypoints

        path = self._path("waypoints")
        try:
            if path.suffix.lower() in (".geojson", ".json"):
                return waypoints.from_geojson(path, origin=self._origin(), k_nearest=self.k_nearest)
            return waypoints.from_csv(path, origin=self._origin(), k_nearest=self.k_nearest)
        except ValueError as e:
            raise ValueError(f"scenario.waypoints: {e}") from None

    def frame(self):
        """The local frame of the scenario's geographic data (None for the synthetic set-up or
        data in metres)."""
        self.validate()
        if self.origin:
            from .frame import LocalFrame

            return LocalFrame(*self._origin())
        if self.waypoints:
            return self._waypoints().frame
        return None

    def _reader_options(self) -> dict:
        """from_dataset's keyword arguments from the currents_* settings."""
        o: dict = {"out_of_domain": self.currents_out_of_domain, "components": self.currents_components}
        if self.currents_u:
            o["u"] = self.currents_u
        if self.currents_v:
            o["v"] = self.currents_v
        if self.currents_depths:
            try:
                o["depths"] = [float(d) for d in self.currents_depths.split(",")]
            except ValueError:
                raise ValueError(f"currents_depths = {self.currents_depths!r}: must be depths in m, "
                                 "\"0, 10, 25\"") from None
        if self.currents_s_level:
            try:
                o["s_level"] = int(self.currents_s_level)
            except ValueError:
                raise ValueError(f"currents_s_level = {self.currents_s_level!r}: must be an integer, "
                                 "\"-1\" the top") from None
        if self.currents_resolution:
            o["resolution"] = float(self.currents_resolution)
        if self.currents_time_origin:
            try:
                o["time_origin"] = float(self.currents_time_origin)
            except ValueError:
                o["time_origin"] = self.currents_time_origin  # a date
        return o

    def _data_field(self) -> _core.CurrentField:
        from . import currents

        cached = getattr(self, "_field_cache", None)
        key = dataclasses.astuple(self), getattr(self, "_base", None)
        if cached is not None and cached[0] == key:
            return cached[1]
        frame = self.frame()
        options = self._reader_options()
        if self.currents_grid:
            options["grid"] = self._path("currents_grid")
        if self.currents_window == "auto":
            options.update(self._window(frame))
        try:
            field = currents.from_dataset(self._path("currents"), origin=(frame.lat, frame.lon) if frame else None,
                                          **options)
        except ValueError as e:
            raise ValueError(f"scenario.currents: {e}") from None
        self._field_cache = (key, field)  # the truth and the forecast are the same data
        return field

    def _window(self, frame) -> dict:
        """The part of the data the mission needs: the waypoints' box plus currents_margin, the
        battery time (and one step beyond), the waypoints' depths."""
        window = {"time_range": (0.0, self.battery_time)}
        if not self.waypoints:
            return window
        p = self._waypoints().graph.positions
        lo, hi = p[:, :2].min(axis=0) - self.currents_margin, p[:, :2].max(axis=0) + self.currents_margin
        if frame is not None:
            corners_x = np.array([lo[0], hi[0], hi[0], lo[0], 0.5 * (lo[0] + hi[0]), 0.5 * (lo[0] + hi[0])])
            corners_y = np.array([lo[1], lo[1], hi[1], hi[1], lo[1], hi[1]])
            lon, lat = frame.to_lonlat(corners_x, corners_y)
            window["bbox"] = (float(lon.min()), float(lat.min()), float(lon.max()), float(lat.max()))
        else:
            window["bbox"] = (float(lo[0]), float(lo[1]), float(hi[0]), float(hi[1]))
        window["depth_range"] = (float(p[:, 2].min()), float(p[:, 2].max()))
        return window

    def vehicle(self) -> _core.Vehicle:
        """The vehicle: the paper's kinematic limits at this scenario's speed (speed_knots)."""
        p = _core.Vehicle.paper()
        return _core.Vehicle(speed=self.speed_knots * 1852.0 / 3600.0, surge_max=p.surge_max, sway_max=p.sway_max,
                             pitch_max=p.pitch_max, yaw_rate_max=p.yaw_rate_max, crab_angle_max=p.crab_angle_max)

    def graph(self) -> _core.OperatingGraph:
        """The operating graph: the scenario's waypoints (file or table) joined to their k_nearest,
        or a seeded random graph of n_nodes."""
        self.validate()
        if self.waypoints:
            return self._waypoints().graph
        return _core.OperatingGraph.random(self.n_nodes, (self.extent_x, self.extent_y, self.extent_z), self.seed,
                                           k_nearest=self.k_nearest)

    def _vortices(self) -> _core.LambVortexField:
        return _core.LambVortexField.random(self.n_vortices, [self.extent_x, self.extent_y], self.seed,
                                            radius_range=[self.radius_min, self.radius_max],
                                            peak_speed_ratio=self.peak_speed_ratio,
                                            vehicle_speed=self.vehicle().speed)

    def _sampled(self, field: _core.CurrentField) -> _core.GridCurrentField:
        x = np.linspace(0.0, self.extent_x, self.grid)
        y = np.linspace(0.0, self.extent_y, self.grid)
        gx, gy = np.meshgrid(x, y)
        uv = field.velocity(np.column_stack([gx.ravel(), gy.ravel()]))
        return _core.GridCurrentField(x, y, uv[:, 0].reshape(gx.shape), uv[:, 1].reshape(gx.shape))

    def _obstructed(self, field: _core.CurrentField) -> _core.CurrentField:
        """The field with the scenario's obstacles, if it has any."""
        if not (self.obstacles or self.bathymetry or self.max_depth):
            return field
        from . import obstacles

        frame = self.frame()
        try:
            zones = obstacles.zones_from_geojson(self._path("obstacles"), frame) if self.obstacles else []
        except ValueError as e:
            raise ValueError(f"scenario.obstacles: {e}") from None
        seabed = None
        if self.bathymetry:
            try:
                seabed = obstacles.bathymetry_from_dataset(self._path("bathymetry"), frame)
            except ValueError as e:
                raise ValueError(f"scenario.bathymetry: {e}") from None
        return obstacles.obstruct(field, zones, seabed, self.min_altitude, self.max_depth or math.inf)

    def truth_field(self) -> _core.CurrentField:
        """The current the vehicle meets: the currents file, or the vortices sampled on the grid
        (the paper's sampling); with the obstacles, if any."""
        self.validate()
        if self.currents:
            return self._obstructed(self._data_field())
        return self._obstructed(self._sampled(self._vortices()))

    def forecast_field(self, seed: Optional[int] = None) -> _core.GridCurrentField:
        """The current the planners see: the truth, or with forecast_error > 0 the truth's vortices
        perturbed (seeded by `seed`, default the scenario's); with a currents file, the data with
        the gridded forecast-error model's error (auvplan.currents.perturbed)."""
        self.validate()
        seed = self.seed if seed is None else _options.seed_value(seed)
        if self.currents:
            data = self._data_field()
            return self._obstructed(data if self.forecast_error == 0.0 else self._perturbed_data(data, [seed]))
        truth = self._vortices()
        if self.forecast_error == 0.0:
            return self._obstructed(self._sampled(truth))
        return self._obstructed(self._sampled(self._perturbed(truth, np.random.default_rng(seed))))

    def forecast_ensemble(self, seed: Optional[int] = None, members: Optional[int] = None) -> list:
        """The robust policy's forecast members: the forecast (forecast_field(seed)) perturbed again
        by the same error model, `members` times (default forecast_members), each seeded by (seed,
        its index). What the forecast knows of its own error is its error model, not the truth: the
        members scatter about the forecast as the forecast scatters about the truth (with a
        currents file, the gridded model's error added again). Empty when forecast_error is 0 (the
        forecast is the truth) or members is 0."""
        self.validate()
        n = self.forecast_members if members is None else members
        if isinstance(n, bool) or not isinstance(n, int) or n < 0:
            raise ValueError(f"members = {_options.shown(n)}: must be a non-negative integer")
        if self.forecast_error == 0.0 or n == 0:
            return []
        seed = self.seed if seed is None else _options.seed_value(seed)
        if self.currents:
            forecast = self._perturbed_data(self._data_field(), [seed])
            return [self._obstructed(self._perturbed_data(forecast, [seed, 1, k])) for k in range(n)]
        forecast = self._perturbed(self._vortices(), np.random.default_rng(seed))
        return [self._obstructed(self._sampled(self._perturbed(forecast, np.random.default_rng([seed, 1, k]))))
                for k in range(n)]

    def _perturbed_data(self, field: _core.CurrentField, seeds: list) -> _core.GridCurrentField:
        """The gridded forecast-error model on the data (auvplan.currents.perturbed): an error of
        forecast_error times the data's RMS speed, seeded by `seeds`."""
        from . import currents

        if not isinstance(field, _core.GridCurrentField):
            raise ValueError(f"forecast_error = {self.forecast_error}: the gridded forecast-error model needs the "
                             "currents on a regular grid; set currents_resolution (m)")
        x, y = np.meshgrid(field.x, field.y)
        speeds = []
        for t in (field.t if len(field.t) else [0.0]):
            for z in (field.z if len(field.z) else [0.0]):
                w = field.velocity(np.column_stack([x.ravel(), y.ravel(), np.full(x.size, z)]), float(t))
                speeds.append(np.sum(w ** 2, axis=1)[np.all(np.isfinite(w), axis=1)])
        rms = math.sqrt(float(np.mean(np.concatenate(speeds)))) if speeds else 0.0
        seed = int(np.random.SeedSequence(seeds).generate_state(1)[0])
        return currents.perturbed(field, self.forecast_error * rms, self.forecast_correlation_length,
                                  self.forecast_displacement, seed)

    def _perturbed(self, vortices: _core.LambVortexField, rng: np.random.Generator) -> _core.LambVortexField:
        """The forecast-error model: centres moved by forecast_error of their radius, radii and
        circulations changed by that fraction (normal)."""
        e = self.forecast_error
        radii = vortices.radii * np.exp(e * rng.standard_normal(len(vortices.radii)))
        centers = vortices.centers + e * vortices.radii[:, None] * rng.standard_normal(vortices.centers.shape)
        circulations = vortices.circulations * (1.0 + e * rng.standard_normal(len(vortices.circulations)))
        return _core.LambVortexField(centers, radii, circulations)

    def node_names(self) -> list:
        """One name per node of graph(): the waypoints' names, or the node numbers ("0", "1", ...)
        for a graph without names (the synthetic set-up)."""
        if self.waypoints:
            return [str(n) for n in self._waypoints().names]
        return [str(k) for k in range(self.n_nodes)]

    def endpoints(self, graph: _core.OperatingGraph) -> tuple:
        """Start and target: the named waypoints, or the node nearest the south-west corner of the
        graph's extent and the one nearest the north-east."""
        if self.start or self.target:
            wp = self._waypoints()
            try:
                start = wp.index(self.start) if self.start else None
                target = wp.index(self.target) if self.target else None
            except ValueError as e:
                raise ValueError(f"scenario.start / target: {e}") from None
            if start is not None and target is not None:
                return start, target
            s, t = self._corners(graph)
            return (s if start is None else start), (t if target is None else target)
        return self._corners(graph)

    def _corners(self, graph: _core.OperatingGraph) -> tuple:
        p = graph.positions[:, :2]
        if self.waypoints:  # the corners of the waypoints' own extent
            lo, hi = p.min(axis=0), p.max(axis=0)
            start = int(np.argmin(np.hypot(p[:, 0] - lo[0], p[:, 1] - lo[1])))
            target = int(np.argmin(np.hypot(p[:, 0] - hi[0], p[:, 1] - hi[1])))
            return start, target
        start = int(np.argmin(np.hypot(p[:, 0], p[:, 1])))
        target = int(np.argmin(np.hypot(p[:, 0] - self.extent_x, p[:, 1] - self.extent_y)))
        return start, target

    # -- TOML ------------------------------------------------------------------------------------
    def to_toml(self) -> str:
        """The scenario as TOML text (every setting, under [scenario]); from_toml reads it back."""
        lines = ["# auvplan scenario", "[scenario]"]
        for f in dataclasses.fields(self):
            if f.name not in ("planners", "vehicles"):
                lines.append(f"{f.name} = {_toml_value(getattr(self, f.name))}")
        if self.planners:
            lines += ["", "[planners]"] + [f"{k} = {_toml_value(v)}" for k, v in self.planners.items()]
        for entry in self.vehicles:
            lines += ["", "[[vehicle]]"] + [f"{k} = {_toml_value(v)}" for k, v in entry.items()]
        return "\n".join(lines) + "\n"

    def save(self, path: Union[str, Path]) -> None:
        """Write the scenario as TOML, atomically: a failed write leaves the old file as it was."""
        from ._files import write_atomic

        write_atomic(Path(path), self.to_toml())

    @staticmethod
    def from_toml(text: str) -> Scenario:
        """The scenario in TOML text; an unknown key or a value of the wrong type is a ValueError
        naming it."""
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as e:
            raise ValueError(f"scenario: not valid TOML ({e})") from None
        except RecursionError:  # arrays or tables nested thousands deep: no scenario has them
            raise ValueError("scenario: not a scenario (values nested too deeply)") from None
        table = data.get("scenario")
        if not isinstance(table, dict):
            raise ValueError("scenario: the file needs a [scenario] table")
        for name in data:
            if name not in ("scenario", "planners", "vehicle"):
                raise ValueError(f"scenario: unknown table [{name}]; known: [scenario], [planners], [[vehicle]]")
        planners = data.get("planners", {})
        if not isinstance(planners, dict):
            raise ValueError("planners: must be a table ([planners]) of run_mission options")
        vehicles = data.get("vehicle", [])
        if not isinstance(vehicles, list):
            raise ValueError("vehicle: must be tables of vehicles ([[vehicle]], one per vehicle)")
        known = {f.name: f for f in dataclasses.fields(Scenario) if f.name not in ("planners", "vehicles")}
        for name in table:
            if name not in known:
                raise ValueError(f"scenario.{name}: unknown setting; known: {', '.join(known)}")
        s = Scenario()
        for name, value in table.items():
            default = getattr(s, name)
            if isinstance(default, float) and isinstance(value, int) and not isinstance(value, bool):
                value = _options.coerce(f"scenario.{name}", value, "float")
            if type(value) is not type(default):
                kind = {int: "an integer", float: "a number", str: "a string", bool: "true or false"}[type(default)]
                raise ValueError(f"scenario.{name} = {_options.shown(value)}: must be {kind}")
            setattr(s, name, value)
        s.planners = dict(planners)
        s.vehicles = [dict(v) if isinstance(v, dict) else v for v in vehicles]
        s.validate()
        return s

    @staticmethod
    def load(path: Union[str, Path], allow_outside: bool = False) -> Scenario:
        """The scenario in a TOML file. The files it names are relative to its folder and must lie
        under it unless allow_outside is true."""
        p = Path(path)
        if not p.is_file():
            raise ValueError(f"scenario = {str(path)!r}: no such file")
        try:
            text = p.read_text(encoding="utf-8")
        except UnicodeDecodeError as e:
            raise ValueError(f"scenario = {str(path)!r}: not UTF-8 text (byte {e.start})") from None
        s = Scenario.from_toml(text)
        s._base = p.resolve().parent  # files named in it are relative to it
        s._allow_outside = bool(allow_outside)
        return s


#: What a [[vehicle]] table may hold.
VEHICLE_KEYS = ("start", "target", "battery_time", "speed_knots", "policy", "lost_at")


def _check_vehicle_entry(scenario: Scenario, k: int, entry: Any) -> None:
    name = f"vehicle[{k}]"
    if not isinstance(entry, dict):
        raise ValueError(f"{name} = {_options.shown(entry)}: must be a table ([[vehicle]])")
    for key, value in entry.items():
        if key not in VEHICLE_KEYS:
            raise ValueError(f"{name}.{key}: unknown setting; known: {', '.join(VEHICLE_KEYS)}")
        if key in ("start", "target"):
            if isinstance(value, str):
                if not scenario.waypoints:
                    raise ValueError(f"{name}.{key} = {value!r}: a waypoint name needs waypoints; give a node index")
            elif isinstance(value, bool) or not isinstance(value, int) or value < 0:
                raise ValueError(f"{name}.{key} = {_options.shown(value)}: must be a node index or a waypoint name")
            elif not scenario.waypoints and value >= scenario.n_nodes:
                raise ValueError(f"{name}.{key} = {value}: unknown node (the graph has {scenario.n_nodes})")
        elif key == "policy":
            if value not in ("paper", "reserve", "robust"):
                raise ValueError(f"{name}.policy = {_options.shown(value)}: must be 'paper', 'reserve' or 'robust'")
        else:
            low_ok = (lambda v: v >= 0) if key == "lost_at" else (lambda v: v > 0)
            if isinstance(value, bool) or not isinstance(value, (int, float)) or not (math.isfinite(value) and low_ok(value)):
                kind = "non-negative" if key == "lost_at" else "positive"
                raise ValueError(f"{name}.{key} = {_options.shown(value)}: must be {kind} and finite")


def mission_options(scenario: Scenario, seed: int, options: dict, context: str,
                    planners_only: bool = False) -> _core.MissionOptions:
    """The supervisor's options: the scenario's policy and policy settings, then `options` (named
    as run_mission takes them, or only the planners' when planners_only; an unknown name or a bad
    value is a ValueError naming `context`)."""
    o = _core.MissionOptions()
    o.policy = scenario.policy
    for name in POLICY_SETTINGS:
        setattr(o, name, getattr(scenario, name))
    targets = _options.fields(o, exclude=("route", "path", "edge_cost_model"))
    targets.update(_options.fields(o.route, "route_", exclude=("settings",)))
    targets.update(_options.fields(o.route.settings.foa, "route_", exclude=("seed", "initial_population", "callback")))
    targets.update(_options.fields(o.path.settings.foa, "path_", exclude=("seed", "initial_population", "callback")))
    targets.update(_options.fields(o.path, "path_", exclude=("settings", "problem", "reference",
                                                             "initial_path")))
    if planners_only:
        targets = {k: v for k, v in targets.items() if k != "policy" and k not in POLICY_SETTINGS}
    _options.apply(options, targets, context)
    o.route.settings.foa.seed = o.route.settings.nlopt.seed = seed
    o.path.settings.foa.seed = o.path.settings.nlopt.seed = seed
    return o


def run_mission(scenario: Scenario, seed: int = 0, **options: Any) -> _core.MissionReport:
    """Fly the scenario's mission: plan in the forecast field, fly through the truth.

    seed: the planners' seed (and the forecast error's). options: policy ("paper" | "reserve" |
    "robust"; default the scenario's, robust), reserve, early_gain, forecast_margin,
    learn_forecast_error (reserve), bias_prior_sd, leg_error_sd, unresolved_sd, unresolved_seconds,
    robust_sigmas, robust_slack, forecast_members (robust: the members of forecast_ensemble it
    reads), reroute_tolerance (paper),
    charge_compute_time, and the planners' options prefixed route_ or path_
    (route_objective "score_fill" (default) | "score" | "time_fit", route_solver, route_kicks,
    path_solver, path_iterations, ...). The scenario's [planners] table sets these options too;
    the ones given here override it.
    """
    seed = _options.seed_value(seed)
    scenario.validate()
    scenario, options = with_members_option(scenario, options)
    o = mission_options(scenario, seed, {**scenario.planners, **options}, "run_mission")
    graph = scenario.graph()
    start, target = scenario.endpoints(graph)
    truth = scenario.truth_field()
    forecast = scenario.forecast_field(seed) if scenario.forecast_error > 0 else truth
    members = scenario.forecast_ensemble(seed) if o.policy == "robust" else []
    supervisor = _core.MissionSupervisor(graph, forecast, scenario.vehicle(), scenario.battery_time, start, target, o,
                                         forecast_members=members)
    return supervisor.run(truth)


def with_members_option(scenario: Scenario, options: dict) -> tuple:
    """run_mission's forecast_members option is the scenario's key of that name: a copy of the
    scenario with it set, and the other options."""
    if "forecast_members" not in options:
        return scenario, options
    options = dict(options)
    copy = dataclasses.replace(scenario, forecast_members=options.pop("forecast_members"))
    copy.__dict__.update({k: v for k, v in scenario.__dict__.items() if k.startswith("_")})
    copy.validate()
    return copy, options
