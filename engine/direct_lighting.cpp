#include "engine/direct_lighting.h"

namespace cc {

Rgb DirectLighting::scaled(const Material& m, const Vec3& N, const Vec3& D, const Vec3& L,
                           const Rgb& I) const {
    Rgb c;
    for (unsigned term : {unsigned{kTermDiffuse}, unsigned{kTermHighlight}}) {
        if (!(terms_ & term)) continue;
        const double f = (fault_.term & term) ? fault_.factor : 1.0;
        c += direct_light(m, N, D, L, I, term) * f;
    }
    return c;
}

Rgb DirectLighting::behind(const Material& m, const Vec3& N, const LightArrival& a) const {
    if (fault_.kind != FaultInjection::Kind::kUnclampedNdotL || !m.diffuse ||
        !(terms_ & kTermDiffuse)) {
        return {};
    }
    return *m.diffuse * a.intensity * dot(N, a.to_light);
}

}  // namespace cc
