// The HTML of the bench's choices, shared by the bench's index.html and the report's bench
// section: the table of each scene's cheapest setting within its tolerance against its stated
// one, and beside each chart the table that names every numbered point.
#pragma once

#include <string>
#include <vector>

#include "harness/bench/cheapest.h"
#include "harness/bench/point.h"

namespace cc {

// What the marks of every chart mean (harness/bench/chart.h), for the pages' text.
inline constexpr const char* kChartLegend =
    "Each point carries the number of its row in the table beside the chart, which names its "
    "setting. The dashed green line is the scene's tolerance, on the RMS error against the "
    "committed reference its own test compares with (per pixel: the largest RMS error an image "
    "that passes can have; z-test: the stated setting's own error, which a point must not exceed "
    "besides passing the z-test); engine points within the tolerance are filled, the others open; "
    "the purple square is the scene's stated "
    "setting, the black ring the cheapest within the tolerance. A Cycles point stands at its "
    "process time (filled diamond), joined to its frame time (open diamond).";

// The scene's choice in `choices`, or nullptr.
const BenchChoice* choice_for(const std::string& scene, const std::vector<BenchChoice>& choices);

// <table id="bench-cheapest">: one row per scene.
std::string choices_table_html(const std::vector<BenchChoice>& choices);

// <table class="bench-points">: the scene's points in chart order, numbered as the chart labels
// them (bench_chart_points, harness/bench/chart.h), with setting, time, error, whether within the
// tolerance, and which is stated and which the cheapest.
std::string points_table_html(const std::string& scene, const std::vector<BenchPoint>& points,
                              const BenchChoice* choice);

}  // namespace cc
