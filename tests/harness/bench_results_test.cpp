// The report's bench section reads bench.json back (harness/bench/results.h): what write_bench
// writes reads back the same, no bench.json is a one-line note, and a malformed one is an error
// naming the file and the JSON pointer. No bench is run.
#include <gtest/gtest.h>

#include <fstream>
#include <tuple>

#include "harness/bench/bench.h"
#include "harness/bench/results.h"
#include "harness/common/gnuplot.h"
#include "harness/report/bench_section.h"
#include "scene/scene_loader.h"
#include "temp_dir.h"

namespace cc {
namespace {

BenchResult sample_result() {
    BenchResult r;
    r.provenance = {"2026-12-13T12:00:00Z", "crosscheck bench --threads 2 --perf", 2, 5, "1.2.3"};
    r.points.push_back({"lambert-point", "engine", "spp 1x1, robust on", "POV-Ray 8x8", 5, 0.01,
                        0.009, 0.012, 1e-3, 4e-3, true, ""});
    r.points.push_back({"lambert-point", "povray", "-A (1 ray)", "POV-Ray 8x8", 5, 0.5, 0.4, 0.6,
                        2e-3, 5e-3, false, ""});
    r.points.push_back({"blender-ggx-ramp", "cycles", "16 samples, box 1 px", "Cycles 8x8", 1, 2.1,
                        2.1, 2.1, 0.033, 0.2, true, "frame 0.09 s"});
    r.skips.push_back({"lambert-point", "cycles", "Blender exporter refuses: infinite plane"});
    r.perf.push_back({"engine vs POV-Ray (1024x1024, same image)", "complete-colored", 0.44, 1.29,
                      2.93, "same image"});
    r.perf.push_back({"scaling: pixels", "256x256", 0.05, 0, 758, "ns per pixel"});
    r.points[0].within_tolerance = true;
    r.points[0].stated = true;
    r.points[2].frame_seconds = 0.09;
    r.choices.push_back(choose_cheapest("lambert-point", r.points, "per pixel",
                                        "per pixel: 2 steps", 4e-5, "its reference's grid"));
    return r;
}

void write(const std::filesystem::path& file, const std::string& text) {
    std::ofstream(file) << text;
}

// The SceneError of reading `text` as DIR/bench.json.
SceneError read_error(const std::string& text) {
    const test::TempDir dir;
    write(dir.path() / "bench.json", text);
    try {
        (void)read_bench_results(dir.path());
    } catch (const SceneError& e) {
        return e;
    }
    ADD_FAILURE() << "no error for " << text;
    return SceneError("", "", "");
}

TEST(BenchResults, WhatWriteBenchWritesReadsBack) {
    const test::TempDir dir;
    const BenchResult written = sample_result();
    write_bench(written, dir.path());
    const auto read = read_bench_results(dir.path());
    ASSERT_TRUE(read.has_value());
    EXPECT_TRUE(read->has_provenance);
    EXPECT_TRUE(read->has_skips);
    const BenchResult& r = read->result;
    EXPECT_EQ(r.provenance.date, written.provenance.date);
    EXPECT_EQ(r.provenance.command, written.provenance.command);
    EXPECT_EQ(r.provenance.threads, 2);
    EXPECT_EQ(r.provenance.runs, 5);
    EXPECT_EQ(r.provenance.crosscheck_version, "1.2.3");
    ASSERT_EQ(r.points.size(), written.points.size());
    // Every field, numbers exactly: JSON's shortest round-trip form loses nothing.
    const auto fields = [](const BenchPoint& p) {
        return std::tie(p.scene, p.method, p.config, p.reference, p.runs, p.median_seconds,
                        p.min_seconds, p.max_seconds, p.rms_error, p.max_error, p.pareto, p.note,
                        p.frame_seconds, p.within_tolerance, p.stated);
    };
    for (std::size_t i = 0; i < r.points.size(); ++i) {
        EXPECT_TRUE(fields(r.points[i]) == fields(written.points[i])) << "point " << i;
    }
    ASSERT_EQ(r.skips.size(), 1u);
    EXPECT_EQ(r.skips[0].reason, written.skips[0].reason);
    ASSERT_EQ(r.perf.size(), 2u);
    EXPECT_EQ(r.perf[0].group, written.perf[0].group);
    EXPECT_EQ(r.perf[0].what, "complete-colored");
    EXPECT_DOUBLE_EQ(r.perf[0].engine_seconds, 0.44);
    EXPECT_DOUBLE_EQ(r.perf[0].other_seconds, 1.29);
    EXPECT_DOUBLE_EQ(r.perf[0].ratio, 2.93);
    EXPECT_EQ(r.perf[1].note, "ns per pixel");
    ASSERT_EQ(r.choices.size(), 1u);
    const BenchChoice& c = r.choices[0];
    const BenchChoice& w = written.choices[0];
    EXPECT_EQ(std::tie(c.scene, c.criterion, c.tolerance, c.tolerance_rms, c.reason, c.found,
                       c.cheapest, c.cheapest_seconds, c.cheapest_rms, c.has_stated, c.stated,
                       c.stated_seconds, c.stated_rms, c.stated_within, c.factor, c.verdict),
              std::tie(w.scene, w.criterion, w.tolerance, w.tolerance_rms, w.reason, w.found,
                       w.cheapest, w.cheapest_seconds, w.cheapest_rms, w.has_stated, w.stated,
                       w.stated_seconds, w.stated_rms, w.stated_within, w.factor, w.verdict));
    EXPECT_EQ(c.verdict, StatedVerdict::kCheapest);
}

TEST(BenchResults, NoBenchJsonIsOneLineSayingHowToMakeIt) {
    const test::TempDir dir;
    const auto read = read_bench_results(dir.path());
    EXPECT_FALSE(read.has_value());
    const std::string html = bench_section_html(read, dir.path());
    EXPECT_NE(html.find("Speed against accuracy"), std::string::npos);
    EXPECT_NE(html.find("does not exist"), std::string::npos) << html;
    EXPECT_NE(html.find(kBenchCommand), std::string::npos) << html;
    EXPECT_EQ(html.find("<p", html.find("<p") + 1), std::string::npos) << "one paragraph: " << html;
}

TEST(BenchResults, MalformedBenchJsonNamesTheFileAndTheJsonPointer) {
    const std::string good_point =
        R"({"scene": "s", "method": "engine", "config": "spp 1x1", "median_s": 0.1, )"
        R"("rms_error": 0.01})";
    {
        const SceneError e = read_error(R"({"points": [)" + good_point +
                                        R"(, {"scene": "s", "method": "engine", "config": "c", )"
                                        R"("median_s": "fast", "rms_error": 0.1}], "perf": []})");
        EXPECT_EQ(e.json_path(), "/points/1/median_s");
        EXPECT_NE(std::string(e.what()).find("bench.json: /points/1/median_s: got \"fast\", "
                                             "expected a number"),
                  std::string::npos)
            << e.what();
    }
    {
        const SceneError e =
            read_error(R"({"points": [], "perf": [{"group": "g", "what": "w", "engine_s": 1, )"
                       R"("other_s": 0}]})");
        EXPECT_EQ(e.json_path(), "/perf/0");
        EXPECT_NE(std::string(e.what()).find("missing required key \"ratio\""), std::string::npos)
            << e.what();
    }
    {
        const SceneError e = read_error(R"({"crosscheck_bench": 7, "points": [], "perf": []})");
        EXPECT_EQ(e.json_path(), "/crosscheck_bench");
        EXPECT_NE(std::string(e.what()).find("expected bench format version 1"), std::string::npos);
    }
    {
        const SceneError e = read_error(R"({"points": {}, "perf": []})");
        EXPECT_EQ(e.json_path(), "/points");
        EXPECT_NE(std::string(e.what()).find("expected an array"), std::string::npos);
    }
    {
        const SceneError e = read_error(R"({"points": [, "perf": []})");
        EXPECT_EQ(e.json_path(), "");
        EXPECT_NE(std::string(e.what()).find("(document root): malformed JSON"), std::string::npos)
            << e.what();
    }
}

TEST(BenchResults, AnOlderBenchJsonWithoutProvenanceOrSkipsIsRead) {
    const test::TempDir dir;
    write(dir.path() / "bench.json",
          R"({"perf": [], "points": [{"scene": "s", "method": "engine", "config": "spp 1x1", )"
          R"("median_s": 0.1, "min_s": 0.1, "max_s": 0.1, "rms_error": 0.01, "max_error": 0.1, )"
          R"("pareto": true}]})");
    const auto read = read_bench_results(dir.path());
    ASSERT_TRUE(read.has_value());
    EXPECT_FALSE(read->has_provenance);
    EXPECT_FALSE(read->has_skips);
    EXPECT_FALSE(read->modified.empty());
    ASSERT_EQ(read->result.points.size(), 1u);
    EXPECT_TRUE(read->result.points[0].pareto);
    const std::string html = bench_section_html(read, dir.path());
    EXPECT_NE(html.find("older"), std::string::npos) << html;
}

TEST(BenchResults, SectionHasProvenancePerfSkipsAndOneInlinedChartPerScene) {
    if (!gnuplot_available()) GTEST_SKIP() << "gnuplot not on PATH";
    const test::TempDir dir;
    write_bench(sample_result(), dir.path());
    const std::string html = bench_section_html(read_bench_results(dir.path()), dir.path());
    EXPECT_NE(html.find("crosscheck bench --threads 2 --perf"), std::string::npos);
    EXPECT_NE(html.find("2026-12-13T12:00:00Z"), std::string::npos);
    EXPECT_NE(html.find("2.93&times; faster"), std::string::npos) << html;
    EXPECT_NE(html.find("Blender exporter refuses: infinite plane"), std::string::npos);
    std::size_t charts = 0;
    for (auto at = html.find("src=\"data:image/svg+xml;base64,"); at != std::string::npos;
         at = html.find("src=\"data:image/svg+xml;base64,", at + 1)) {
        ++charts;
    }
    EXPECT_EQ(charts, 2u) << "one chart per scene";
    EXPECT_NE(html.find("id=\"bench-cheapest\""), std::string::npos) << html;
    EXPECT_NE(html.find("the stated setting is the cheapest"), std::string::npos) << html;
    EXPECT_NE(html.find("class=\"bench-points\" data-scene=\"blender-ggx-ramp\""),
              std::string::npos);
    EXPECT_NE(html.find("0.09 frame, 2.1 process"), std::string::npos) << "Cycles' two times";
}

}  // namespace
}  // namespace cc
