// Error attribution: which shading term and which light carry a difference between the engine
// (or a renderer under test) and a reference. Both render the variant scenes of
// harness/attribution/variants.h, one light at a time and one term at a time; the local model is
// linear in the lights and a sum of its terms, so the parts' differences add up to the whole
// difference (the lecture's linearity, I(a + b) = I(a) + I(b)). A sampled reference is attributed
// by the z-test of each variant instead (harness/attribution/statistical_attribution.h).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "engine/integrator.h"
#include "harness/attribution/variants.h"
#include "image/image.h"
#include "scene/scene.h"

namespace cc {

struct Share {
    // "light 'key'", "ambient", "background", "the environment", "diffuse", "highlight" (Phong
    // and Blinn–Phong highlights, glossy and measured lobes: kTermGlossy), "mirror",
    // "transmission"
    std::string part;
    // Fraction, over the parts of its kind, of Σ max(0, |engine − reference| − noise): the
    // reference's encoding noise is no one's share. Of a statistical attribution: of Σ |z|.
    double share = 0;
    double max_error = 0;
    double z = 0;  // a statistical attribution's global z-score of the part's variant
    long long failing_pixels = 0;  // and its pixels that fail the per-pixel test
};

struct Attribution {
    std::vector<Share> by_light;  // each light, plus "ambient", "background", "the environment"
    std::vector<Share> by_term;   // ambient, diffuse, highlight, mirror, transmission, background
    // Per light whose shadow toggle was rendered: the share of that light's difference its
    // shadows carry, |shadows| / (|shadows| + |the light with its shadows flipped|) in excess
    // sums, where shadows = (stated − flipped) of the renderer − the same of the reference.
    std::vector<Share> shadows;
    bool statistical = false;  // shares from the variants' z-scores
    // "highlight of light 'blue' (93% of the difference by term, 97% by light)"; a term that
    // belongs to no light is named alone: "mirror (80% of the difference by term)"; a light
    // whose shadows carry most of its difference: "shadows of light 'sun' (100% of the light's
    // difference, 100% of the difference by light)"; statistical: "diffuse of light 'panel'
    // (z = 41.3, 2009 pixels failing by term; z = 41.3, 2009 by light: the variants' z-tests)",
    // the parts ranked by the global |z| of their variant.
    std::string summary() const;
};

// Each share divided by their sum, largest first.
void normalise_shares(std::vector<Share>& shares);

// The fraction of a light's difference above which its shadows are named.
inline constexpr double kShadowsCarry = 0.5;

// "mirror", "transmission": what the mirrors or the transmitting surfaces add, whichever light's
// (or the ambient's) light they carry.
bool belongs_to_no_light(const std::string& term);

// Renders the variant scenes, in order, in one call: with the reference renderer (one Blender
// process for all; POV-Ray processes in parallel), or with the renderer under test.
using VariantRender = std::function<std::vector<Image>(const std::vector<const Scene*>&)>;
using ReferenceRender = VariantRender;

// How many variant scenes attribution renders for `scene`: one a light and one a light whose
// shadow toggle is reproducible, one for each of ambient and background by light and by term, one
// for the environment, diffuse and highlight, and with mirrors or transmission the scene and up to
// two opaque variants: at most twice the lights + 10.
std::size_t attribution_runs(const Scene& scene, const Reproducible& reproducible = {});

// `under_test` renders the variants as the renderer under test does; `noise` is the per-channel
// difference attributed to no one (a step of the reference's encoding).
Attribution attribute(const Scene& scene, const VariantRender& under_test,
                      const ReferenceRender& reference, double noise,
                      const Reproducible& reproducible = {});

// The engine under test, with these options (a deliberate fault included).
Attribution attribute(const Scene& scene, const RenderOptions& engine,
                      const ReferenceRender& reference, double noise,
                      const Reproducible& reproducible = {});

}  // namespace cc
