"""The default blueprint (viewer layout) of a recording: a tab per V_MCG point and per simulated V_MCA point, and
one for the V_MCA sweeps."""

from __future__ import annotations

import re
from collections.abc import Iterable, Mapping

import rerun as rr
import rerun.blueprint as rrb

from .signals import GREY, SHOWN_WIDTH, SIM_TIME, WEIGHT

#: Most V_MCG points that get a tab of their own in the default blueprint; the rest are in the
#: recording and reachable from the viewer's entity tree.
MAX_POINT_TABS = 24

_POINT = re.compile(r"^/points/((?:[^/\\]|\\.)+)/")
_FLIGHT = re.compile(r"^/flights/((?:[^/\\]|\\.)+)/")
_GROUP = re.compile(r"^/flight_groups/((?:[^/\\]|\\.)+)/")


def _sim_window(prefix: str, spans: Mapping[str, tuple[float, float]]) -> dict:
    """Time-series view arguments that show the ``sim_time`` span of the runs under ``prefix`` [s], from the first
    to the last time any of its entities holds; none when it holds none.

    The recording's timeline is the union of every tab's runs (a V_MCA search's minute beside a V_MCL roll
    run of 10 s): each tab shows its own, the scalar axis fitted to the data shown."""
    inside = [span for entity, span in spans.items() if entity.startswith(prefix + "/")]
    if not inside:
        return {}
    # in ns, rounded as the index is (the SDK's seconds= truncates 10 s to 9.999999999 s)
    start = rrb.TimeRangeBoundary.absolute(nanos=round(min(first for first, _ in inside) * 1e9))
    end = rrb.TimeRangeBoundary.absolute(nanos=round(max(last for _, last in inside) * 1e9))
    return {"axis_x": rrb.TimeAxis(view_range=rrb.TimeRange(start=start, end=end)),
            "time_ranges": rrb.VisibleTimeRange(SIM_TIME, start=start, end=end)}


def _point_tab(prefix: str, name: str, paths: set[str], window: dict) -> rrb.Container:
    """3D runway view and search log beside deviation, heading/sideslip, rudder and thrust panels."""
    source = next((f"{prefix}/{name}" for name in ("governing", "closest") if f"{prefix}/{name}/deviation_m" in paths),
                  f"{prefix}/runs")

    def contents(*entities: str) -> list[str]:
        return [f"+ {e}" for e in entities if e in paths]

    # runs/ carries no style: its runs are drawn translucent grey, under the shown run's colors
    grey = [rr.SeriesLines(colors=[(*GREY, 110)], widths=[1.0])]
    wide = [rr.SeriesLines(widths=[SHOWN_WIDTH])]
    legend = rrb.PlotLegend(corner=rrb.Corner2D.RightBottom)
    series = rrb.Vertical(
        rrb.TimeSeriesView(name="lateral deviation [m] (grey: every run of the search)", defaults=grey,
                           plot_legend=rrb.PlotLegend(visible=False), **window,
                           contents=contents(f"{prefix}/runs/deviation_m", f"{source}/deviation_m")),
        rrb.TimeSeriesView(name="heading, track and path sideslip [deg]", plot_legend=legend, defaults=wide, **window,
                           contents=contents(f"{source}/heading_deg")),
        rrb.TimeSeriesView(name="rudder and aileron [deg] (grey: rudder of every run)", defaults=grey,
                           plot_legend=rrb.PlotLegend(visible=False), **window,
                           contents=contents(f"{prefix}/runs/rudder_deg", f"{source}/controls_deg")),
        rrb.TimeSeriesView(name="thrust [kN]", plot_legend=legend, defaults=wide, **window,
                           contents=contents(f"{source}/thrust_kN")),
    )
    left = rrb.Vertical(
        rrb.Spatial3DView(name="runway", origin=f"{prefix}/world",
                          eye_controls=rrb.EyeControls3D(position=[-70.0, 0.0, -30.0], look_target=[60.0, 0.0, 0.0],
                                                         eye_up=[0.0, 0.0, -1.0],
                                                         tracking_entity=f"{prefix}/world/airplane"),
                          line_grid=rrb.LineGrid3D(visible=False)),
        rrb.Tabs(
            rrb.TextDocumentView(name="summary", origin=f"{prefix}/summary"),
            rrb.TextLogView(name="search log", origin=f"{prefix}/search"),
            rrb.TimeSeriesView(name="search (timeline search_step)", origin=f"{prefix}/search"),
        ),
        row_shares=[3, 2],
    )
    return rrb.Horizontal(left, series, column_shares=[1, 1], name=name)


def _air_tab(prefix: str, name: str, paths: set[str], window: dict) -> rrb.Container:
    """A simulated V_MCA: the air view and search log beside heading, bank and sideslip, rates, controls and
    thrust (the point's tab, laid out as a V_MCG point's); a V_MCL point's, without the search it has not."""
    source = next(f"{prefix}/{name}" for name in ("governing", "closest") if f"{prefix}/{name}/attitude_deg" in paths)

    def contents(*entities: str) -> list[str]:
        return [f"+ {e}" for e in entities if e in paths]

    grey = [rr.SeriesLines(colors=[(*GREY, 110)], widths=[1.0])]
    legend = rrb.PlotLegend(corner=rrb.Corner2D.RightBottom)
    views = [
        rrb.TimeSeriesView(name="heading change [deg] with the limits (grey: every run of the search)", defaults=grey,
                           plot_legend=rrb.PlotLegend(visible=False), **window,
                           contents=contents(f"{prefix}/runs/heading_deg", f"{source}/heading_deg")),
        rrb.TimeSeriesView(name="bank, sideslip, pitch attitude [deg]", plot_legend=legend, **window,
                           contents=contents(f"{source}/attitude_deg")),
        rrb.TimeSeriesView(name="roll and yaw rate [deg/s]", plot_legend=legend, **window,
                           contents=contents(f"{source}/rates_degps")),
        rrb.TimeSeriesView(name="rudder and aileron [deg] (grey: rudder of every run)", defaults=grey,
                           plot_legend=rrb.PlotLegend(visible=False), **window,
                           contents=contents(f"{prefix}/runs/rudder_deg", f"{source}/controls_deg")),
        rrb.TimeSeriesView(name="thrust [kN]", plot_legend=legend, **window, contents=contents(f"{source}/thrust_kN")),
    ]
    if f"{source}/pedal_force_N" in paths:
        views.append(rrb.TimeSeriesView(name="rudder pedal force [N]", plot_legend=legend, **window,
                                        contents=contents(f"{source}/pedal_force_N")))
    left = rrb.Vertical(
        rrb.Spatial3DView(name="flight path (air axes: x the heading at the cut, z down)", origin=f"{prefix}/world",
                          eye_controls=rrb.EyeControls3D(position=[-120.0, -60.0, -40.0], look_target=[0.0, 0.0, 0.0],
                                                         eye_up=[0.0, 0.0, -1.0],
                                                         tracking_entity=f"{prefix}/world/airplane"),
                          line_grid=rrb.LineGrid3D(visible=False)),
        rrb.Tabs(
            rrb.TextDocumentView(name="summary", origin=f"{prefix}/summary"),
            *([rrb.TextLogView(name="search log", origin=f"{prefix}/search"),
               rrb.TimeSeriesView(name="search (timeline search_step)", origin=f"{prefix}/search")]
              if f"{prefix}/search" in paths else []),  # a V_MCL point has no search
        ),
        row_shares=[3, 2],
    )
    return rrb.Horizontal(left, rrb.Vertical(*views), column_shares=[1, 1], name=name)


def _is_air(prefix: str, paths: set[str]) -> bool:
    return any(f"{prefix}/{name}/attitude_deg" in paths for name in ("governing", "closest"))


def _flight_tab(prefix: str, name: str, paths: set[str], window: dict) -> rrb.Container:
    """A flown cut: its summary beside deviation, heading, controls and thrust, measured over predicted."""
    legend = rrb.PlotLegend(corner=rrb.Corner2D.RightBottom)

    def view(signal: str, title: str) -> rrb.TimeSeriesView:
        return rrb.TimeSeriesView(name=title, plot_legend=legend, **window,
                                  contents=[f"+ {prefix}/{kind}/{signal}" for kind in ("predicted", "measured")
                                            if f"{prefix}/{kind}/{signal}" in paths])

    series = rrb.Vertical(view("deviation_m", "lateral deviation [m] (black: measured)"),
                          view("heading_deg", "heading, track, path sideslip [deg]"),
                          view("controls_deg", "rudder and aileron [deg]"), view("thrust_kN", "thrust [kN]"))
    return rrb.Horizontal(rrb.TextDocumentView(name="summary", origin=f"{prefix}/summary"), series,
                          column_shares=[1, 2], name=name)


def _group_tab(prefix: str, name: str) -> rrb.Container:
    """A build-up: d_max against V_EF (timeline v_ef_dkt), the cuts over the model's curve."""
    everything = rrb.TimeAxis(view_range=rrb.TimeRange(start=rrb.TimeRangeBoundary.infinite(),
                                                        end=rrb.TimeRangeBoundary.infinite()))
    return rrb.Vertical(
        rrb.TimeSeriesView(name="d_max [m] against V_EF [0.1 kt] (timeline v_ef_dkt)", axis_x=everything,
                           contents=[f"+ {prefix}/model_m", f"+ {prefix}/cuts_m"]),
        rrb.TextDocumentView(name="flight-test V_MCG", origin=f"{prefix}/summary"),
        row_shares=[3, 1], name=name)


def _natural_key(text: str) -> list:
    """Sort key that orders the numbers inside a text by value ("t_pd 2 s" before "t_pd 10 s")."""
    return [(0, float(part), "") if i % 2 else (1, 0.0, part) for i, part in enumerate(re.split(r"(\d+(?:\.\d+)?)", text))]


def default_blueprint(entity_paths: Iterable[str], labels: Mapping[str, str] | None = None,
                      spans: Mapping[str, tuple[float, float]] | None = None) -> rrb.Blueprint:
    """The default layout for a recording holding ``entity_paths``.

    One tab per V_MCG point and per simulated V_MCA point (at most :data:`MAX_POINT_TABS` together, in
    natural order of their labels): for V_MCG the 3D runway view with the summary and search log below it,
    beside the time series of lateral deviation (with the limits and every run of the search), heading and
    sideslip, rudder and aileron, and thrust; for a simulated V_MCA the air view (flight paths, heading
    limits, the airframe's attitude) beside heading change (with the limits and every run), bank and
    sideslip, roll and yaw rate, rudder and aileron, thrust (and the pedal force when known). A last tab
    holds the V_MCA sweeps over weight.

    Parameters
    ----------
    entity_paths : iterable of str
        Entity paths of the recording (e.g. from its schema).
    labels : mapping of str to str, optional
        Tab name of each point, by its entity path (:func:`~flighttest.rerunlog.point_path`); default the point id.
    spans : mapping of str to (float, float), optional
        First and last ``sim_time`` [s] of each entity (:attr:`~flighttest.rerunlog.encoding.Sink.spans`):
        the time series of a point's or a flight's tab show the span of its own runs. Default: the viewer's.
    """
    paths = set(entity_paths)
    labels = dict(labels or {})
    spans = dict(spans or {})
    prefixes = {f"/points/{m.group(1)}" for p in paths if (m := _POINT.match(p)) and "/world" in p}
    named = {prefix: labels.get(prefix) or prefix.removeprefix("/points/").replace("\\", "") for prefix in prefixes}
    order = sorted(prefixes, key=lambda prefix: (_natural_key(named[prefix]), prefix))
    tabs = [(_air_tab if _is_air(prefix, paths) else _point_tab)(prefix, named[prefix], paths,
                                                                  _sim_window(prefix, spans))
            for prefix in order[:MAX_POINT_TABS]]
    groups = sorted({p.rsplit("/", 1)[0] for p in paths if p.startswith("/vmca/") and p.endswith("/speeds_mps")})
    if groups:
        everything = rrb.TimeAxis(view_range=rrb.TimeRange(start=rrb.TimeRangeBoundary.infinite(),
                                                            end=rrb.TimeRangeBoundary.infinite()))
        tabs.append(rrb.Vertical(
            rrb.TimeSeriesView(name="V_MCA, V_S, 1.13 V_SR [m/s CAS] over weight (timeline weight_kg)", axis_x=everything,
                               contents=[f"+ {g}/speeds_mps" for g in groups]),
            rrb.TimeSeriesView(name="rudder, aileron, sideslip [deg] over weight", axis_x=everything,
                               contents=[f"+ {g}/angles_deg" for g in groups]),
            rrb.TextLogView(name="V_MCA points", contents=[f"+ {g}/log" for g in groups]),
            row_shares=[2, 2, 1], name="V_MCA",
        ))
    flights = sorted({f"/flights/{m.group(1)}" for p in paths if (m := _FLIGHT.match(p))},
                     key=lambda prefix: (_natural_key(labels.get(prefix) or prefix), prefix))
    tabs += [_flight_tab(prefix, labels.get(prefix) or prefix, paths, _sim_window(prefix, spans))
             for prefix in flights[:MAX_POINT_TABS]]
    builds = sorted({f"/flight_groups/{m.group(1)}" for p in paths if (m := _GROUP.match(p))})
    tabs += [_group_tab(prefix, labels.get(prefix) or prefix) for prefix in builds]
    timeline = SIM_TIME if prefixes or flights else (WEIGHT if groups else SIM_TIME)
    root = rrb.Tabs(*tabs) if tabs else rrb.TextDocumentView(name="empty run", origin="/summary")
    return rrb.Blueprint(root, rrb.TimePanel(timeline=timeline, state=rrb.PanelState.Collapsed),
                         rrb.BlueprintPanel(state=rrb.PanelState.Collapsed),
                         rrb.SelectionPanel(state=rrb.PanelState.Collapsed))
