#include "scene/scene_features.h"

#include <algorithm>
#include <array>
#include <type_traits>

#include "core/visit.h"

namespace cc {
// Named, not anonymous: a unity build may join this file with others of the same helpers.
namespace scene_features_impl {

using F = Feature;

constexpr std::array<FeatureInfo, kFeatureCount> kFeatures = {{
    {F::kCameraPerspective, "camera.perspective", "perspective camera", "6-camera"},
    {F::kCameraOrthographic, "camera.orthographic", "orthographic camera", "6-camera"},
    {F::kSupersampling, "image.supersampling", "supersampling (N×N rays per pixel)", "5-image"},
    {F::kAmbient, "term.ambient", "ambient term", "7-ambient_light"},
    {F::kBackground, "background", "background colour (not black)", "8-background"},
    {F::kEnvironment, "environment", "environment light", "8b-environment"},
    {F::kEnvironmentImportance, "environment.importance", "environment, importance sampling",
     "8b-environment"},
    {F::kEnvironmentBsdf, "environment.bsdf", "environment, BSDF sampling", "8b-environment"},
    {F::kEnvironmentHidden, "environment.hidden", "environment hidden from the camera",
     "8b-environment"},
    {F::kGlobalIllumination, "gi", "global illumination (paths)", "8c-global_illumination"},
    {F::kEmission, "term.emission", "emission", "8c-global_illumination"},
    {F::kLightPoint, "light.point", "point light", "101-point"},
    {F::kLightSpot, "light.spot", "spot light", "102-spot"},
    {F::kLightDirectional, "light.directional", "directional light", "103-directional"},
    {F::kLightGridArea, "light.grid_area", "grid area light", "104-grid_area"},
    {F::kLightRectArea, "light.rect_area", "rectangular area light", "104b-rect_area"},
    {F::kLightField, "light.light_field", "light field", "104c-light_field"},
    {F::kLightFieldDirectional, "light_field.directional", "light field varying with direction",
     "104c-light_field"},
    {F::kFalloffNone, "falloff.none", "no fall-off", "105-falloff"},
    {F::kFalloffInverseSquare, "falloff.inverse_square", "inverse-square fall-off", "105-falloff"},
    {F::kFalloffPovrayFade, "falloff.povray_fade", "POV-Ray fade fall-off", "105-falloff"},
    {F::kSpotPovray, "spot.povray", "POV-Ray spot profile", "102-spot"},
    {F::kSpotBlender, "spot.blender", "Blender spot profile", "102-spot"},
    {F::kShadowsOn, "shadows.on", "a light casting shadows", "106-shadow-rays-and-visibility"},
    {F::kShadowsOff, "shadows.off", "a light without shadows", "106-shadow-rays-and-visibility"},
    {F::kDiffuse, "term.diffuse", "Lambert diffuse", "113-diffuse"},
    {F::kPhong, "lobe.phong", "Phong highlight", "114-highlight-phong-and-blinnphong"},
    {F::kBlinnPhong, "lobe.blinn_phong", "Blinn–Phong highlight",
     "114-highlight-phong-and-blinnphong"},
    {F::kHighlightTimesNDotL, "highlight.times_n_dot_l", "highlight times ⟨N·L⟩",
     "114-highlight-phong-and-blinnphong"},
    {F::kGgx, "lobe.ggx", "GGX lobe", "114b-glossy-micro-facet-lobes-and-ward"},
    {F::kBeckmann, "lobe.beckmann", "Beckmann lobe", "114b-glossy-micro-facet-lobes-and-ward"},
    {F::kAshikhminShirley, "lobe.ashikhmin_shirley", "Ashikhmin–Shirley lobe",
     "114b-glossy-micro-facet-lobes-and-ward"},
    {F::kWard, "lobe.ward", "Ward lobe", "114b-glossy-micro-facet-lobes-and-ward"},
    {F::kGlossyAnisotropic, "glossy.anisotropic", "anisotropic glossy lobe (alpha_x ≠ alpha_y)",
     "114b-glossy-micro-facet-lobes-and-ward"},
    {F::kMeasured, "lobe.measured", "measured BRDF (MERL table)",
     "114c-measured-isotropic-brdf-merl-tables"},
    {F::kMeasuredNearest, "measured.nearest", "measured BRDF, nearest lookup",
     "114c-measured-isotropic-brdf-merl-tables"},
    {F::kMeasuredTrilinear, "measured.trilinear", "measured BRDF, trilinear lookup",
     "114c-measured-isotropic-brdf-merl-tables"},
    {F::kMeasuredTwin, "meta.measured_twin", "measured twin of a glossy scene", "4-meta"},
    {F::kMirror, "term.mirror", "mirror", "115-mirror"},
    {F::kTransparency, "transparency", "transmission or Fresnel mirror",
     "116-transmission-filter-and-transmit"},
    {F::kTransmissionFilter, "transmission.filter", "transmission: filter",
     "116-transmission-filter-and-transmit"},
    {F::kTransmissionTransmit, "transmission.transmit", "transmission: transmit",
     "116-transmission-filter-and-transmit"},
    {F::kConserveEnergy, "transmission.conserve_energy", "transmission: conserve_energy",
     "116-transmission-filter-and-transmit"},
    {F::kFresnelMirror, "fresnel_mirror", "Fresnel mirror", "117-fresnel-mirror"},
    {F::kRefraction, "interior.refraction", "refraction (interior ior ≠ 1)",
     "126-interior-index-of-refraction-and-fade"},
    {F::kFadeRational, "interior.fade.rational", "interior fade, rational law",
     "126-interior-index-of-refraction-and-fade"},
    {F::kFadeExponential, "interior.fade.exponential", "interior fade, exponential law",
     "126-interior-index-of-refraction-and-fade"},
    {F::kSphere, "shape.sphere", "sphere", "122-sphere"},
    {F::kPlane, "shape.plane", "plane", "123-plane"},
    {F::kMeshInline, "mesh.inline", "inline mesh", "124-mesh"},
    {F::kMeshObj, "mesh.obj", "OBJ mesh file", "124-mesh"},
    {F::kMeshGlb, "mesh.glb", "binary glTF mesh file", "124-mesh"},
    {F::kMeshSmooth, "mesh.smooth", "smooth mesh (vertex normals)", "124-mesh"},
}};

constexpr bool table_in_enum_order() {
    for (std::size_t i = 0; i < kFeatures.size(); ++i) {
        if (static_cast<std::size_t>(kFeatures[i].feature) != i) return false;
    }
    return true;
}
static_assert(table_in_enum_order(), "kFeatures lists every Feature once, in enumerator order");

using S = PairScope;

constexpr const char* kPathBounce = "paths continue from the lobe, sampled and weighted by it";
constexpr const char* kEnvShade = "the map's directions are shaded by the lobe, weighted by MIS";
constexpr const char* kNee = "each path vertex estimates the light by next-event estimation";
constexpr const char* kAreaThrough =
    "an area light's shadow rays pass through transmitting objects";
constexpr const char* kInterior = "the object's surfaces enter and leave its interior";

constexpr FeaturePair kPairs[] = {
    {F::kShadowsOn, F::kTransparency, S::kScene,
     "shadow rays pass through transmitting objects, filtered"},
    {F::kLightGridArea, F::kTransparency, S::kScene, kAreaThrough},
    {F::kLightRectArea, F::kTransparency, S::kScene, kAreaThrough},
    {F::kLightField, F::kTransparency, S::kScene, kAreaThrough},
    {F::kCameraOrthographic, F::kTransparency, S::kScene,
     "camera rays start inside the interiors around the image plane"},
    {F::kSphere, F::kTransparency, S::kObject, kInterior},
    {F::kPlane, F::kTransparency, S::kObject, "a plane's interior is a half-space"},
    {F::kMeshInline, F::kTransparency, S::kObject, kInterior},
    {F::kMeshObj, F::kTransparency, S::kObject, kInterior},
    {F::kMeshGlb, F::kTransparency, S::kObject, kInterior},
    {F::kGlobalIllumination, F::kDiffuse, S::kScene, kPathBounce},
    {F::kGlobalIllumination, F::kPhong, S::kScene, kPathBounce},
    {F::kGlobalIllumination, F::kBlinnPhong, S::kScene, kPathBounce},
    {F::kGlobalIllumination, F::kGgx, S::kScene, kPathBounce},
    {F::kGlobalIllumination, F::kBeckmann, S::kScene, kPathBounce},
    {F::kGlobalIllumination, F::kAshikhminShirley, S::kScene, kPathBounce},
    {F::kGlobalIllumination, F::kWard, S::kScene, kPathBounce},
    {F::kGlobalIllumination, F::kMeasured, S::kScene, kPathBounce},
    {F::kGlobalIllumination, F::kMirror, S::kScene, kPathBounce},
    {F::kGlobalIllumination, F::kTransparency, S::kScene, kPathBounce},
    {F::kGlobalIllumination, F::kAmbient, S::kScene,
     "ambient stands in for the indirect light paths compute"},
    {F::kGlobalIllumination, F::kBackground, S::kScene,
     "a path that leaves the scene sees the background, which lights it"},
    {F::kGlobalIllumination, F::kLightPoint, S::kScene, kNee},
    {F::kGlobalIllumination, F::kLightSpot, S::kScene, kNee},
    {F::kGlobalIllumination, F::kLightDirectional, S::kScene, kNee},
    {F::kGlobalIllumination, F::kLightGridArea, S::kScene, kNee},
    {F::kGlobalIllumination, F::kLightRectArea, S::kScene, kNee},
    {F::kGlobalIllumination, F::kLightField, S::kScene, kNee},
    {F::kEnvironment, F::kGlobalIllumination, S::kScene,
     "paths that leave the scene see the map; each vertex samples it"},
    {F::kEnvironment, F::kDiffuse, S::kScene, kEnvShade},
    {F::kEnvironment, F::kPhong, S::kScene, kEnvShade},
    {F::kEnvironment, F::kBlinnPhong, S::kScene, kEnvShade},
    {F::kEnvironment, F::kGgx, S::kScene, kEnvShade},
    {F::kEnvironment, F::kBeckmann, S::kScene, kEnvShade},
    {F::kEnvironment, F::kAshikhminShirley, S::kScene, kEnvShade},
    {F::kEnvironment, F::kWard, S::kScene, kEnvShade},
    {F::kEnvironment, F::kMeasured, S::kScene, kEnvShade},
    {F::kEnvironment, F::kMirror, S::kScene, "a reflected ray that misses sees the map"},
    {F::kEnvironment, F::kTransparency, S::kScene, "a transmitted ray that misses sees the map"},
    {F::kMirror, F::kLightGridArea, S::kScene, "reflected rays are shaded by the area light"},
    {F::kMirror, F::kLightRectArea, S::kScene,
     "reflected rays are shaded by the area light (the emitter itself is not seen)"},
    {F::kMirror, F::kLightField, S::kScene,
     "reflected rays are shaded by the light field (the emitter itself is not seen)"},
    {F::kMirror, F::kPhong, S::kScene, "reflected rays shade highlights"},
    {F::kMirror, F::kTransparency, S::kScene, "reflected and transmitted rays share the depth"},
    {F::kFresnelMirror, F::kRefraction, S::kObject,
     "the Fresnel factor takes the interior's index"},
    {F::kShadowsOn, F::kLightGridArea, S::kScene,
     "a grid's shadow rays are averaged with POV-Ray's weights"},
};

bool varies_over_direction(const LightFieldTable& t) {
    for (int iv = 0; iv < t.v_cells; ++iv) {
        for (int iu = 0; iu < t.u_cells; ++iu) {
            const Rgb& first = t.at(iu, iv, 0, 0);
            for (int it = 0; it < t.theta_cells; ++it) {
                for (int ip = 0; ip < t.phi_cells; ++ip) {
                    const Rgb& c = t.at(iu, iv, it, ip);
                    if (!(c == first)) return true;
                }
            }
        }
    }
    return false;
}

void add_falloff(const Falloff& f, FeatureSet& s) {
    std::visit(Visit{[&](const NoFalloff&) { s.add(F::kFalloffNone); },
                     [&](const InverseSquareFalloff&) { s.add(F::kFalloffInverseSquare); },
                     [&](const PovrayFade&) { s.add(F::kFalloffPovrayFade); }},
               f);
}

void add_light(const Light& l, FeatureSet& s) {
    s.add(l.shadows ? F::kShadowsOn : F::kShadowsOff);
    std::visit(Visit{[&](const PointLight& k) {
                         s.add(F::kLightPoint);
                         add_falloff(k.falloff, s);
                     },
                     [&](const SpotLight& k) {
                         s.add(F::kLightSpot);
                         add_falloff(k.falloff, s);
                         s.add(std::holds_alternative<PovraySpotProfile>(k.profile)
                                   ? F::kSpotPovray
                                   : F::kSpotBlender);
                     },
                     [&](const DirectionalLight&) { s.add(F::kLightDirectional); },
                     [&](const GridAreaLight& k) {
                         s.add(F::kLightGridArea);
                         add_falloff(k.falloff, s);
                     },
                     [&](const RectAreaLight&) { s.add(F::kLightRectArea); },
                     [&](const LightFieldLight& k) {
                         s.add(F::kLightField);
                         if (varies_over_direction(k.table)) s.add(F::kLightFieldDirectional);
                     }},
               l.kind);
}

void add_material(const Material& m, FeatureSet& s) {
    if (m.ambient) s.add(F::kAmbient);
    if (m.diffuse) s.add(F::kDiffuse);
    if (m.highlight) {
        s.add(m.highlight->model == HighlightModel::kPhong ? F::kPhong : F::kBlinnPhong);
        if (m.highlight->times_n_dot_l) s.add(F::kHighlightTimesNDotL);
    }
    if (m.glossy) {
        switch (m.glossy->model) {
            case GlossyModel::kGgx:
                s.add(F::kGgx);
                break;
            case GlossyModel::kBeckmann:
                s.add(F::kBeckmann);
                break;
            case GlossyModel::kAshikhminShirley:
                s.add(F::kAshikhminShirley);
                break;
            case GlossyModel::kWard:
                s.add(F::kWard);
                break;
        }
        if (m.glossy->alpha_x != m.glossy->alpha_y) s.add(F::kGlossyAnisotropic);
    }
    if (m.measured) {
        s.add(F::kMeasured);
        s.add(m.measured->lookup == MeasuredLookup::kNearest ? F::kMeasuredNearest
                                                             : F::kMeasuredTrilinear);
    }
    if (m.mirror) s.add(F::kMirror);
    if (m.emission) s.add(F::kEmission);
    if (m.transmission || m.fresnel_mirror) s.add(F::kTransparency);
    if (m.transmission) {
        if (m.transmission->filter > 0) s.add(F::kTransmissionFilter);
        if (m.transmission->transmit > 0) s.add(F::kTransmissionTransmit);
        if (m.transmission->conserve_energy) s.add(F::kConserveEnergy);
    }
    if (m.fresnel_mirror) s.add(F::kFresnelMirror);
}

// The features of one object: its shape, its interior and its material's terms.
FeatureSet object_features(const Scene& scene, const Object& o) {
    FeatureSet s;
    std::visit(
        Visit{[&](const Sphere&) { s.add(F::kSphere); }, [&](const Plane&) { s.add(F::kPlane); },
              [&](const TriangleMesh& m) {
                  switch (m.source) {
                      case MeshSource::kInline:
                          s.add(F::kMeshInline);
                          break;
                      case MeshSource::kObj:
                          s.add(F::kMeshObj);
                          break;
                      case MeshSource::kGlb:
                          s.add(F::kMeshGlb);
                          break;
                  }
                  if (!m.normals.empty()) s.add(F::kMeshSmooth);
              }},
        o.shape);
    if (o.interior) {
        if (o.interior->ior != 1) s.add(F::kRefraction);
        if (const auto& fade = o.interior->fade) {
            s.add(fade->power >= 1000 ? F::kFadeExponential : F::kFadeRational);
        }
    }
    add_material(scene.materials[static_cast<std::size_t>(o.material)], s);
    return s;
}

FeatureSet& operator|=(FeatureSet& a, const FeatureSet& b) {
    for (Feature f : b.list()) a.add(f);
    return a;
}

bool has_both(const FeatureSet& s, const FeaturePair& p) {
    return s.has(p.first) && s.has(p.second);
}

}  // namespace scene_features_impl

using namespace scene_features_impl;

std::span<const FeatureInfo> feature_table() {
    return kFeatures;
}

const FeatureInfo& feature_info(Feature feature) {
    return kFeatures[static_cast<std::size_t>(feature)];
}

std::optional<Feature> feature_by_id(std::string_view id) {
    for (const FeatureInfo& f : kFeatures) {
        if (f.id == id) return f.feature;
    }
    return std::nullopt;
}

std::vector<Feature> FeatureSet::list() const {
    std::vector<Feature> out;
    for (std::size_t i = 0; i < kFeatureCount; ++i) {
        if (bits_[i]) out.push_back(static_cast<Feature>(i));
    }
    return out;
}

FeatureSet scene_features(const Scene& scene) {
    FeatureSet s;
    s.add(std::holds_alternative<PerspectiveCamera>(scene.camera) ? F::kCameraPerspective
                                                                  : F::kCameraOrthographic);
    if (scene.image.supersampling > 1) s.add(F::kSupersampling);
    if (scene.background && !scene.background->is_black()) s.add(F::kBackground);
    if (const auto& e = scene.environment) {
        s.add(F::kEnvironment);
        s.add(e->sampling == EnvironmentSampling::kImportance ? F::kEnvironmentImportance
                                                              : F::kEnvironmentBsdf);
        if (!e->visible_to_camera) s.add(F::kEnvironmentHidden);
    }
    if (scene.global_illumination) s.add(F::kGlobalIllumination);
    if (scene.meta.measured_twin) s.add(F::kMeasuredTwin);
    for (const Light& l : scene.lights) add_light(l, s);
    for (const Object& o : scene.objects) s |= object_features(scene, o);
    return s;
}

std::string pair_id(const FeaturePair& pair) {
    return std::string(feature_info(pair.first).id) + "+" +
           std::string(feature_info(pair.second).id);
}

std::span<const FeaturePair> interacting_pairs() {
    return kPairs;
}

std::optional<FeaturePair> pair_by_id(std::string_view id) {
    for (const FeaturePair& p : kPairs) {
        if (pair_id(p) == id) return p;
    }
    return std::nullopt;
}

std::vector<FeaturePair> scene_pairs(const Scene& scene) {
    const FeatureSet all = scene_features(scene);
    std::vector<FeatureSet> objects;
    for (const Object& o : scene.objects) objects.push_back(object_features(scene, o));
    std::vector<FeaturePair> out;
    for (const FeaturePair& p : kPairs) {
        const bool present = p.scope == PairScope::kScene
                                 ? has_both(all, p)
                                 : std::any_of(objects.begin(), objects.end(),
                                               [&](const FeatureSet& s) { return has_both(s, p); });
        if (present) out.push_back(p);
    }
    return out;
}

}  // namespace cc
