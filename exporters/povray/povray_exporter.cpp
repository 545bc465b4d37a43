#include "exporters/povray/povray_exporter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "scene/inside.h"

namespace cc {
namespace {

// Shortest text that parses back to the same double.
std::string num(double v) {
    char buf[32];
    for (int precision = 6; precision <= 17; ++precision) {
        std::snprintf(buf, sizeof buf, "%.*g", precision, v);
        if (std::strtod(buf, nullptr) == v) break;
    }
    return buf;
}

// Right-handed +y up → POV-Ray's left-handed frame: mirror z.
Vec3 to_pov(const Vec3& v) {
    return {v.x, v.y, -v.z};
}

std::string vec(const Vec3& v) {
    const Vec3 p = to_pov(v);
    return "<" + num(p.x) + ", " + num(p.y) + ", " + num(p.z) + ">";
}

std::string rgb(const Rgb& c) {
    return "rgb <" + num(c.r) + ", " + num(c.g) + ", " + num(c.b) + ">";
}

// Names go into comments only, reduced to characters that cannot end a comment or start a
// directive: no scene string ever becomes POV-Ray syntax.
std::string comment_safe(const std::string& name) {
    std::string out;
    for (char c : name) {
        const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' ||
                        c == '.' || c == ' ';
        out += ok ? c : '_';
    }
    return out;
}

// Lower bound of the distance from `p` to any point of the object.
double distance_to(const Object& obj, const Vec3& p) {
    if (const auto* s = std::get_if<Sphere>(&obj.shape)) {
        return std::max(0.0, length(p - s->center) - s->radius);
    }
    if (const auto* pl = std::get_if<Plane>(&obj.shape)) {
        return std::abs(dot(pl->normal, p) - pl->offset);
    }
    const auto& mesh = std::get<TriangleMesh>(obj.shape);
    Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
    for (const Vec3& v : mesh.positions) {
        lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
        hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
    }
    const Vec3 d{std::max({lo.x - p.x, 0.0, p.x - hi.x}), std::max({lo.y - p.y, 0.0, p.y - hi.y}),
                 std::max({lo.z - p.z, 0.0, p.z - hi.z})};
    return length(d);
}

class PovrayWriter {
  public:
    PovrayWriter(const Scene& scene, const PovrayExportOptions& options)
        : scene_(scene), scale_(options.light_scale) {}

    PovrayExport run() {
        if (scene_.environment) {
            throw UnsupportedFeature(
                "an environment light (POV-Ray lights a scene by an image only through radiosity, "
                "an approximation)");
        }
        if (scene_.global_illumination) {
            throw UnsupportedFeature(
                "global illumination (POV-Ray's radiosity is an approximation)");
        }
        check_transparency();
        header();
        camera();
        for (const Light& l : scene_.lights) light(l);
        for (const Object& o : scene_.objects) object(o);
        return {out_.str(), std::move(approximations_)};
    }

  private:
    void header() {
        out_ << "#version 3.7;\n"
             << "// Written by crosscheck " << CROSSCHECK_VERSION << " (POV-Ray exporter "
             << kPovrayExporterVersion << ") from "
             << comment_safe(scene_.source.filename().string()) << "\n"
             << "global_settings {\n"
             << "  assumed_gamma 1.0\n"
             << "  max_trace_level " << scene_.max_trace_level << "\n"
             << "  adc_bailout 0\n"
             << "  ambient_light " << rgb(scene_.ambient_light.value_or(Rgb{}) * scale_) << "\n"
             << "}\n"
             << "background { " << rgb(scene_.background.value_or(Rgb{}) * scale_) << " }\n";
    }

    void camera() {
        const double aspect = static_cast<double>(scene_.image.width) / scene_.image.height;
        std::visit(
            [&](const auto& c) {
                using T = std::decay_t<decltype(c)>;
                out_ << "camera {\n";
                if constexpr (std::is_same_v<T, PerspectiveCamera>) {
                    // |R| = W/H, |U| = 1: square pixels; angle sets |D| from |R|
                    // (docs/povray-facts.md §2.2).
                    out_ << "  perspective\n  location " << vec(c.position) << "\n  right x*"
                         << num(aspect) << "\n  up y\n  direction z\n  sky " << vec(c.up)
                         << "\n  angle " << num(c.fov_degrees) << "\n";
                } else {
                    // Explicit right and up without angle are used literally (docs/povray-facts.md
                    // §2.3).
                    out_ << "  orthographic\n  location " << vec(c.position) << "\n  right x*"
                         << num(c.view_width) << "\n  up y*" << num(c.view_width / aspect)
                         << "\n  direction z\n  sky " << vec(c.up) << "\n";
                }
                out_ << "  look_at " << vec(c.look_at) << "\n}\n";
            },
            scene_.camera);
    }

    // The smallest distance from `p` to any object: where falloff approximations are worst.
    double nearest_object(const Vec3& p) const {
        double d = INFINITY;
        for (const Object& o : scene_.objects) d = std::min(d, distance_to(o, p));
        return d;
    }

    // Returns the colour factor the falloff needs and writes its fade keywords.
    double falloff(const Falloff& f, const Vec3& position, const Light& l, std::string& keywords) {
        if (const auto* fade = std::get_if<PovrayFade>(&f)) {
            keywords = "  fade_distance " + num(fade->distance) + "\n  fade_power " +
                       num(fade->power) + "\n";
            return 1;
        }
        if (!std::holds_alternative<InverseSquareFalloff>(f)) return 1;
        // POV-Ray's fade with power 2 gives 2/(1 + d²/fd²); with the colour scaled by 1/(2fd²)
        // the light is I/(fd² + d²) = (I/d²)·(1 − ε), ε = fd²/(fd² + d²) ≤ fd²/(fd² + d_min²).
        const double d_min = nearest_object(position);
        if (!(d_min > 0)) {
            throw UnsupportedFeature("light " + quoted(l.name) +
                                     ": inverse-square falloff with the light touching an "
                                     "object has no error bound in POV-Ray's fade model");
        }
        constexpr double kRatio = 1e-4;  // fd / d_min, so ε ≤ 1e-8
        const double fd = d_min * kRatio;
        const double bound = fd * fd / (fd * fd + d_min * d_min);
        approximations_.push_back({"light " + quoted(l.name) +
                                       ": inverse-square falloff as fade_power 2, fade_distance " +
                                       num(fd) + " (nearest object at " + num(d_min) + ")",
                                   bound});
        keywords = "  fade_distance " + num(fd) + "\n  fade_power 2\n";
        return 1 / (2 * fd * fd);
    }

    bool any_highlight() const {
        return std::any_of(scene_.materials.begin(), scene_.materials.end(),
                           [](const Material& m) { return m.highlight.has_value(); });
    }

    void light(const Light& l) {
        std::string body, fade;
        Vec3 position;
        double factor = 1;
        std::visit(
            [&](const auto& k) {
                using T = std::decay_t<decltype(k)>;
                if constexpr (std::is_same_v<T, PointLight>) {
                    position = k.position;
                    factor = falloff(k.falloff, k.position, l, fade);
                } else if constexpr (std::is_same_v<T, SpotLight>) {
                    if (!l.shadows) {
                        throw UnsupportedFeature(
                            "light " + quoted(l.name) +
                            ": a spot light without shadows (POV-Ray's shadowless turns a "
                            "spotlight into an omni fill light)");
                    }
                    if (std::holds_alternative<BlenderSpotProfile>(k.profile)) {
                        throw UnsupportedFeature("light " + quoted(l.name) +
                                                 ": a Blender spot profile (POV-Ray's spotlight "
                                                 "has its own radius/falloff/tightness profile)");
                    }
                    const auto& p = std::get<PovraySpotProfile>(k.profile);
                    position = k.position;
                    factor = falloff(k.falloff, k.position, l, fade);
                    body = "  spotlight\n  radius " + num(p.radius_degrees) + "\n  falloff " +
                           num(p.falloff_degrees) + "\n  tightness " + num(p.tightness) +
                           "\n  point_at " + vec(k.point_at) + "\n";
                } else if constexpr (std::is_same_v<T, DirectionalLight>) {
                    // POV-Ray's parallel light needs a position: shadows are cast only by objects
                    // between the point and the plane through it, so place it far away.
                    constexpr double kFar = 1e6;
                    position = Vec3{} - k.direction * kFar;
                    body = "  parallel\n  point_at <0, 0, 0>\n";
                    approximations_.push_back(
                        {"light " + quoted(l.name) +
                             ": directional light as a parallel light at distance 1e6 (occluders "
                             "farther along the light are ignored)",
                         0.0});
                } else if constexpr (std::is_same_v<T, RectAreaLight>) {
                    throw UnsupportedFeature("light " + quoted(l.name) +
                                             ": a physical rectangular area light (rect_area; "
                                             "POV-Ray has grid area lights only)");
                } else if constexpr (std::is_same_v<T, LightFieldLight>) {
                    throw UnsupportedFeature("light " + quoted(l.name) +
                                             ": a light field (light_field: radiance varying with "
                                             "position and direction; POV-Ray's lights emit the "
                                             "same in every direction)");
                } else if constexpr (std::is_same_v<T, GridAreaLight>) {
                    position = k.center;
                    factor = falloff(k.falloff, k.center, l, fade);
                    if (l.shadows) {
                        body = "  area_light " + vec(k.axis1) + ", " + vec(k.axis2) + ", " +
                               std::to_string(k.n1) + ", " + std::to_string(k.n2) +
                               "\n  adaptive 100\n  area_illumination off\n";
                    }
                } else {
                    // Every kind is written or refused by name: a new kind does not compile
                    // until it is one or the other.
                    static_assert(!sizeof(T*), "a light kind the POV-Ray exporter does not name");
                }
            },
            l.kind);
        if (!l.shadows && any_highlight()) {
            throw UnsupportedFeature("light " + quoted(l.name) +
                                     ": a light without shadows in a scene with highlights "
                                     "(POV-Ray's shadowless lights give no phong/specular)");
        }
        out_ << "// light " << comment_safe(l.name) << "\nlight_source {\n  " << vec(position)
             << ", " << rgb(l.intensity * (factor * scale_)) << "\n"
             << body << fade << (l.shadows ? "" : "  shadowless\n") << "}\n";
    }

    std::string finish(const Material& m) {
        const std::string who = "material " + quoted(m.name);
        Rgb pigment{1, 1, 1};
        Rgb ambient = m.ambient.value_or(Rgb{});
        double diffuse = m.diffuse ? 1 : 0;
        if (m.transmission) {
            // rgbft <P, f, t>: POV-Ray's pigment is the colour filter tints by, so diffuse must
            // be one number times it (POV-Ray's diffuse is a scalar times the pigment).
            pigment = m.transmission->color;
            if (m.diffuse) diffuse = diffuse_factor(*m.diffuse, pigment, who);
        } else if (m.diffuse) {
            pigment = *m.diffuse;
        }
        if (m.diffuse || m.transmission) {
            for (int i = 0; i < 3; ++i) {
                if (pigment[i] == 0 && ambient[i] > 0) {
                    throw UnsupportedFeature(
                        who +
                        ": ambient without diffuse in a colour channel (POV-Ray multiplies "
                        "both by one pigment)");
                }
            }
            ambient = {pigment.r > 0 ? ambient.r / pigment.r : 0,
                       pigment.g > 0 ? ambient.g / pigment.g : 0,
                       pigment.b > 0 ? ambient.b / pigment.b : 0};
        }
        if (m.glossy) {
            throw UnsupportedFeature(who +
                                     ": a glossy micro-facet or Ward lobe (POV-Ray has only "
                                     "phong and specular highlights)");
        }
        if (m.measured) {
            throw UnsupportedFeature(who +
                                     ": a measured BRDF (POV-Ray 3.7 has no tabulated "
                                     "reflectance)");
        }
        std::ostringstream f;
        f << "  pigment { " << pigment_colour(m, pigment) << " }\n  finish {\n    ambient "
          << rgb(ambient) << "\n    emission 0\n    diffuse " << num(diffuse)
          << "\n    brilliance 1\n";
        double phong = 0, phong_size = 40, specular = 0, roughness = 0.05;
        if (m.highlight) {
            const Highlight& h = *m.highlight;
            if (h.times_n_dot_l) {
                throw UnsupportedFeature(who +
                                         ": a highlight multiplied by <N.L> (POV-Ray's "
                                         "phong and specular never are)");
            }
            if (h.weight.r != h.weight.g || h.weight.g != h.weight.b) {
                throw UnsupportedFeature(who +
                                         ": a coloured highlight weight (POV-Ray's phong "
                                         "and specular are grey)");
            }
            if (h.model == HighlightModel::kPhong) {
                phong = h.weight.r;
                phong_size = h.exponent;
            } else {
                if (!(h.exponent > 0)) {
                    throw UnsupportedFeature(who +
                                             ": a Blinn-Phong exponent of 0 (POV-Ray's "
                                             "specular takes roughness = 1/exponent)");
                }
                specular = h.weight.r;
                roughness = 1 / h.exponent;
            }
        }
        f << "    phong " << num(phong) << "\n    phong_size " << num(phong_size)
          << "\n    specular " << num(specular) << "\n    roughness " << num(roughness)
          << "\n    metallic 0\n    reflection { " << reflection(m) << " }\n";
        if (m.transmission && m.transmission->conserve_energy) f << "    conserve_energy\n";
        f << "  }\n";
        return f.str();
    }

    // The k with ρd = k·P channel by channel, to 1e-12 relative; else the material is refused.
    static double diffuse_factor(const Rgb& rho_d, const Rgb& P, const std::string& who) {
        int j = 0;
        for (int i = 1; i < 3; ++i) {
            if (P[i] > P[j]) j = i;
        }
        const double k = P[j] > 0 ? rho_d[j] / P[j] : 0;
        for (int i = 0; i < 3; ++i) {
            if (!(std::abs(k * P[i] - rho_d[i]) <= 1e-12 * std::abs(rho_d[i]))) {
                throw UnsupportedFeature(who +
                                         ": a diffuse colour that is not one number times the "
                                         "transmission colour (POV-Ray multiplies one pigment "
                                         "by a scalar diffuse)");
            }
        }
        return k;
    }

    static std::string pigment_colour(const Material& m, const Rgb& P) {
        if (!m.transmission) return rgb(P);
        return "rgbft <" + num(P.r) + ", " + num(P.g) + ", " + num(P.b) + ", " +
               num(m.transmission->filter) + ", " + num(m.transmission->transmit) + ">";
    }

    // `reflection { rgb ρm }`, or `reflection { rgb min, rgb max fresnel on }`
    // (docs/povray-facts.md §3.4, §9; POV-Ray's Parse_Finish).
    static std::string reflection(const Material& m) {
        if (m.fresnel_mirror) {
            return rgb(m.fresnel_mirror->min) + ", " + rgb(m.fresnel_mirror->max) + " fresnel on";
        }
        return rgb(m.mirror.value_or(Rgb{}));
    }

    // `interior { ior … fade_distance … fade_power … fade_color … }` (docs/povray-facts.md §11);
    // nothing for an object without one, which POV-Ray gives the default interior (ior 1).
    static std::string interior(const Object& o) {
        if (!o.interior) return "";
        std::string s = "interior {\n  ior " + num(o.interior->ior) + "\n";
        if (o.interior->fade) {
            const InteriorFade& f = *o.interior->fade;
            s += "  fade_distance " + num(f.distance) + "\n  fade_power " + num(f.power) +
                 "\n  fade_color " + rgb(f.color) + "\n";
        }
        return s + "}\n";
    }

    // What POV-Ray's transparency does that is not verified (docs/povray-facts.md §13), refused.
    void check_transparency() const {
        if (!uses_transparency(scene_)) return;
        const auto* camera = std::get_if<PerspectiveCamera>(&scene_.camera);
        if (!camera) {
            throw UnsupportedFeature(
                "an orthographic camera with transparency (the interiors its rays start in are "
                "not verified)");
        }
        int containing = 0;
        for (const Object& o : scene_.objects) {
            containing += inside_object(o, camera->position) ? 1 : 0;
        }
        if (containing > 1) {
            throw UnsupportedFeature(
                "a camera inside several objects with transparency (POV-Ray orders their "
                "interiors by its bounding tree)");
        }
    }

    void object(const Object& o) {
        const std::string texture =
            "texture {\n" + finish(scene_.materials[o.material]) + "}\n" + interior(o);
        out_ << "// object " << comment_safe(o.name) << "\n";
        if (const auto* s = std::get_if<Sphere>(&o.shape)) {
            out_ << "sphere {\n  " << vec(s->center) << ", " << num(s->radius) << "\n";
        } else if (const auto* p = std::get_if<Plane>(&o.shape)) {
            out_ << "plane {\n  " << vec(p->normal) << ", " << num(p->offset) << "\n";
        } else {
            mesh(std::get<TriangleMesh>(o.shape));
        }
        out_ << texture << "}\n";
    }

    void mesh(const TriangleMesh& m) {
        out_ << "mesh2 {\n  vertex_vectors {\n    " << m.positions.size();
        for (const Vec3& v : m.positions) out_ << ",\n    " << vec(v);
        out_ << "\n  }\n";
        if (!m.normals.empty()) {
            out_ << "  normal_vectors {\n    " << m.normals.size();
            for (const Vec3& n : m.normals) out_ << ",\n    " << vec(n);
            out_ << "\n  }\n";
        }
        out_ << "  face_indices {\n    " << m.triangles.size();
        for (const auto& t : m.triangles) {
            out_ << ",\n    <" << t[0] << ", " << t[1] << ", " << t[2] << ">";
        }
        out_ << "\n  }\n";
    }

    const Scene& scene_;
    double scale_;
    std::ostringstream out_;
    std::vector<Approximation> approximations_;
};

}  // namespace

PovrayExport export_povray(const Scene& scene, const PovrayExportOptions& options) {
    return PovrayWriter(scene, options).run();
}

}  // namespace cc
