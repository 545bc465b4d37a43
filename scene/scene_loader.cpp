#include "scene/scene_loader.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string_view>
#include <unordered_map>

#include "core/mapped_file.h"
#include "core/regular_file.h"
#include "core/sha256.h"
#include "image/image_io.h"
#include "image/image_limits.h"
#include "scene/glb_mesh.h"
#include "scene/json_node.h"
#include "scene/limits.h"
#include "scene/merl_table.h"
#include "scene/obj_mesh.h"
#include "scene/ray_budget.h"
#include "scene/transform.h"

namespace cc {
namespace {

using json = nlohmann::json;

// Shared state of one load: the file name for messages, the options, the scene's folder.
struct Context {
    std::string file;
    std::filesystem::path dir;
    LoadOptions options;
    // The inputs hash: the scene file's bytes, a zero byte, then what referenced files add: the
    // name and SHA-256 of each mesh and table file, the texels of each environment map.
    Sha256 inputs_hash;
    int version = kSceneFormatVersion;  // the scene's crosscheck_scene
};

using Node = JsonNode<Context>;

// A key (or, as `what` says, a value) that only a scene of format `version` or newer may use.
void require_version(const Node& n, int version, const std::string& what = "a key") {
    if (n.ctx().version < version) {
        n.fail_here(what + " of scene format version " + std::to_string(version) +
                    " (the scene says \"crosscheck_scene\": " + std::to_string(n.ctx().version) +
                    ")");
    }
}
void require_version_2(const Node& n) {
    require_version(n, 2);
}

// A string naming one of `choices`, or a failure listing them ("\"a\", \"b\" or \"c\"").
template <typename E>
E one_of(const Node& n, std::initializer_list<std::pair<std::string_view, E>> choices) {
    const std::string name = n.string();
    std::string expected;
    std::size_t i = 0;
    for (const auto& [text, value] : choices) {
        if (name == text) return value;
        expected += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ");
        expected += "\"" + std::string(text) + "\"";
        ++i;
    }
    n.fail(expected);
}

ImageSettings parse_image(const Node& n) {
    n.object({"width", "height", "supersampling"});
    ImageSettings image;
    image.width = n["width"].integer(1, 16384);
    image.height = n["height"].integer(1, 16384);
    // The image every reader reads (image/image_limits.h): a render must be readable as a
    // reference and by compare.
    if (static_cast<std::int64_t>(image.width) * image.height > kMaxImagePixels) {
        n.fail_here("at most " + std::to_string(kMaxImagePixels) + " pixels (width x height = " +
                    std::to_string(static_cast<std::int64_t>(image.width) * image.height) + ")");
    }
    if (auto ss = n.optional("supersampling")) image.supersampling = ss->integer(1, 16);
    return image;
}

Camera parse_camera(const Node& n) {
    n.require_object();
    const std::string type = n["type"].string();
    auto frame = [&](Vec3& position, Vec3& look_at, Vec3& up) {
        position = n["position"].point();
        look_at = n["look_at"].point();
        up = n["up"].direction();
        const Vec3 forward = look_at - position;
        if (!(length(forward) > 0)) n["look_at"].fail("a point different from the position");
        if (!(length(cross(normalize(forward), normalize(up))) > 1e-9)) {
            n["up"].fail("a vector not parallel to the viewing direction");
        }
    };
    if (type == "perspective") {
        n.object({"type", "position", "look_at", "up", "fov_degrees"});
        PerspectiveCamera c;
        frame(c.position, c.look_at, c.up);
        const Node fov = n["fov_degrees"];
        c.fov_degrees = fov.number();
        if (!(c.fov_degrees > 0 && c.fov_degrees < 180)) fov.fail("a number in (0, 180)");
        return c;
    }
    if (type == "orthographic") {
        n.object({"type", "position", "look_at", "up", "view_width"});
        OrthographicCamera c;
        frame(c.position, c.look_at, c.up);
        c.view_width = n["view_width"].length_value();
        return c;
    }
    n["type"].fail("\"perspective\" or \"orthographic\"");
}

Falloff parse_falloff(const Node& n) {
    n.require_object();
    const std::string type = n["type"].string();
    if (type == "none") {
        n.object({"type"});
        return NoFalloff{};
    }
    if (type == "inverse_square") {
        n.object({"type"});
        return InverseSquareFalloff{};
    }
    if (type == "povray_fade") {
        n.object({"type", "distance", "power"});
        return PovrayFade{n["distance"].length_value(), n["power"].positive()};
    }
    n["type"].fail("\"none\", \"inverse_square\" or \"povray_fade\"");
}

SpotProfile parse_spot_profile(const Node& n) {
    n.require_object();
    const std::string type = n["type"].string();
    if (type == "povray") {
        n.object({"type", "radius_degrees", "falloff_degrees", "tightness"});
        PovraySpotProfile p;
        const Node falloff = n["falloff_degrees"];
        p.falloff_degrees = falloff.number();
        if (!(p.falloff_degrees >= 0 && p.falloff_degrees < 180))
            falloff.fail("a number in [0, 180)");
        p.radius_degrees =
            n["radius_degrees"].number_in(0, p.falloff_degrees, "a number in [0, falloff_degrees]");
        p.tightness = n["tightness"].non_negative();
        return p;
    }
    if (type == "blender") {
        n.object({"type", "spot_size_degrees", "blend"});
        BlenderSpotProfile p;
        const Node size = n["spot_size_degrees"];
        p.spot_size_degrees = size.number();
        if (!(p.spot_size_degrees > 0 && p.spot_size_degrees <= 180))
            size.fail("a number in (0, 180]");
        p.blend = n["blend"].number_in(0, 1, "a number in [0, 1]");
        return p;
    }
    n["type"].fail("\"povray\" or \"blender\"");
}

// The rectangle, samples and seed of a rect_area or light_field light.
RectAreaLight parse_rectangle(const Node& n) {
    RectAreaLight a;
    a.center = n["center"].point();
    a.axis1 = n["axis1"].point();
    a.axis2 = n["axis2"].point();
    if (!(length(a.axis1) > 0)) n["axis1"].fail("a non-zero direction vector");
    if (!(length(a.axis2) > 0)) n["axis2"].fail("a non-zero direction vector");
    if (std::abs(dot(a.axis1, a.axis2)) > 1e-9 * length(a.axis1) * length(a.axis2)) {
        n["axis2"].fail("a vector perpendicular to axis1 (the light is a rectangle)");
    }
    a.samples = n["samples"].integer(1, 256);
    a.seed = static_cast<std::uint64_t>(n["seed"].integer(0, 2147483647));
    return a;
}

// The most entries a light field's inline table may have.
constexpr int kMaxLightFieldEntries = 65536;

// "table": {"u_cells", "v_cells", "theta_cells", "phi_cells", "radiance": [[r, g, b], ...]},
// the entries in the order of LightFieldTable::at, each finite and >= 0.
LightFieldTable parse_light_field_table(const Node& n) {
    n.object({"u_cells", "v_cells", "theta_cells", "phi_cells", "radiance"});
    LightFieldTable t;
    t.u_cells = n["u_cells"].integer(1, 64);
    t.v_cells = n["v_cells"].integer(1, 64);
    t.theta_cells = n["theta_cells"].integer(1, 90);
    t.phi_cells = n["phi_cells"].integer(1, 360);
    const long long entries =
        static_cast<long long>(t.u_cells) * t.v_cells * t.theta_cells * t.phi_cells;
    if (entries > kMaxLightFieldEntries) {
        n.fail_here("a table of at most " + std::to_string(kMaxLightFieldEntries) +
                    " entries (u_cells x v_cells x theta_cells x phi_cells = " +
                    std::to_string(entries) + ")");
    }
    const Node radiance = n["radiance"];
    if (!radiance.raw().is_array() || radiance.raw().size() != static_cast<std::size_t>(entries)) {
        radiance.fail("an array of " + std::to_string(entries) +
                      " [r, g, b] entries (u_cells x v_cells x theta_cells x phi_cells)");
    }
    t.radiance.reserve(static_cast<std::size_t>(entries));
    for (const Node& e : radiance.array()) t.radiance.push_back(e.rgb());
    return t;
}

// Version 4: a rect_area rectangle with a radiance table over position and direction.
LightFieldLight parse_light_field(const Node& n) {
    require_version(n["type"], 4, "\"light_field\" is a light type");
    n.object({"name", "type", "intensity", "shadows", "center", "axis1", "axis2", "samples", "seed",
              "interpolation", "table"});
    const RectAreaLight r = parse_rectangle(n);
    const Node interpolation = n["interpolation"];
    if (interpolation.string() != "closest") {
        interpolation.fail("\"closest\" (the radiance is piecewise constant per table cell)");
    }
    return {r.center, r.axis1, r.axis2, r.samples, r.seed, parse_light_field_table(n["table"])};
}

Light parse_light(const Node& n) {
    n.require_object();
    Light light;
    const std::string type = n["type"].string();
    if (type == "point") {
        n.object({"name", "type", "intensity", "shadows", "position", "falloff"});
        light.kind = PointLight{n["position"].point(), parse_falloff(n["falloff"])};
    } else if (type == "spot") {
        n.object(
            {"name", "type", "intensity", "shadows", "position", "point_at", "falloff", "profile"});
        SpotLight s;
        s.position = n["position"].point();
        s.point_at = n["point_at"].point();
        if (!(length(s.point_at - s.position) > 0)) {
            n["point_at"].fail("a point different from the position");
        }
        s.falloff = parse_falloff(n["falloff"]);
        s.profile = parse_spot_profile(n["profile"]);
        light.kind = s;
    } else if (type == "directional") {
        n.object({"name", "type", "intensity", "shadows", "direction"});
        light.kind = DirectionalLight{normalize(n["direction"].direction())};
    } else if (type == "grid_area") {
        n.object({"name", "type", "intensity", "shadows", "center", "axis1", "axis2", "samples1",
                  "samples2", "falloff"});
        GridAreaLight a;
        a.center = n["center"].point();
        a.axis1 = n["axis1"].point();
        a.axis2 = n["axis2"].point();
        a.n1 = n["samples1"].integer(1, 64);
        a.n2 = n["samples2"].integer(1, 64);
        a.falloff = parse_falloff(n["falloff"]);
        light.kind = a;
    } else if (type == "rect_area") {
        n.object({"name", "type", "intensity", "shadows", "center", "axis1", "axis2", "samples",
                  "seed"});
        light.kind = parse_rectangle(n);
    } else if (type == "light_field") {
        light.kind = parse_light_field(n);
    } else {
        n["type"].fail(
            "\"point\", \"spot\", \"directional\", \"grid_area\", \"rect_area\" or "
            "\"light_field\"");
    }
    light.name = n["name"].non_empty_string();
    light.intensity = n["intensity"].rgb();
    light.shadows = n["shadows"].boolean();
    return light;
}

// "glossy": {"model", "weight", and either "roughness" (isotropic, α = roughness²) or
// "alpha_x", "alpha_y", "tangent"}; Ward takes only the latter.
Glossy parse_glossy(const Node& n) {
    n.object({"model", "weight", "roughness", "alpha_x", "alpha_y", "tangent"});
    Glossy g;
    const Node model = n["model"];
    const std::string name = model.string();
    if (name == "ggx") {
        g.model = GlossyModel::kGgx;
    } else if (name == "beckmann") {
        g.model = GlossyModel::kBeckmann;
    } else if (name == "ashikhmin_shirley") {
        g.model = GlossyModel::kAshikhminShirley;
    } else if (name == "ward") {
        g.model = GlossyModel::kWard;
    } else {
        model.fail("\"ggx\", \"beckmann\", \"ashikhmin_shirley\" or \"ward\"");
    }
    g.weight = n["weight"].rgb();
    if (auto r = n.optional("roughness")) {
        for (const char* k : {"alpha_x", "alpha_y", "tangent"}) {
            if (n.has(k))
                n[k].fail_here(
                    "\"roughness\" and \"alpha_x\"/\"alpha_y\"/\"tangent\" are exclusive");
        }
        if (g.model == GlossyModel::kWard) {
            r->fail_here("Ward's model takes \"alpha_x\", \"alpha_y\" and \"tangent\"");
        }
        const double roughness = r->number_in(0, 1, "a number in [0, 1]");
        g.roughness = roughness;
        g.alpha_x = g.alpha_y = roughness * roughness;  // Cycles: α = roughness²
    } else {
        g.alpha_x = n["alpha_x"].number_in(1e-4, 1, "a number in [1e-4, 1]");
        g.alpha_y = n["alpha_y"].number_in(1e-4, 1, "a number in [1e-4, 1]");
        g.tangent = n["tangent"].direction();
    }
    return g;
}

// "transmission": {"color", "filter", "transmit", "conserve_energy"} (version 2).
Transmission parse_transmission(const Node& n) {
    require_version_2(n);
    n.object({"color", "filter", "transmit", "conserve_energy"});
    Transmission t;
    t.color = n["color"].rgb();
    t.filter = n["filter"].number_in(0, 1, "a number in [0, 1]");
    t.transmit = n["transmit"].number_in(0, 1, "a number in [0, 1]");
    t.conserve_energy = n["conserve_energy"].boolean();
    return t;
}

std::filesystem::path resolve_input_path(const Node& n);

// "nearest" or "trilinear": how a measured table is read (a measured lobe's, a measured twin's).
MeasuredLookup parse_measured_lookup(const Node& n) {
    return one_of<MeasuredLookup>(
        n, {{"nearest", MeasuredLookup::kNearest}, {"trilinear", MeasuredLookup::kTrilinear}});
}

// Maps a referenced file (a mesh, a MERL table) into `mapped` and adds its name and SHA-256 to
// the inputs hash; `kind` names it in the message when it cannot be read.
std::string_view map_input_file(const Node& n, const std::filesystem::path& file,
                                const std::string& kind, std::optional<MappedFile>& mapped) {
    try {
        mapped.emplace(file);
    } catch (const NotRegularFile& e) {
        n.fail("a readable " + kind + " (" + e.what() + ")");
    } catch (const std::exception&) {
        n.fail("a readable " + kind + " (cannot read " + file.string() + ")");
    }
    const std::string_view bytes = mapped->bytes();
    n.ctx().inputs_hash.add(file.filename().string() + '\0' + sha256_hex(bytes) + '\0');
    return bytes;
}

// "measured": {"file", "lookup", "weight"} (version 4): a MERL table inside the scene's folder,
// every check of scene/merl_table.h; the hash of its bytes joins the scene's inputs hash.
Measured parse_measured(const Node& n) {
    require_version(n, 4);
    n.object({"file", "lookup", "weight"});
    Measured m;
    const Node file = n["file"];
    m.file = file.non_empty_string();
    const std::filesystem::path full = resolve_input_path(file);
    const auto& provided = n.ctx().options.merl_tables;
    if (const auto t = provided.find(m.file.string()); t != provided.end()) {
        m.table = t->second;
        using namespace std::string_view_literals;
        n.ctx().inputs_hash.add(m.file.string());
        n.ctx().inputs_hash.add("\0provided in memory\0"sv);
    } else {
        std::optional<MappedFile> mapped;
        const std::string_view bytes = map_input_file(file, full, "MERL table", mapped);
        try {
            m.table = std::make_shared<const MerlTable>(parse_merl_table(bytes));
        } catch (const MerlTableError& e) {
            file.fail("a MERL table (" + full.string() + ": " + e.what() + ")");
        }
    }
    m.lookup = parse_measured_lookup(n["lookup"]);
    m.weight = n["weight"].rgb();
    return m;
}

Material parse_material(const std::string& name, const Node& n) {
    n.object({"ambient", "diffuse", "highlight", "glossy", "mirror", "transmission",
              "fresnel_mirror", "emission", "measured"});
    Material m;
    m.name = name;
    if (auto a = n.optional("ambient")) m.ambient = a->reflectance();
    if (auto d = n.optional("diffuse")) m.diffuse = d->reflectance();
    if (auto m_ = n.optional("mirror")) m.mirror = m_->reflectance();
    if (auto h = n.optional("highlight")) {
        h->object({"model", "weight", "exponent", "times_n_dot_l"});
        Highlight hl;
        const Node model = (*h)["model"];
        const std::string model_name = model.string();
        if (model_name == "phong") {
            hl.model = HighlightModel::kPhong;
        } else if (model_name == "blinn_phong") {
            hl.model = HighlightModel::kBlinnPhong;
        } else {
            model.fail("\"phong\" or \"blinn_phong\"");
        }
        hl.weight = (*h)["weight"].reflectance();
        hl.exponent = (*h)["exponent"].non_negative();
        hl.times_n_dot_l = (*h)["times_n_dot_l"].boolean();
        m.highlight = hl;
    }
    if (auto g = n.optional("glossy")) m.glossy = parse_glossy(*g);
    if (auto t = n.optional("transmission")) m.transmission = parse_transmission(*t);
    if (auto f = n.optional("fresnel_mirror")) {
        require_version_2(*f);
        if (m.mirror) f->fail_here("\"mirror\" and \"fresnel_mirror\" are exclusive");
        f->object({"min", "max"});
        m.fresnel_mirror = FresnelMirror{(*f)["min"].reflectance(), (*f)["max"].reflectance()};
    }
    if (auto e = n.optional("emission")) {
        require_version(*e, 3);
        m.emission = e->rgb();
    }
    if (auto me = n.optional("measured")) m.measured = parse_measured(*me);
    if (!m.ambient && !m.diffuse && !m.highlight && !m.glossy && !m.mirror && !m.transmission &&
        !m.fresnel_mirror && !m.emission && !m.measured) {
        n.fail_here(
            "a material must use at least one of: ambient, diffuse, highlight, glossy, mirror, "
            "transmission, fresnel_mirror, emission, measured");
    }
    return m;
}

Affine parse_transform(const Node& n) {
    Affine total = Affine::identity();
    for (const Node& step : n.array()) {
        step.object({"translate", "scale", "rotate"});
        if (step.raw().size() != 1) {
            step.fail("an object with exactly one of \"translate\", \"scale\", \"rotate\"");
        }
        Affine a;
        if (auto t = step.optional("translate")) {
            a = Affine::translate(t->point());
        } else if (auto s = step.optional("scale")) {
            Vec3 f;
            if (s->raw().is_number()) {
                const double k = s->number();
                f = {k, k, k};
            } else {
                f = s->vec3();
            }
            if (f.x == 0 || f.y == 0 || f.z == 0) s->fail("non-zero scale factors");
            a = Affine::scale(f);
        } else {
            const Node r = step["rotate"];
            r.object({"axis", "degrees"});
            a = Affine::rotate(r["axis"].direction(), r["degrees"].number());
        }
        total = a * total;  // steps apply in the order written
    }
    return total;
}

std::filesystem::path resolve_input_path(const Node& n) {
    const Context& ctx = n.ctx();
    const std::filesystem::path given = n.non_empty_string();
    const std::filesystem::path full = std::filesystem::weakly_canonical(ctx.dir / given);
    if (!ctx.options.allow_paths_outside_scene_dir) {
        const auto dir = std::filesystem::weakly_canonical(ctx.dir);
        const auto rel = full.lexically_relative(dir);
        if (rel.empty() || *rel.begin() == "..") {
            n.fail("a path inside the scene's folder " + dir.string() +
                   " (pass --allow-outside-paths to allow others)");
        }
    }
    return full;
}

// Reads an OBJ file (scene/obj_mesh.h).
TriangleMesh read_obj(const Node& n, const std::filesystem::path& file) {
    std::optional<MappedFile> mapped;
    const std::string_view bytes = map_input_file(n, file, "OBJ file", mapped);
    try {
        return parse_obj_mesh(bytes, n.ctx().options.max_triangles);
    } catch (const ObjMeshError& e) {
        n.fail(e.expected() + " (" + file.string() + (e.detail().empty() ? "" : ": " + e.detail()) +
               ")");
    }
}

// Reads a binary glTF file (scene/glb_mesh.h).
TriangleMesh read_glb(const Node& n, const std::filesystem::path& file) {
    std::optional<MappedFile> mapped;
    const std::string_view bytes = map_input_file(n, file, ".glb file", mapped);
    try {
        return parse_glb_mesh(bytes, n.ctx().options.max_triangles);
    } catch (const GlbMeshError& e) {
        n.fail("a .glb file crosscheck reads (" + file.string() + ": " + e.what() + ")");
    }
}

// A file named *.glb is binary glTF, any other OBJ.
TriangleMesh read_mesh_file(const Node& n, const std::filesystem::path& file) {
    TriangleMesh mesh = file.extension() == ".glb" ? read_glb(n, file) : read_obj(n, file);
    mesh.source = file.extension() == ".glb" ? MeshSource::kGlb : MeshSource::kObj;
    return mesh;
}

TriangleMesh parse_inline_mesh(const Node& n) {
    TriangleMesh mesh;
    const auto positions = n["positions"].array(3);
    const auto triangles = n["triangles"].array(1);
    if (triangles.size() > n.ctx().options.max_triangles) {
        n["triangles"].fail("at most " + std::to_string(n.ctx().options.max_triangles) +
                            " triangles");
    }
    mesh.positions.reserve(positions.size());
    for (const Node& p : positions) mesh.positions.push_back(p.point());
    for (const Node& t : triangles) {
        const char* expected = "3 vertex indices [i, j, k] into positions";
        if (!t.raw().is_array() || t.raw().size() != 3) t.fail(expected);
        std::array<std::uint32_t, 3> tri{};
        for (std::size_t k = 0; k < 3; ++k) {
            const Node index(t.raw()[k], t.path() + "/" + std::to_string(k), n.ctx());
            tri[k] = static_cast<std::uint32_t>(
                index.integer(0, static_cast<int>(mesh.positions.size()) - 1));
        }
        mesh.triangles.push_back(tri);
    }
    if (auto normals = n.optional("normals")) {
        const auto items = normals->array();
        if (items.size() != mesh.positions.size()) {
            normals->fail("one normal per position (" + std::to_string(mesh.positions.size()) +
                          ")");
        }
        for (const Node& v : items) mesh.normals.push_back(v.vec3());
    }
    return mesh;
}

// "interior": {"ior", "fade": {"distance", "power", "color"}} (version 2).
Interior parse_interior(const Node& n) {
    require_version_2(n);
    n.object({"ior", "fade"});
    Interior interior;
    interior.ior = n["ior"].number_in(kMinIor, kMaxIor, "a number in [1e-3, 1e3]");
    if (auto f = n.optional("fade")) {
        f->object({"distance", "power", "color"});
        interior.fade = InteriorFade{(*f)["distance"].length_value(), (*f)["power"].positive(),
                                     (*f)["color"].rgb()};
    }
    return interior;
}

// A shape's value after its transform, held to the engine's coordinate range (scene/limits.h) as
// the untransformed values are when they are read.
void require_in_range(const Node& transform, const char* what, const Vec3& p) {
    for (const double c : {p.x, p.y, p.z}) {
        if (!(std::abs(c) <= kMaxAbsCoordinate)) {
            transform.fail_here("a transform that keeps every coordinate within [-1e6, 1e6] (" +
                                std::string(what) + " reaches " + describe_json(c) + ")");
        }
    }
}

Object parse_object(const Node& n, const std::map<std::string, int>& materials) {
    n.require_object();
    Object obj;
    const std::string type = n["type"].string();
    Affine xf = Affine::identity();
    if (auto t = n.optional("transform")) {
        xf = parse_transform(*t);
        if (!(std::abs(xf.determinant()) > 1e-300)) t->fail("an invertible transform");
    }
    if (type == "sphere") {
        n.object({"name", "type", "material", "transform", "center", "radius", "interior"});
        Sphere s{n["center"].point(), n["radius"].length_value()};
        if (n.has("transform")) {
            const double k = xf.similarity_scale();
            if (k == 0) {
                n["transform"].fail(
                    "rotations, translations and uniform scales only (a sphere must stay a "
                    "sphere)");
            }
            s.center = xf.point(s.center);
            s.radius *= k;
            require_in_range(n["transform"], "the sphere's centre", s.center);
            require_in_range(n["transform"], "the sphere's radius", {s.radius, 0, 0});
        }
        obj.shape = s;
    } else if (type == "plane") {
        n.object({"name", "type", "material", "transform", "normal", "offset", "interior"});
        Plane p{normalize(n["normal"].direction()), n["offset"].coordinate()};
        if (n.has("transform")) {
            const Vec3 on_plane = xf.point(p.normal * p.offset);
            p.normal = normalize(xf.normal(p.normal));
            p.offset = dot(p.normal, on_plane);
            require_in_range(n["transform"], "the plane's offset", {p.offset, 0, 0});
        }
        obj.shape = p;
    } else if (type == "mesh") {
        n.object({"name", "type", "material", "transform", "positions", "triangles", "normals",
                  "file", "interior"});
        TriangleMesh mesh;
        if (n.has("file")) {
            for (const char* k : {"positions", "triangles", "normals"}) {
                if (n.has(k)) n[k].fail_here("\"file\" and inline arrays are exclusive");
            }
            mesh = read_mesh_file(n["file"], resolve_input_path(n["file"]));
        } else {
            mesh = parse_inline_mesh(n);
        }
        for (std::size_t i = 0; i < mesh.normals.size(); ++i) {
            const double len = length(mesh.normals[i]);
            if (!(len > 0) || !std::isfinite(len)) {
                n.fail_here("normal " + std::to_string(i) + " has zero or non-finite length");
            }
        }
        for (auto& p : mesh.positions) p = xf.point(p);
        if (n.has("transform")) {
            for (const auto& p : mesh.positions) {
                require_in_range(n["transform"], "a vertex of the mesh", p);
            }
        }
        for (auto& v : mesh.normals) v = normalize(xf.normal(v));
        obj.shape = std::move(mesh);
    } else {
        n["type"].fail("\"sphere\", \"plane\" or \"mesh\"");
    }
    obj.name = n["name"].non_empty_string();
    const Node material = n["material"];
    const auto it = materials.find(material.string());
    if (it == materials.end()) {
        std::vector<std::string> names;
        for (const auto& [name, _] : materials) names.push_back("\"" + name + "\"");
        material.fail("the name of a material (" + join_names(names) + ")");
    }
    obj.material = it->second;
    if (auto i = n.optional("interior")) obj.interior = parse_interior(*i);
    return obj;
}

Tolerance parse_tolerance(const Node& n) {
    n.object({"fail_steps", "fail_percent", "hard_fail", "reason"});
    Tolerance t;
    t.fail_steps = n["fail_steps"].non_negative();
    t.fail_percent = n["fail_percent"].number_in(0, 100, "a percentage in [0, 100]");
    t.hard_fail = n["hard_fail"].non_negative();
    t.reason = n["reason"].non_empty_string();
    return t;
}

std::vector<std::string> parse_references(const Node& n) {
    std::vector<std::string> names;
    for (const Node& r : n.array(1)) {
        const std::string name = r.string();
        if (std::find(kReferenceRendererNames.begin(), kReferenceRendererNames.end(), name) ==
            kReferenceRendererNames.end()) {
            r.fail("the name of a reference renderer (\"povray\" or \"blender\")");
        }
        if (std::find(names.begin(), names.end(), name) != names.end()) {
            r.fail("a renderer not listed before");
        }
        names.push_back(name);
    }
    return names;
}

// An object whose material transmits or has a Fresnel mirror states its interior (its index of
// refraction enters both); transparency is not modelled with area lights, whose shadow rays
// through transparent objects are not verified against POV-Ray (docs/povray-facts.md §13).
void require_interiors(const Node& objects, const Scene& scene) {
    if (!uses_transparency(scene)) return;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
        const Object& o = scene.objects[i];
        const Material& m = scene.materials[o.material];
        if ((m.transmission || m.fresnel_mirror) && !o.interior) {
            objects.array()[i]["interior"];  // throws: missing required key
        }
    }
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const auto& kind = scene.lights[i].kind;
        if (std::holds_alternative<GridAreaLight>(kind) || is_sampled_light(scene.lights[i])) {
            throw SceneError(objects.ctx().file, "/lights/" + std::to_string(i) + "/type",
                             "an area light in a scene with transmission or a Fresnel mirror "
                             "(not modelled)");
        }
    }
}

// An equirectangular float EXR, every texel finite and ≥ 0, width = 2·height; its bytes join the
// scene's inputs hash.
Image read_environment_map(const Node& n, const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(),
                   [](unsigned char c) { return std::tolower(c); });
    if (ext != ".exr") n.fail("a float EXR file (linear radiance)");
    Image map;
    try {
        map = read_image(file, {.max_side = 8192, .max_pixels = 8192 * 4096});
    } catch (const std::exception& e) {
        n.fail(std::string("a readable float EXR file (") + e.what() + ")");
    }
    if (map.width != 2 * map.height) {
        n.fail("an equirectangular map, width = 2 x height (" + file.string() + " is " +
               std::to_string(map.width) + "x" + std::to_string(map.height) + ")");
    }
    for (std::size_t i = 0; i < map.pixels.size(); ++i) {
        const float v = map.pixels[i];
        if (!(std::isfinite(v) && v >= 0 && v <= kMaxTabulated)) {
            const std::size_t texel = i / 3;
            n.fail("a map of finite radiances in [0, 1e15] (" + file.string() + " has " +
                   std::to_string(v) + " at texel (" + std::to_string(texel % map.width) + ", " +
                   std::to_string(texel / map.width) + ") channel " + std::to_string(i % 3) + ")");
        }
    }
    // The texels, not the file's bytes, join the inputs hash: the same radiances written by
    // another encoder are the same scene.
    Sha256& hash = n.ctx().inputs_hash;
    hash.add(file.filename().string() + '\0');
    hash.add({reinterpret_cast<const char*>(map.pixels.data()), map.pixels.size() * sizeof(float)});
    hash.add(std::string_view("\0", 1));
    return map;
}

Environment parse_environment(const Node& n) {
    require_version(n, 3);
    n.object({"file", "strength", "rotation_degrees", "interpolation", "visible_to_camera",
              "sampling", "samples", "seed"});
    Environment e;
    const Node file = n["file"];
    e.file = file.non_empty_string();
    e.map = read_environment_map(file, resolve_input_path(file));
    e.strength = n["strength"].number_in(0, kMaxAbsRadiometric, "a number in [0, 1e6]");
    e.rotation_degrees = n["rotation_degrees"].number_in(-360, 360, "a number in [-360, 360]");
    const Node interpolation = n["interpolation"];
    if (interpolation.string() != "closest") {
        interpolation.fail(
            "\"closest\" (piecewise constant per texel: the only interpolation "
            "whose integral over a texel is exact)");
    }
    e.visible_to_camera = n["visible_to_camera"].boolean();
    e.sampling = one_of<EnvironmentSampling>(
        n["sampling"],
        {{"importance", EnvironmentSampling::kImportance}, {"bsdf", EnvironmentSampling::kBsdf}});
    e.samples = n["samples"].integer(1, 65536);
    e.seed = static_cast<std::uint64_t>(n["seed"].integer(0, 2147483647));
    return e;
}

GlobalIllumination parse_global_illumination(const Node& n) {
    require_version(n, 3);
    n.object({"bounces", "samples", "seed"});
    GlobalIllumination g;
    g.bounces = n["bounces"].integer(0, 1024);
    g.samples = n["samples"].integer(1, 65536);
    g.seed = static_cast<std::uint64_t>(n["seed"].integer(0, 2147483647));
    return g;
}

// Path tracing needs every material to be a BRDF: Lambert, the glossy and measured lobes, and
// emission.
// The local model's stand-ins (ambient for indirect light, the Phong and Blinn–Phong highlights)
// are not, and mirrors and transmission are not modelled in paths. Emission lights the scene
// only through paths.
void require_global_illumination_compatible(const Node& root, const Scene& scene) {
    for (const Material& m : scene.materials) {
        const std::string at = "/materials/" + escape_pointer_token(m.name);
        if (!scene.global_illumination) {
            if (m.emission) {
                throw SceneError(root.ctx().file, at + "/emission",
                                 "emission in a scene without global_illumination (emission "
                                 "lights other surfaces only through paths)");
            }
            continue;
        }
        const char* term = m.ambient          ? "ambient"
                           : m.highlight      ? "highlight"
                           : m.mirror         ? "mirror"
                           : m.transmission   ? "transmission"
                           : m.fresnel_mirror ? "fresnel_mirror"
                                              : nullptr;
        if (term) {
            throw SceneError(root.ctx().file, at + "/" + term,
                             std::string("a term that is not a BRDF in a scene with "
                                         "global_illumination (path tracing takes diffuse, "
                                         "glossy, measured and emission)"));
        }
    }
    if (scene.global_illumination && scene.ambient_light) {
        throw SceneError(root.ctx().file, "/ambient_light",
                         "no ambient_light with global_illumination (paths compute the "
                         "indirect light it stands in for)");
    }
}

// A scene with meta.measured_twin: its twin replaces every glossy lobe with the MERL table of it,
// so there must be one, and each must be isotropic (MERL's coordinates hold isotropic BRDFs).
void require_measured_twin_compatible(const Node& root, const Scene& scene) {
    if (!scene.meta.measured_twin) return;
    const std::string pointer = "/meta/measured_twin";
    bool any = false;
    for (const Material& m : scene.materials) {
        const std::string where = "/materials/" + escape_pointer_token(m.name);
        if (m.measured) {
            throw SceneError(root.ctx().file, where + "/measured",
                             "no measured lobe in a scene with meta.measured_twin (its twin "
                             "measures the glossy lobes)");
        }
        if (!m.glossy) continue;
        any = true;
        if (m.glossy->alpha_x != m.glossy->alpha_y) {
            throw SceneError(root.ctx().file, where + "/glossy",
                             "an isotropic lobe (alpha_x = alpha_y) in a scene with "
                             "meta.measured_twin (its twin reads a MERL table of it)");
        }
    }
    if (!any) {
        throw SceneError(root.ctx().file, pointer,
                         "a glossy lobe in the scene for meta.measured_twin to tabulate");
    }
}

// What an environment scene cannot have: transmission and Fresnel mirrors follow POV-Ray's
// recursive model (engine/transparency.h), and no reference renderer makes them under an
// environment: POV-Ray has no environment light, and Cycles' Glass, Refraction and Fresnel
// closures are sampled, not that model (docs/blender-mapping.md §3). Perfect mirrors are
// modelled: their reflected rays see the map.
void require_environment_compatible(const Node& root, const Scene& scene) {
    if (!scene.environment) return;
    for (const Material& m : scene.materials) {
        const char* term = m.transmission     ? "transmission"
                           : m.fresnel_mirror ? "fresnel_mirror"
                                              : nullptr;
        if (term) {
            throw SceneError(root.ctx().file,
                             "/materials/" + escape_pointer_token(m.name) + "/" + term,
                             "no transmission or Fresnel mirror in a scene with an environment "
                             "(no reference renderer makes the pair: POV-Ray has no environment "
                             "light, Cycles' glass closures are not POV-Ray's transparency model)");
        }
    }
    if (scene.environment->visible_to_camera && scene.background) {
        throw SceneError(root.ctx().file, "/background",
                         "no background where the environment is visible to the camera (every "
                         "ray that misses sees the environment)");
    }
}

// Pairs the engine renders that no reference renderer can make, so that nothing would validate
// them (docs/coverage.md, "Interacting pairs"): POV-Ray has no path tracing and no environment
// light (its radiosity is an approximation), and the Blender exporter refuses what Cycles renders
// otherwise (docs/blender-mapping.md). Each is refused at the key that makes the pair.
constexpr const char* kNoReference = " has no reference renderer: ";
constexpr const char* kSeeCoverage = "; see docs/coverage.md";
constexpr const char* kNoPovrayGi =
    "POV-Ray has no path tracing (its radiosity is an approximation)";
constexpr const char* kNoPovrayEnvironment =
    "POV-Ray has no environment light (it lights by an image only through radiosity, an "
    "approximation)";

[[noreturn]] void refuse_unreferenced(const Node& key, const std::string& what,
                                      const std::string& why) {
    key.fail_here("got " + describe_json(key.raw()) + ": " + what + kNoReference + why +
                  kSeeCoverage);
}

void require_reference_renderer(const Node& root, const Scene& scene) {
    const bool gi = scene.global_illumination.has_value();
    const bool environment = scene.environment.has_value();
    bool any_mirror = false;
    for (const Material& m : scene.materials) {
        const Node material = root["materials"][m.name];
        any_mirror = any_mirror || m.mirror.has_value();
        if (m.glossy && m.glossy->model == GlossyModel::kWard && (gi || environment)) {
            refuse_unreferenced(
                material["glossy"]["model"],
                gi ? "a Ward lobe with global_illumination" : "a Ward lobe under an environment",
                std::string(gi ? kNoPovrayGi : kNoPovrayEnvironment) +
                    " and Cycles has no Ward BSDF");
        }
        if (m.measured && (gi || environment)) {
            refuse_unreferenced(material["measured"],
                                gi ? "a measured BRDF with global_illumination"
                                   : "a measured BRDF under an environment",
                                std::string(gi ? kNoPovrayGi : kNoPovrayEnvironment) +
                                    " and Cycles 3.4 has no tabulated BSDF");
        }
        if (m.highlight && environment) {
            refuse_unreferenced(material["highlight"]["model"],
                                "a Phong or Blinn-Phong highlight under an environment",
                                std::string(kNoPovrayEnvironment) +
                                    " and Cycles has micro-facet lobes, not the highlight");
        }
    }
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& l = scene.lights[i];
        const Node type = root["lights"].array()[i]["type"];
        if (gi && std::holds_alternative<GridAreaLight>(l.kind)) {
            refuse_unreferenced(type, "a grid area light with global_illumination",
                                std::string(kNoPovrayGi) +
                                    " and Cycles has no POV-Ray grid area light (rect_area is "
                                    "the area light Cycles makes)");
        }
        if (any_mirror && is_sampled_light(l)) {
            refuse_unreferenced(type, "a rect_area or light_field light with a mirror",
                                "POV-Ray has grid area lights only and Cycles shows the emitter "
                                "in the mirror, the engine does not");
        }
    }
}

template <typename T>
void require_unique_names(const Node& list, const std::vector<T>& items) {
    std::set<std::string> seen;
    for (std::size_t i = 0; i < items.size(); ++i) {
        if (!seen.insert(items[i].name).second) {
            list.array()[i]["name"].fail("a name not used by another entry");
        }
    }
}

}  // namespace

Scene parse_scene(std::string_view text, const std::filesystem::path& file,
                  const LoadOptions& options) {
    Context ctx{file.string(), file.parent_path(), options, {}};
    if (ctx.dir.empty()) ctx.dir = ".";
    ctx.inputs_hash.add(text);
    ctx.inputs_hash.add(std::string_view("\0", 1));
    const json doc = parse_json_document(text, ctx.file);

    const Node root(doc, "", ctx);
    root.object({"$schema", "crosscheck_scene", "meta", "image", "camera", "ambient_light",
                 "background", "environment", "global_illumination", "max_trace_level", "lights",
                 "materials", "objects"});
    const Node version = root["crosscheck_scene"];
    if (!version.raw().is_number_integer() || version.raw().get<long long>() < 1 ||
        version.raw().get<long long>() > kSceneFormatVersion) {
        version.fail("scene format version 1, 2, 3 or " + std::to_string(kSceneFormatVersion));
    }
    ctx.version = static_cast<int>(version.raw().get<long long>());
    if (auto s = root.optional("$schema")) s->string();

    Scene scene;
    scene.source = file;
    if (auto meta = root.optional("meta")) {
        meta->object({"description", "tolerance", "references", "measured_twin", "setting_reason"});
        scene.meta.description = (*meta)["description"].string();
        if (auto r = meta->optional("setting_reason")) {
            scene.meta.setting_reason = r->non_empty_string();
        }
        if (auto t = meta->optional("tolerance")) {
            scene.meta.tolerance = parse_tolerance(*t);
            scene.meta.references = parse_references((*meta)["references"]);
        } else if (auto r = meta->optional("references")) {
            (*meta)["tolerance"];  // throws: a compared scene states its tolerance
        }
        if (auto twin = meta->optional("measured_twin")) {
            require_version(*twin, 4);
            twin->object({"lookup"});
            scene.meta.measured_twin = parse_measured_lookup((*twin)["lookup"]);
            if (!scene.meta.tolerance) {
                (*meta)["tolerance"];  // throws: the twin is compared under the tolerance
            }
        }
    }
    scene.image = parse_image(root["image"]);
    scene.camera = parse_camera(root["camera"]);
    if (auto a = root.optional("ambient_light")) scene.ambient_light = a->rgb();
    if (auto b = root.optional("background")) scene.background = b->rgb();
    if (auto e = root.optional("environment")) scene.environment = parse_environment(*e);
    if (auto g = root.optional("global_illumination")) {
        scene.global_illumination = parse_global_illumination(*g);
    }

    const Node lights = root["lights"];
    for (const Node& l : lights.array()) scene.lights.push_back(parse_light(l));
    require_unique_names(lights, scene.lights);
    if (scene.environment) {
        for (std::size_t i = 0; i < scene.lights.size(); ++i) {
            if (scene.lights[i].name == Environment::kLightName) {
                lights.array()[i]["name"].fail(
                    "a name other than \"environment\" (in a scene with an environment, the "
                    "environment's name as a light)");
            }
        }
    }

    const Node materials = root["materials"];
    std::map<std::string, int> material_index;
    if (!materials.raw().is_object()) materials.fail("an object mapping names to materials");
    for (const auto& [name, value] : materials.raw().items()) {
        if (name.empty()) {
            throw SceneError(ctx.file, materials.path() + "/", "a material name must not be empty");
        }
        const Node m(value, materials.path() + "/" + escape_pointer_token(name), ctx);
        material_index[name] = static_cast<int>(scene.materials.size());
        scene.materials.push_back(parse_material(name, m));
    }

    const Node objects = root["objects"];
    for (const Node& o : objects.array(1)) scene.objects.push_back(parse_object(o, material_index));
    require_unique_names(objects, scene.objects);

    // Consistency: a scene states what it uses, and uses what it states.
    const bool any_mirror = std::any_of(
        scene.materials.begin(), scene.materials.end(),
        [](const Material& m) { return m.mirror || m.fresnel_mirror || m.transmission; });
    if (auto mtl = root.optional("max_trace_level")) {
        scene.max_trace_level = mtl->integer(1, 256);
    } else if (any_mirror) {
        root["max_trace_level"];  // throws: a mirror or transmission needs a stated trace depth
    }
    require_interiors(objects, scene);
    require_measured_twin_compatible(root, scene);
    require_environment_compatible(root, scene);
    require_global_illumination_compatible(root, scene);
    require_reference_renderer(root, scene);
    for (std::size_t i = 0; i < scene.materials.size(); ++i) {
        if (scene.materials[i].ambient && !scene.ambient_light) {
            throw SceneError(
                ctx.file,
                "/materials/" + escape_pointer_token(scene.materials[i].name) + "/ambient",
                "the material uses ambient but the scene has no \"ambient_light\"");
        }
    }
    require_within_ray_budget(scene, scene.image.supersampling);
    scene.source_sha256 = ctx.inputs_hash.hex();
    return scene;
}

Scene load_scene(const std::filesystem::path& file, const LoadOptions& options) {
    std::string text;
    try {
        text = read_file_bytes(file);
    } catch (const NotRegularFile& e) {
        throw SceneError(file.string(), "", "cannot read the scene file: " + std::string(e.what()));
    } catch (const std::exception& e) {
        throw SceneError(file.string(), "", "cannot read the scene file");
    }
    return parse_scene(text, file, options);
}

}  // namespace cc
