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

std::vector<LocalGlobal> render_local_global(const std::filesystem::path& dir,
                                             const std::filesystem::path& references,
                                             const std::map<std::string, Image>& rendered) {
    std::vector<Scene> scenes;
    if (std::filesystem::is_directory(dir)) {
        for (const auto& file : list_scenes(dir)) {
            Scene s = load_scene(file);
            if (s.global_illumination) scenes.push_back(std::move(s));
        }
    }
    std::vector<LocalGlobal> rows;
    Progress progress(static_cast<int>(scenes.size()));
    for (const Scene& scene : scenes) {
        progress.step("local and global: " + scene_name(scene.source));
        LocalGlobal r;
        r.scene = scene_name(scene.source);
        r.description = scene.meta.description;
        r.bounces = scene.global_illumination->bounces;
        const auto kept = rendered.find(r.scene);
        r.global = kept != rendered.end() ? kept->second : render(scene);
        Scene local = scene;
        local.global_illumination.reset();
        r.local = render(local);
        if (!references.empty()) {
            if (auto ref = read_reference(reference_paths(references, "blender", r.scene))) {
                r.cycles = std::move(ref->image);
            }
        }
        double missing = 0, total = 0;
        for (std::size_t i = 0; i < r.global.pixels.size(); ++i) {
            missing += static_cast<double>(r.global.pixels[i]) - r.local.pixels[i];
            total += r.global.pixels[i];
        }
        r.missing_share = total > 0 ? missing / total : 0;
        rows.push_back(std::move(r));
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
        double top = 0;
        for (std::size_t i = 0; i < r.global.pixels.size(); ++i) {
            top = std::max(top, static_cast<double>(r.global.pixels[i]) - r.local.pixels[i]);
        }
        char share[64];
        std::snprintf(share, sizeof share, "%.1f %%", 100 * r.missing_share);
        h << "<figure style=\"margin:0\" class=\"local-global\" data-scene=\""
          << html_escape(r.scene) << "\"><div class=\"imgs\" style=\"--w:" << r.global.width
          << "\">";
        for (const auto& [label, uri] :
             {std::pair<std::string, std::string>{"local", png_data_uri(r.local)},
              {"global, " + std::to_string(r.bounces) + (r.bounces == 1 ? " bounce" : " bounces"),
               png_data_uri(r.global)},
              {"Cycles 3.4", r.cycles ? png_data_uri(*r.cycles) : std::string()},
              {"global − local",
               display_png_data_uri(difference_map(r.global, r.local, std::max(top, 1e-12)))}}) {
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
