// Probe scenes: the smallest scene that uses a feature, or both features of a pair, made from
// one base scene both exporters accept (a shadowed inverse-square point light, two diffuse
// spheres, a landscape perspective camera). The loader says whether the format accepts it, and
// each exporter whether its renderer can reproduce it (UnsupportedFeature's message), so the
// coverage matrix takes both from the code itself, not from a table written beside it.
#pragma once

#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>

#include "harness/process/work_dir.h"
#include "scene/scene_features.h"

namespace cc {

// The files probes name, written once into a temporary folder: an environment map, OBJ and .glb
// meshes and a MERL table.
class ProbeFolder {
  public:
    ProbeFolder();
    const std::filesystem::path& path() const { return dir_.path(); }

  private:
    WorkDir dir_;
};

// The probe scene of a set of features, applied in order to the base scene. A pair of object
// scope lands on one object: shapes replace the shape of the base's "subject" sphere, and
// materials terms go to its material.
nlohmann::json probe_scene(std::span<const Feature> features);

struct ProbeOutcome {
    // Empty when the loader accepts the probe; else its message, from the JSON pointer on.
    std::string loader_refusal;
    // Per reference renderer ("povray", "blender"), its exporter's refusal; absent when it
    // exports the probe.
    std::map<std::string, std::string> exporter_refusals;
    FeatureSet features;  // of the loaded probe
    bool accepted() const { return loader_refusal.empty(); }
};

ProbeOutcome run_probe(const nlohmann::json& scene, const ProbeFolder& folder);

// The features' probes in each of their renderer-specific forms (a spot light with POV-Ray's and
// with Blender's profile), combined: accepted when a form is, a renderer's refusal only when it
// refuses every accepted form (the first form's message), the features those of the first
// accepted form.
ProbeOutcome probe_features(std::span<const Feature> features, const ProbeFolder& folder);

}  // namespace cc
