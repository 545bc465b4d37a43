#include "harness/report/local_global.h"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "engine/integrator.h"
#include "harness/common/html.h"
#include "harness/common/progress.h"
#include "harness/compare/compare.h"
#include "harness/references/suite.h"
#include "harness/report/data_uri.h"
#include "harness/store/reference_store.h"
#include "scene/scene_loader.h"

namespace cc {

std::string cycles_reference_png(const std::filesystem::path& references,
                                 const std::string& scene) {
    const auto ref = read_reference(reference_paths(references, "blender", scene));
    return ref ? png_data_uri(ref->image) : std::string();
}

LocalGlobal local_global_of(const Scene& scene, const Image& global, std::string global_png,
                            std::string cycles_png) {
    LocalGlobal r;
    r.scene = scene_name(scene.source);
    r.description = scene.meta.description;
    r.bounces = scene.global_illumination->bounces;
    r.width = global.width;
    Scene without = scene;
    without.global_illumination.reset();
    const Image local = render(without);
    double missing = 0, total = 0, top = 0;
    for (std::size_t i = 0; i < global.pixels.size(); ++i) {
        const double d = static_cast<double>(global.pixels[i]) - local.pixels[i];
        missing += d;
        total += global.pixels[i];
        top = std::max(top, d);
    }
    r.missing_share = total > 0 ? missing / total : 0;
    r.local_png = png_data_uri(local);
    r.global_png = std::move(global_png);
    r.cycles_png = std::move(cycles_png);
    r.difference_png = display_png_data_uri(difference_map(global, local, std::max(top, 1e-12)));
    return r;
}

std::vector<LocalGlobal> render_local_global(const std::filesystem::path& dir,
                                             const std::filesystem::path& references,
                                             const LocalGlobalMade& made) {
    std::vector<LocalGlobal> rows;
    std::vector<Scene> scenes;  // to render here
    std::vector<std::size_t> slots;
    if (std::filesystem::is_directory(dir)) {
        for (const auto& file : list_scenes(dir)) {
            if (const auto m = made.find(scene_name(file)); m != made.end()) {
                if (m->second) rows.push_back(*m->second);
                continue;
            }
            Scene s = load_scene(file);
            if (!s.global_illumination) continue;
            slots.push_back(rows.size());
            rows.emplace_back();
            scenes.push_back(std::move(s));
        }
    }
    Progress progress(static_cast<int>(scenes.size()));
    for (std::size_t k = 0; k < scenes.size(); ++k) {
        const Scene& scene = scenes[k];
        progress.step("local and global: " + scene_name(scene.source));
        const Image global = render(scene);
        std::string cycles = references.empty()
                                 ? std::string()
                                 : cycles_reference_png(references, scene_name(scene.source));
        rows[slots[k]] = local_global_of(scene, global, png_data_uri(global), std::move(cycles));
    }
    return rows;
}

std::string local_global_section_html(const std::vector<LocalGlobal>& rows) {
    if (rows.empty()) return {};
    std::ostringstream h;
    h << "<h2 id=\"local-global\">Local and global illumination</h2>\n<p class=\"small\">The "
         "engine's local image (direct light with shadows, the lecture's model) beside its "
         "path-traced global image; the heat map is global − local, from 0 to its largest value; "
         "the share is that difference's part of the global image's energy: the indirect light "
         "and colour bleeding local illumination leaves out. Beside them, the committed Cycles "
         "reference; the global image's z-test against it is the scene's row above.</p>\n";
    h << "<div style=\"display:flex;flex-wrap:wrap;gap:1.5em\">";
    for (const LocalGlobal& r : rows) {
        char share[64];
        std::snprintf(share, sizeof share, "%.1f %%", 100 * r.missing_share);
        h << "<figure style=\"margin:0\" class=\"local-global\" data-scene=\""
          << html_escape(r.scene) << "\"><div class=\"imgs\" style=\"--w:" << r.width << "\">";
        for (const auto& [label, uri] :
             {std::pair<std::string, const std::string&>{"local", r.local_png},
              {"global, " + std::to_string(r.bounces) + (r.bounces == 1 ? " bounce" : " bounces"),
               r.global_png},
              {"Cycles 3.4", r.cycles_png},
              {"global − local", r.difference_png}}) {
            if (uri.empty()) continue;  // no committed Cycles reference
            h << "<figure><img class=\"im\" alt=\"" << html_escape(label + " " + r.scene)
              << "\" src=\"" << uri << "\"><figcaption class=\"small\">" << html_escape(label)
              << "</figcaption></figure>";
        }
        h << "</div><figcaption><b>" << html_escape(r.scene) << "</b>: local leaves out " << share
          << " of the energy<div class=\"small\">" << html_escape(r.description)
          << "</div></figcaption></figure>\n";
    }
    h << "</div>\n";
    return h.str();
}

}  // namespace cc
