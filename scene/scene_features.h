// The features of the scene format a validated scene uses, and the interacting pairs of them it
// has: what docs/coverage.md tabulates (each feature and pair with how it is validated), and
// what a harness asks of a scene ("does it use a Phong highlight?") without walking the model.
//
// Every feature and pair has a stable text id ("lobe.ggx", "gi+lobe.ggx"): documents, manifests
// and test names use the ids, never the enum's numbers, so a feature added later takes the next
// enumerator without renumbering anything written down.
#pragma once

#include <bitset>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "scene/scene.h"

namespace cc {

enum class Feature {
    // camera and image (§5, §6)
    kCameraPerspective,
    kCameraOrthographic,
    kSupersampling,  // image.supersampling > 1
    // scene-wide terms (§7, §8, §8b, §8c, §9)
    kAmbient,     // a material's ambient under the scene's ambient_light
    kBackground,  // a background colour other than black
    kEnvironment,
    kEnvironmentImportance,  // environment.sampling "importance"
    kEnvironmentBsdf,        // environment.sampling "bsdf"
    kEnvironmentHidden,      // environment.visible_to_camera false
    kGlobalIllumination,
    kEmission,
    // lights (§10)
    kLightPoint,
    kLightSpot,
    kLightDirectional,
    kLightGridArea,
    kLightRectArea,
    kLightField,
    kLightFieldDirectional,  // a light field whose radiance differs between directions of a cell
    kFalloffNone,
    kFalloffInverseSquare,
    kFalloffPovrayFade,
    kSpotPovray,
    kSpotBlender,
    kShadowsOn,
    kShadowsOff,
    // material terms and lobes (§11)
    kDiffuse,
    kPhong,
    kBlinnPhong,
    kHighlightTimesNDotL,
    kGgx,
    kBeckmann,
    kAshikhminShirley,
    kWard,
    kGlossyAnisotropic,  // a glossy lobe with alpha_x ≠ alpha_y
    kMeasured,           // a measured lobe, either lookup
    kMeasuredNearest,
    kMeasuredTrilinear,
    kMeasuredTwin,  // meta.measured_twin
    kMirror,
    // transparency (§11.6, §11.7, §12.6)
    kTransparency,  // any material with transmission or a Fresnel mirror
    kTransmissionFilter,
    kTransmissionTransmit,
    kConserveEnergy,
    kFresnelMirror,
    kRefraction,  // an interior of ior ≠ 1
    kFadeRational,
    kFadeExponential,  // fade.power ≥ 1000
    // shapes (§12)
    kSphere,
    kPlane,
    kMeshInline,
    kMeshObj,
    kMeshGlb,
    kMeshSmooth,  // a mesh with vertex normals
};

inline constexpr std::size_t kFeatureCount = static_cast<std::size_t>(Feature::kMeshSmooth) + 1;

struct FeatureInfo {
    Feature feature;
    std::string_view id;       // stable: "lobe.ggx"
    std::string_view title;    // for documents: "GGX lobe"
    std::string_view section;  // docs/scene-format.md's anchor, without '#'
};

// Every feature, in enumerator order.
std::span<const FeatureInfo> feature_table();
const FeatureInfo& feature_info(Feature feature);
std::optional<Feature> feature_by_id(std::string_view id);

class FeatureSet {
  public:
    bool has(Feature f) const { return bits_[static_cast<std::size_t>(f)]; }
    void add(Feature f) { bits_.set(static_cast<std::size_t>(f)); }
    bool empty() const { return bits_.none(); }
    // In enumerator order.
    std::vector<Feature> list() const;
    bool operator==(const FeatureSet&) const = default;

  private:
    std::bitset<kFeatureCount> bits_;
};

// The features the scene uses. A feature is used when the scene states it and it can change a
// pixel: a material counts only when an object has it, a light of intensity 0 still counts.
FeatureSet scene_features(const Scene& scene);

// Two features whose code paths meet: a scene with both runs code that neither runs alone (a
// shadow ray through a transmitting object, a path bounce off a GGX lobe). kScene: both anywhere
// in the scene; kObject: both on one object (its shape and its material's terms).
enum class PairScope { kScene, kObject };

struct FeaturePair {
    Feature first, second;
    PairScope scope;
    std::string_view why;  // what the two share, for documents
};

// "first+second", from the features' ids: "gi+lobe.ggx".
std::string pair_id(const FeaturePair& pair);

// Every interacting pair the format defines, whether the loader accepts it or not.
std::span<const FeaturePair> interacting_pairs();
std::optional<FeaturePair> pair_by_id(std::string_view id);

// The interacting pairs the scene has, in interacting_pairs() order.
std::vector<FeaturePair> scene_pairs(const Scene& scene);

}  // namespace cc
