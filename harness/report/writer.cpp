#include "harness/report/writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "core/atomic_file.h"
#include "core/sha256.h"
#include "harness/common/html.h"
#include "harness/compare/compare.h"
#include "harness/report/data_uri.h"

namespace cc {
namespace {

int rank(const ReportEntry& e) {
    if (e.failed()) return 0;
    return e.status == "warn" ? 1 : (e.status == "not-supported" ? 2 : 3);
}

std::string message_cause(const ReportEntry& e) {
    // A statistical row's attribution (the term and light whose variant carries the z-test's
    // failure) comes before the z-test itself.
    return e.attribution.empty() ? e.message : e.attribution + "; " + e.message;
}

std::string failure_text(const ReportEntry& e) {
    if (!e.message.empty()) return message_cause(e);
    const auto& m = e.metrics;
    std::string s =
        "max error " + format_number("%.4g", m.max_error) + " at (" + std::to_string(m.max_x) +
        ", " + std::to_string(m.max_y) + "); " + std::to_string(m.n_fail) + " pixels (" +
        format_number("%.3g", 100 * m.fail_fraction()) + "%) over " +
        format_number("%.4g", e.thresholds.fail) + "; mean " + format_number("%.3g", m.mean_error) +
        ", RMS " + format_number("%.3g", m.rms_error) + "; " + std::to_string(e.edge_pixels) +
        " edge and " + std::to_string(e.shading_pixels) + " shading pixels";
    if (!e.attribution.empty()) s += "; " + e.attribution;
    if (e.outliers.isolated > 0) s += "; " + outliers_text(e);
    return s;
}

std::string pixels_text(const ReportEntry& e) {
    return std::to_string(e.edge_pixels) + " edge, " + std::to_string(e.shading_pixels) +
           " shading pixels";
}

}  // namespace

namespace {

// "over 2 steps" of the reference's encoding, or over the threshold where it has no step.
std::string over_fail_text(const ReportEntry& e) {
    if (e.encoding_step > 0) {
        return "over " + format_number("%.3g", e.thresholds.fail / e.encoding_step) + " steps";
    }
    return "over " + format_number("%.3g", e.thresholds.fail);
}

// A difference, and in steps of the encoding where it has one: how near the threshold it is.
std::string difference_text(const ReportEntry& e, double d) {
    std::string s = format_number("%.3g", d);
    if (e.encoding_step > 0 && std::isfinite(d)) {
        const double steps = d / e.encoding_step;
        s += " (" + format_number(steps < 1000 ? "%.3g" : "%.0f", steps) + " steps)";
    }
    if (d > e.thresholds.hard_fail) {
        s += ", over the hard bound " + format_number("%.3g", e.thresholds.hard_fail);
    }
    return s;
}

// `over` pixels over the fail threshold, the largest difference among the pixels meant; with
// `allowed`, the share the scene allows beside it.
std::string spread_text(const ReportEntry& e, long long over, double largest, bool allowed) {
    const auto& m = e.metrics;
    const std::string share =
        over == 0
            ? "no pixel"
            : format_number("%.3g", m.n_pixels ? 100.0 * double(over) / double(m.n_pixels) : 0) +
                  " % of pixels";
    return share + " " + over_fail_text(e) +
           (allowed ? " (" + format_number("%.3g", e.thresholds.fail_percent) + " % allowed)"
                    : "") +
           ", max " + difference_text(e, largest);
}

}  // namespace

std::string outliers_text(const ReportEntry& e) {
    const Outliers& o = e.outliers;
    if (o.isolated == 0) return "";
    std::string s = std::to_string(o.isolated) +
                    (o.isolated == 1 ? " isolated pixel at " : " isolated pixels at ");
    for (std::size_t i = 0; i < o.at.size(); ++i) {
        s += (i ? ", (" : "(") + std::to_string(o.at[i].first) + ", " +
             std::to_string(o.at[i].second) + ")";
    }
    if (o.isolated > static_cast<long long>(o.at.size())) s += ", …";
    s += (o.isolated == 1 ? ", off by " : ", off by up to ") +
         difference_text(e, o.isolated_max_error);
    return s + "; elsewhere " + spread_text(e, o.systematic, o.elsewhere_max_error, false);
}

std::string row_cause(const ReportEntry& e) {
    if (!e.message.empty()) return message_cause(e);
    const auto& m = e.metrics;
    std::string explained;
    if (e.explained_pixels > 0) {
        explained = "explained by " + e.explained_by + ": " + std::to_string(e.explained_pixels) +
                    (e.explained_pixels == 1 ? " pixel" : " pixels") + " over the fail threshold " +
                    "(largest difference " + format_number("%.3g", e.explained_max_error) + ")";
    }
    if (!e.failed() && m.n_fail > 0) {
        return (explained.empty() ? "" : explained + "; ") +
               "within the allowance: " + std::to_string(m.n_fail) +
               (m.n_fail == 1 ? " pixel (" : " pixels (") +
               format_number("%.3g", 100 * m.fail_fraction()) +
               " %) over the fail threshold, within the " +
               format_number("%.3g", e.thresholds.fail_percent) + " % and hard bound " +
               format_number("%.3g", e.thresholds.hard_fail) + " the scene states";
    }
    if (e.status == "pass" && !explained.empty()) return explained;
    if (e.status == "pass") return "within tolerance";
    // Isolated pixels first, apart: alone, they are the whole cause, and neither an edge shift
    // nor a term of the model (attribution sums the whole image's difference).
    const std::string isolated = outliers_text(e);
    if (!isolated.empty() && e.outliers.systematic == 0) return isolated;
    std::string cause;
    // A sub-pixel shift is attributed to whichever terms the shifted pixels carry: the edge
    // split names it first when most differing pixels are edges.
    if (e.edge_pixels > e.shading_pixels) {
        cause = "edge shift (" + pixels_text(e) + ")" +
                (e.attribution.empty() ? "" : "; " + e.attribution);
    } else if (!e.attribution.empty()) {
        cause = e.attribution;
    } else {
        cause = "shading (" + pixels_text(e) + "); term and light not attributed";
    }
    if (!isolated.empty()) return isolated + "; " + cause;
    // How far from passing: the share over the threshold beside the share allowed.
    return cause + "; " + spread_text(e, m.n_fail, m.max_error, true);
}

namespace {

// The inferno colour scale of the heat maps, as a 256×1 image.
std::string colour_scale_uri() {
    Image ramp(256, 1), zero(256, 1);
    for (int x = 0; x < 256; ++x) {
        const double v = x / 255.0;
        ramp.set(x, 0, {v, v, v});
    }
    return display_png_data_uri(difference_map(ramp, zero, 1.0));
}

// What the top of a heat map's colour scale is (report_runner.cpp sets it): a label beside its
// value and a sentence.
std::pair<std::string, std::string> scale_top(const ReportEntry& e) {
    if (e.diff_full_scale == e.metrics.max_error) return {"max", "the row's largest difference"};
    if (e.diff_full_scale == e.thresholds.fail) {
        return {"fail", "the fail threshold, above every difference"};
    }
    return {"", "its full scale"};
}

// The row's text, the cause first: what a reader came for, before the images.
void info_cell(std::ostringstream& h, const ReportEntry& e) {
    h << "<td class=\"info\"><div class=\"head\"><b class=\"name\">" << html_escape(e.scene)
      << "</b> <span class=\"status\">" << html_escape(e.status) << "</span> <span "
      << "class=\"small\">" << html_escape(e.renderer) << " " << html_escape(e.renderer_version)
      << "</span></div>\n<div class=\"cause\">" << html_escape(row_cause(e)) << "</div>\n";
    const auto& m = e.metrics;
    const auto& t = e.thresholds;
    if (e.status == "not-supported") {
        // Declined: no figure to show, and none made up.
        h << "<div class=\"metrics\"><span>max</span><span>—</span><span></span><span>over "
             "fail</span><span>—</span><span></span></div>\n";
    } else if (e.message.empty()) {
        // A grid of divs, not a table: the page's script and tests take #results' rows as
        // every tr under it.
        h << "<div class=\"metrics\"><span>max</span><span>" << format_number("%.3g", m.max_error)
          << "</span><span>fail " << format_number("%.3g", t.fail) << " ("
          << format_number("%.3g", e.encoding_step > 0 ? t.fail / e.encoding_step : 0)
          << " steps) · hard " << format_number("%.3g", t.hard_fail)
          << "</span><span>over fail</span><span>" << format_number("%.3g", 100 * m.fail_fraction())
          << " %</span><span>" << format_number("%.3g", t.fail_percent) << " % allowed</span>";
        if (e.explained_pixels > 0) {
            h << "<span>explained</span><span>" << e.explained_pixels << " px</span><span>by "
              << html_escape(e.explained_by) << ", up to "
              << format_number("%.3g", e.explained_max_error) << "</span>";
        }
        h << "</div>\n";
    }
    h << "<details" << (e.status == "pass" ? "" : " open") << "><summary>details</summary>";
    if (e.message.empty()) {
        h << "max at (" << m.max_x << ", " << m.max_y << "); mean "
          << format_number("%.3g", m.mean_error) << ", RMS " << format_number("%.3g", m.rms_error)
          << ", PSNR " << format_number("%.1f", m.psnr) << " dB; "
          << format_number("%.3g", 100 * m.warn_fraction()) << " % over warn; " << e.edge_pixels
          << " edge, " << e.shading_pixels << " shading pixels";
        if (e.attribution_detail.contains("by_term")) {
            h << "<ul class=\"attr\">";
            for (const char* kind : {"by_term", "by_light"}) {
                for (const auto& sh : e.attribution_detail[kind]) {
                    h << "<li>" << html_escape(sh["part"].get<std::string>()) << ": "
                      << format_number("%.0f", 100 * sh["share"].get<double>()) << "%</li>";
                }
            }
            h << "</ul>";
        }
    }
    h << "<div class=\"small\">" << html_escape(e.tolerance_reason) << "</div><div "
      << "class=\"desc\">" << html_escape(e.description) << "</div><div class=\"small\">"
      << html_escape(e.under_test) << " " << format_number("%.1f", 1000 * e.engine_seconds)
      << " ms</div></details></td>\n";
}

// The images, scaled to share the row's width (zoom: 4x, wrapping).
void images_cell(std::ostringstream& h, const ReportEntry& e, const std::string& scale) {
    h << "<td class=\"images\"><div class=\"imgs\" style=\"--w:" << e.image_width << "\">";
    auto figure = [&](const std::string& src, const std::string& other, const std::string& alt,
                      const std::string& caption, const std::string& below) {
        if (src.empty()) return;
        h << "<figure><img class=\"im" << (other.empty() ? "" : " swap") << "\" alt=\""
          << html_escape(alt + " " + e.scene) << "\" src=\"" << src << "\"";
        if (!other.empty()) h << " data-other=\"" << other << "\"";
        h << ">" << below << "<figcaption>" << caption << "</figcaption></figure>";
    };
    figure(e.images.engine, e.images.reference, e.under_test, e.under_test, "");
    figure(e.images.reference, e.images.engine, "reference", "reference", "");
    const auto [top, top_sentence] = scale_top(e);
    figure(e.images.diff, "", "difference",
           "|" + html_escape(e.under_test) +
               " - reference|, mean over channels; linear from 0 to " + html_escape(top_sentence),
           "<div class=\"scale\"><span>0</span><img alt=\"colour scale\" src=\"" + scale +
               "\"><span class=\"scale-max\">" + format_number("%.3g", e.diff_full_scale) +
               "</span>" + (top.empty() ? "" : "<span>= " + top + "</span>") + "</div>");
    figure(e.images.edges, "", "edges", "edges (yellow) / shading (red)", "");
    h << "</div></td>\n";
}

constexpr const char* kStyle = R"(
body{font-family:system-ui,sans-serif;margin:1.2em;color:#222;background:#fafafa}
h1{margin:.2em 0}
.s-explained{background:#e8eef8}
.summary span{display:inline-block;padding:.2em .6em;margin-right:.4em;border-radius:.3em;font-weight:600}
.s-fail{background:#f8d7da;color:#721c24}.s-warn{background:#fff3cd;color:#856404}.s-pass{background:#d4edda;color:#155724}
.s-unsupported{background:#e2e3e5;color:#383d41}
.banner{background:#f8d7da;border:1px solid #f5c6cb;padding:.6em;margin:.8em 0;border-radius:.3em}
.banner code{display:block;margin-top:.3em;white-space:pre-wrap;word-break:break-all}
.controls{margin:.8em 0;display:flex;flex-wrap:wrap;align-items:center;gap:.4em 1em}
table{border-collapse:collapse;width:100%}
th,td{border-bottom:1px solid #ddd;padding:.4em;vertical-align:top;text-align:left;font-size:.9em}
#results{table-layout:fixed}#results col.info{width:25em}
tr.fail,tr.missing,tr.error{background:#fdecee}tr.warn{background:#fff9e6}
td.info{overflow-wrap:anywhere}.name{font-size:1.1em}
.status{font-weight:700;text-transform:uppercase;padding:0 .3em;border-radius:.2em;color:#fff;background:#2e7d32}
tr.fail .status,tr.missing .status,tr.error .status{background:#b71c1c}tr.warn .status{background:#8d6e00}
tr.not-supported .status{background:#6c757d}
.cause{margin:.3em 0;font-weight:600}
.metrics{display:grid;grid-template-columns:auto auto 1fr;gap:0 .7em}
.metrics span:not(:nth-child(3n)){white-space:nowrap;overflow-wrap:normal}
details summary{cursor:pointer;color:#555}
.imgs{display:flex;gap:.6em;align-items:flex-start}
.imgs figure{margin:0;min-width:0;flex:0 1 calc(var(--w)*2px)}
tr.pass .imgs figure{flex-basis:calc(var(--w)*1px)}tr.pass figcaption{display:none}
body.zoom .imgs{flex-wrap:wrap}body.zoom .imgs figure{flex-basis:calc(var(--w)*4px)}
img.im{width:100%;image-rendering:pixelated;display:block;background:#000}
img.swap{cursor:crosshair}
figcaption{color:#555;font-size:.8em}
.desc{color:#555}.small{color:#666;font-size:.85em}
.scale{display:flex;align-items:center;gap:.3em;font-size:.8em}.scale img{flex:1;min-width:0;height:.8em}
ul.attr{margin:.2em 0;padding-left:1.1em}
.charts{display:flex;flex-wrap:wrap;gap:1em}.charts figure{margin:0}
img.chart{width:640px;max-width:100%;image-rendering:auto;background:#fff}
.chart-and-points{display:flex;flex-wrap:wrap;gap:.5em;align-items:flex-start}.chart-and-points img{flex:none}tr.cheapest td{background:#eef6ee}
)";

constexpr const char* kScript = R"(
const rows=[...document.querySelectorAll('#results tbody tr')];
function swap(img){const s=img.src;img.src=img.dataset.other;img.dataset.other=s;img.classList.toggle('swapped');}
document.querySelectorAll('img.swap').forEach(i=>{i.addEventListener('mouseenter',()=>swap(i));i.addEventListener('mouseleave',()=>swap(i));});
let held=false;
document.addEventListener('keydown',e=>{if(e.key==='s'&&!held&&document.activeElement.id!=='filter'){held=true;document.querySelectorAll('img.swap').forEach(swap);}});
document.addEventListener('keyup',e=>{if(e.key==='s'&&held){held=false;document.querySelectorAll('img.swap').forEach(swap);}});
function applyFilter(){const t=document.getElementById('filter').value.toLowerCase();const st=document.getElementById('status').value;
 let shown=0;rows.forEach(r=>{const ok=r.dataset.name.toLowerCase().includes(t)&&(st==='all'||r.dataset.group===st);r.style.display=ok?'':'none';if(ok)shown++;});
 document.getElementById('shown').textContent=shown+' of '+rows.length+' shown';}
document.getElementById('filter').addEventListener('input',applyFilter);
document.getElementById('status').addEventListener('change',applyFilter);
document.getElementById('zoom').addEventListener('change',e=>document.body.classList.toggle('zoom',e.target.checked));
applyFilter();
)";

// What the page's images are of: "engine", "renderer under test", or both in a merged report.
std::string under_test_label(const std::vector<ReportEntry>& entries) {
    std::set<std::string> names;
    for (const auto& e : entries) names.insert(e.under_test);
    if (names.size() == 1) return html_escape(*names.begin());
    return names.empty() ? "engine" : "engine or renderer under test";
}

// A word for /bin/sh: single-quoted, each ' closed, escaped and reopened.
std::string shell_quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

// The renderer under test's failures are its differences from the references, not stale
// references (docs/report.md): each with its cause and the command that re-runs it alone.
void under_test_banner(std::ostringstream& h, const std::vector<const ReportEntry*>& failing) {
    h << "<div class=\"banner\" id=\"banner-under-test\"><b>Failing comparisons of the renderer "
         "under test.</b> Each is a difference between its image and a committed reference, "
         "whose cause the row names (the term and the light, from its runs of the variant "
         "scenes, or its isolated pixels). Fix the renderer there, then re-run the scene alone:";
    for (const ReportEntry* e : failing) {
        h << "<div class=\"fix\" style=\"margin-top:.4em\"><b>" << html_escape(e->scene)
          << "</b> vs " << html_escape(e->renderer) << ": " << html_escape(row_cause(*e));
        if (!e->under_test_command.empty()) {
            h << "<code>build/bin/crosscheck check " << html_escape(e->scene_file) << " --renderer "
              << html_escape(e->renderer) << " --renderer-command "
              << html_escape(shell_quote(e->under_test_command)) << "</code>";
        }
        h << "</div>";
    }
    h << "</div>\n";
}

}  // namespace

ReportSummary summarize(const std::vector<ReportEntry>& entries) {
    ReportSummary s;
    for (const auto& e : entries) {
        if (e.failed()) {
            ++s.fail;
        } else if (e.status == "warn") {
            ++s.warn;
        } else if (e.status == "not-supported") {
            ++s.not_supported;
        } else {
            ++s.pass;
        }
    }
    return s;
}

void sort_for_report(std::vector<ReportEntry>& entries) {
    std::stable_sort(entries.begin(), entries.end(),
                     [](const ReportEntry& a, const ReportEntry& b) {
                         if (rank(a) != rank(b)) return rank(a) < rank(b);
                         if (a.scene != b.scene) return a.scene < b.scene;
                         return a.renderer < b.renderer;
                     });
}

void write_results_json(const std::vector<ReportEntry>& entries,
                        const std::filesystem::path& file) {
    nlohmann::json j = {{"crosscheck_results", 1}, {"entries", nlohmann::json::array()}};
    for (const auto& e : entries) j["entries"].push_back(to_json(e));
    write_text_file(file, j.dump(1) + "\n");
}

std::vector<ReportEntry> read_results_json(const std::filesystem::path& file) {
    try {
        const auto j = nlohmann::json::parse(read_file_bytes(file));
        std::vector<ReportEntry> entries;
        for (const auto& e : j.at("entries")) entries.push_back(entry_from_json(e));
        return entries;
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(file.string() + ": not a crosscheck results file: " + e.what());
    }
}

void write_junit(const std::vector<ReportEntry>& entries, const std::filesystem::path& file) {
    const ReportSummary s = summarize(entries);
    std::ostringstream x;
    x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"crosscheck\" tests=\""
      << entries.size() << "\" failures=\"" << s.fail << "\">\n  <testsuite name=\"crosscheck\" "
      << "tests=\"" << entries.size() << "\" failures=\"" << s.fail << "\">\n";
    for (const auto& e : entries) {
        x << "    <testcase classname=\"crosscheck." << html_escape(e.renderer) << "\" name=\""
          << html_escape(e.scene) << "\" time=\"" << format_number("%.4f", e.engine_seconds)
          << "\"";
        if (e.failed()) {
            x << ">\n      <failure type=\"" << html_escape(e.status) << "\" message=\""
              << html_escape(failure_text(e)) << "\">" << html_escape(e.tolerance_reason)
              << "</failure>\n    </testcase>\n";
        } else if (e.status == "warn") {
            x << ">\n      <system-out>WARNING: " << html_escape(failure_text(e))
              << "</system-out>\n    </testcase>\n";
        } else if (e.status == "not-supported") {
            x << ">\n      <skipped message=\"" << html_escape(e.message)
              << "\"/>\n    </testcase>\n";
        } else {
            x << "/>\n";
        }
    }
    x << "  </testsuite>\n</testsuites>\n";
    write_text_file(file, x.str());
}

void write_html(const std::vector<ReportEntry>& entries, const std::filesystem::path& file,
                const std::vector<StabilityChart>& stability, const std::string& bench,
                const std::string& local_global) {
    const ReportSummary s = summarize(entries);
    std::ostringstream h;
    h << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>crosscheck "
         "report</title><style>"
      << kStyle << "</style></head>\n<body>\n<h1>crosscheck report</h1>\n<div class=\"summary\">"
      << entries.size() << " comparisons: <span class=\"s-fail\" id=\"n-fail\">" << s.fail
      << " fail</span><span class=\"s-warn\" id=\"n-warn\">" << s.warn
      << " warn</span><span class=\"s-pass\" id=\"n-pass\">" << s.pass
      << " pass</span><span class=\"s-unsupported\" id=\"n-not-supported\">" << s.not_supported
      << " not supported</span>";
    long long explained = 0, explained_rows = 0;
    std::set<std::string> bounds;
    for (const auto& e : entries) {
        explained += e.explained_pixels;
        explained_rows += e.explained_pixels > 0;
        if (e.explained_pixels > 0) bounds.insert(e.explained_by);
    }
    if (explained > 0) {
        h << " <span class=\"s-explained\" id=\"n-explained\">" << explained
          << " pixels explained by "
          << html_escape(bounds.size() == 1 ? *bounds.begin() : "computed bounds") << ", in "
          << explained_rows << (explained_rows == 1 ? " comparison" : " comparisons") << "</span>";
    }
    h << "</div>\n";

    // The engine's failures: the update command names only the failing scenes, per renderer.
    std::map<std::string, std::vector<std::string>> failing;
    std::vector<const ReportEntry*> failing_under_test;
    for (const auto& e : entries) {
        if (!e.failed()) continue;
        if (e.under_test == "engine") {
            failing[e.renderer].push_back(e.scene_file);
        } else {
            failing_under_test.push_back(&e);
        }
    }
    if (!failing.empty()) {
        h << "<div class=\"banner\" id=\"banner\"><b>Failing comparisons.</b> If the engine is "
             "right and the references are stale, regenerate only the failing ones:";
        for (const auto& [renderer, scenes] : failing) {
            h << "<code>build/bin/crosscheck refs --renderer " << html_escape(renderer)
              << " --force";
            for (const auto& f : scenes) h << " " << html_escape(f);
            h << "</code>";
        }
        h << "</div>\n";
    }
    if (!failing_under_test.empty()) under_test_banner(h, failing_under_test);
    const std::string who = under_test_label(entries);
    h << "<div class=\"controls\"><input id=\"filter\" placeholder=\"filter by scene name\">"
         "<select id=\"status\"><option value=\"all\">all</option><option value=\"fail\">"
         "failures</option><option value=\"warn\">warnings</option><option value=\"pass\">"
         "passes</option><option value=\"not-supported\">not "
         "supported</option></select><label><input type=\"checkbox\" id=\"zoom\"> zoom 4x</label>"
         "<span id=\"shown\"></span><span class=\"small\">Hover an image, or hold S, to swap "
      << who << " and reference.</span></div>\n"
      << "<table id=\"results\"><colgroup><col class=\"info\"><col></colgroup><thead><tr><th>"
         "scene, verdict, cause, metrics against the tolerance</th><th>"
      << who << ", reference, |" << who
      << " - reference|, edges (yellow) / shading (red)</th></tr></thead>\n<tbody>\n";
    const std::string scale = colour_scale_uri();
    for (const auto& e : entries) {
        const std::string group = e.failed() ? "fail" : e.status;
        h << "<tr class=\"" << html_escape(e.status) << "\" data-name=\"" << html_escape(e.scene)
          << "\" data-group=\"" << group << "\" data-renderer=\"" << html_escape(e.renderer)
          << "\" data-max-error=\""
          << (e.measured ? format_number("%.17g", e.metrics.max_error) : "—") << "\">\n";
        info_cell(h, e);
        images_cell(h, e, scale);
        h << "</tr>\n";
    }
    h << "</tbody></table>\n";
    if (!stability.empty()) {
        h << "<h2 id=\"stability\">Stability where methods fail</h2>\n<p class=\"small\">Each "
             "regime measured on the engine; a dashed red line marks where the method breaks. "
             "The assertions are in the <code>stability</code> tests.</p>\n<div "
             "style=\"display:flex;flex-wrap:wrap;gap:1em\">";
        for (const StabilityChart& c : stability) {
            h << "<figure style=\"margin:0\">" << c.svg << "<figcaption "
              << "class=\"small\">" << html_escape(c.series.verdict) << "</figcaption></figure>\n";
        }
        h << "</div>\n";
    }
    h << local_global << bench << "<script>" << kScript << "</script>\n</body></html>\n";
    write_text_file(file, h.str());
}

}  // namespace cc
