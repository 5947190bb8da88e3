#pragma once
// The keys of a problem's report(x) that the campaign tables, the figures and `--path-out` read,
// by name; a problem of any kind may report them, and each is optional (docs/plugins.md, "Report
// keys", is the contract for plugin authors). Nothing else of a report is interpreted: the rest is
// stored in the results as the problem wrote it.

namespace columba::campaign::report_keys {

// A path: its vertices in order, each [x, y, z] (numbers), either all at once in "path" or as
// "start", "waypoints" (the interior vertices) and "goal".
inline constexpr const char* path = "path";
inline constexpr const char* start = "start";
inline constexpr const char* waypoints = "waypoints";
inline constexpr const char* goal = "goal";
// A number: the length of the path, tabulated as "mean path length" (the paper's Table 2).
inline constexpr const char* path_length = "path_length";
// A boolean: whether the point meets every constraint, tabulated as the share of feasible runs.
inline constexpr const char* feasible = "feasible";
// Numbers, in degrees: the smoothness of a path (its sharpest horizontal turn, the mean of its
// turns, its steepest climb), tabulated beside the cost with the same rank-sum test against the
// reference (lower is smoother).
inline constexpr const char* max_turn_deg = "max_turn_deg";
inline constexpr const char* mean_turn_deg = "mean_turn_deg";
inline constexpr const char* max_climb_deg = "max_climb_deg";
// An object: what a figure draws under the path ("terrain_grid", "threats", "start", "goal").
// Missions read its "threats" ([{"x", "y", "radius"}, ...]) as no-fly circles.
inline constexpr const char* world = "world";
// For missions (`--mission-out`, `columba export`, `evaluate --mission`):
// An array: the terrain height under each path vertex, start to goal, in the path's z unit.
inline constexpr const char* ground = "ground";
// An object: where the local frame lies on the Earth, {"crs": a PROJ string or WKT,
// "local_to_crs": [t0..t5] with X = t0 + t1·x + t2·y, Y = t3 + t4·x + t5·y (east, north axes),
// "altitude_m": A} — a vertex (x, y, z) in km is at A + 1000·z metres above mean sea level.
// Absent when the problem is not placed on the Earth.
inline constexpr const char* geo = "geo";

// Several paths (a fleet): an array of path reports, each with the keys above and "name" (unique),
// "speed" (km/s) and "arrival_time" (s), in the problem's order; the top level then has no path.
inline constexpr const char* vehicles = "vehicles";
// A number (km): the least distance the vehicles must keep, which the report's "min_separation"
// (the least distance at the problem's sampled common times) is held to.
inline constexpr const char* separation = "separation";

}  // namespace columba::campaign::report_keys
