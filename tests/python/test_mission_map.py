"""The interactive mission map, loaded in a real browser: headless Chromium renders the page, a
screenshot is taken, and the rendered DOM must hold the map and every layer (field, graph, routes,
re-routes, flown legs)."""

import os
import re
import shutil
import subprocess

import numpy as np
import pytest

pytest.importorskip("plotly")

import auvplan as ap  # noqa: E402
from auvplan.cli import main  # noqa: E402
from auvplan.mission_map import mission_map  # noqa: E402

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


def _rerouted_mission():
    # A wrong forecast makes legs late: the first of these seeds that re-routes (seed 4 does today).
    for seed in range(4, 40):
        s = ap.Scenario.paper(seed)
        s.forecast_error = 0.3
        report = ap.run_mission(s, seed=seed, path_iterations=15, path_polish_evaluations=100)
        if report.reroutes:
            return s, report
    raise AssertionError("no seed in 4..39 re-routes at forecast_error 0.3")


@pytest.fixture(scope="module")
def page(tmp_path_factory):
    scenario, report = _rerouted_mission()
    path = tmp_path_factory.mktemp("map") / "mission.html"
    mission_map(scenario.graph(), report, field=scenario.truth_field(), names=scenario.node_names(), path=path)
    return scenario, report, path


def test_the_page_is_self_contained_and_holds_every_layer(page):
    _, report, path = page
    html = path.read_text()
    assert "<script src=\"http" not in html  # plotly.js is embedded: the page opens offline
    for layer in ("current speed", "graph edges", "waypoints", "first route", "flown legs", "re-planned here"):
        assert f'"name":"{layer}"' in html, layer
    assert html.count('"name":"flown legs"') == len(report.legs)
    first = report.legs[0]
    assert f"expected t_ij {first.expected_time:.1f} s, flown {first.actual_time:.1f} s" in html  # hover details
    with pytest.raises(ValueError, match="exists"):
        mission_map(page[0].graph(), report, path=path)


def _browser(*args):
    if CHROMIUM is None:
        if os.environ.get("CI"):
            pytest.fail("headless Chromium is missing (make test installs the Debian package chromium)")
        pytest.skip("no chromium on this machine")
    return subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                           "--window-size=1100,850", "--virtual-time-budget=15000", *args],
                          capture_output=True, text=True, timeout=120, check=False)


def test_chromium_renders_the_map_and_its_layers(page, tmp_path):
    _, report, path = page
    dom = _browser("--dump-dom", path.as_uri()).stdout
    assert 'class="main-svg"' in dom  # plotly drew its figure
    legend = re.findall(r'class="legendtext"[^>]*>([^<]*)<', dom)
    for layer in ("graph edges", "waypoints", "first route", "flown legs", "re-planned here"):
        assert layer in legend, (layer, legend)
    assert sum(1 for name in legend if name.startswith("re-route")) == sum(1 for r in report.reroutes if r.new_route)
    assert len(re.findall(r'class="js-line"', dom)) >= len(report.legs) + 2  # legs, routes, edges drawn as lines
    assert 'class="hm"' in dom or "heatmaplayer" in dom  # the current field underneath
    shot = tmp_path / "shot.png"
    _browser(f"--screenshot={shot}", path.as_uri())
    import matplotlib.image

    pixels = matplotlib.image.imread(shot)[..., :3]
    assert pixels.shape[0] >= 800 and pixels.shape[1] >= 1000
    not_white = np.mean(np.any(pixels < 0.9, axis=-1))
    assert not_white > 0.2, f"the page rendered almost blank ({100 * not_white:.0f} % of pixels drawn)"
    assert pixels.std() > 0.1


def test_the_cli_writes_the_map_with_html_and_reproduce_writes_one(tmp_path, capsys):
    out = tmp_path / "one"
    assert main(["mission", "--seed", "2", "--out", str(out), "--html"]) == 0
    assert (out / "mission.html").stat().st_size > 100_000 and "mission.html" in capsys.readouterr().out
    assert main(["mission", "--html"]) == 2 and "--out" in capsys.readouterr().err  # refused before flying
    assert main(["reproduce", "--missions", "2", "--out", str(tmp_path / "paper"), "--no-progress"]) == 0
    assert (tmp_path / "paper" / "mission_map.html").stat().st_size > 100_000
    assert "- `mission_map.html`:" in (tmp_path / "paper" / "report.md").read_text()


def test_a_geographic_mission_is_drawn_in_longitude_and_latitude(page):
    scenario, report, _ = page
    frame = ap.LocalFrame(44.0, -4.0)
    html = mission_map(scenario.graph(), report, field=scenario.truth_field(), frame=frame)
    assert "longitude (°)" in html.replace("\\u00b0", "°") and "latitude" in html
    lon0, _ = frame.to_lonlat(*scenario.graph().positions[report.visited[0], :2])
    assert f"{float(lon0):.6f}"[:8] in html  # the start, in degrees
    with pytest.raises(ValueError, match="frame"):
        mission_map(scenario.graph(), report, frame=(44.0, -4.0))
