#include "autograder/reference/diamond_reference.h"

#include <algorithm>
#include <cmath>

#include "autograder/reference/picture_reference.h"
#include "framework/error.h"
#include "framework/mesh.h"
#include "framework/renderer.h"
#include "labs/04-diamond/stone.h"

namespace texmap {
namespace {

using glm::dmat4;
using glm::dvec3;
using glm::dvec4;

const dvec4 kBackground(0.2, 0.22, 0.28, 1.0);  // lab 3's MIRROR_BACKGROUND
const dvec4 kTrapped(0.45, 0.0, 0.05, 1.0);     // lab 4's TRAPPED_COLOR
// Below this |cos^2(theta')| the float shader may decide total internal
// reflection the other way: such pixels are masked.
const double kCriticalBand = 1e-5;

dvec3 unit(dvec3 v) {
    return v == dvec3(0) ? v : glm::normalize(v);
}

// The lecture's refraction (section 1.4), flipped to v's side; zero past
// the critical angle. `doubtful` near it.
dvec3 refracted(dvec3 v, dvec3 n, double ratio, bool& doubtful) {
    if (glm::dot(v, n) < 0) n = -n;
    dvec3 up = -ratio * (v - glm::dot(v, n) * n);
    double k = 1 - glm::dot(up, up);
    if (std::fabs(k) < kCriticalBand) doubtful = true;
    return k < 0 ? dvec3(0) : up - std::sqrt(k) * n;
}

// Schlick's approximation at the angle on the less dense side (the
// refracted one, from the dense side; 1 past the critical angle). c as the
// shader gets it, dot(n, v), a little below 0 at a coarse silhouette.
double schlick(double c, double ratio) {
    double r0 = (1 - ratio) / (1 + ratio);
    r0 *= r0;
    if (ratio > 1) {
        double sin2 = ratio * ratio * (1 - c * c);
        if (sin2 >= 1) return 1;
        c = std::sqrt(1 - sin2);
    }
    return r0 + (1 - r0) * std::pow(1 - c, 5);
}

// The exact reflectance for unpolarized light (the Fresnel equations); none
// at all where there is no surface (ratio 1), at every angle.
double fresnel(double c, double ratio) {
    if (ratio == 1) return 0;
    double sin2 = ratio * ratio * (1 - c * c);
    if (sin2 > 1) return 1;
    double ct = std::sqrt(1 - sin2);
    double rs = (ratio * c - ct) / (ratio * c + ct), rp = (c - ratio * ct) / (c + ratio * ct);
    return (rs * rs + rp * rp) / 2;
}

// A faceted stone's planes (n, h), n outward, from the mesh's flat normals.
std::vector<dvec4> facetsInDouble(const std::string& mesh) {
    MeshData m = makeMesh(mesh);
    std::vector<dvec4> out;
    for (size_t i = 0; i < m.indices.size(); i += 3) {
        dvec3 n(m.normals[m.indices[i]]);
        dvec4 plane(n, glm::dot(n, dvec3(m.positions[m.indices[i]])));
        bool known = false;
        for (const dvec4& f : out) known |= glm::length(f - plane) < 1e-5;
        if (!known) out.push_back(plane);
    }
    return out;
}

struct Stone {
    bool faceted = false;
    std::vector<dvec4> facets;
    int bounces = 0;
    const std::vector<PictureRef>* pictures = nullptr;

    // Where p + s d leaves the stone, and the outward normal there.
    double exit(dvec3 p, dvec3 d, dvec3& nOut, bool& doubtful) const {
        if (!faceted) {
            double a = glm::dot(d, d), b = glm::dot(p, d), c = glm::dot(p, p) - 1;
            double s = std::max((std::sqrt(std::max(b * b - a * c, 0.0)) - b) / a, 0.0);
            nOut = unit(p + s * d);
            return s;
        }
        double best = -1, second = -1;
        nOut = -d;
        for (const dvec4& f : facets) {
            dvec3 n(f);
            double towards = glm::dot(n, d);
            if (towards <= 0) continue;
            double s = std::max((f.w - glm::dot(n, p)) / towards, 0.0);
            if (best < 0 || s < best)
                second = best, best = s, nOut = n;
            else if (second < 0 || s < second)
                second = s;
        }
        // Two facets within rounding: the ray meets an edge.
        if (second >= 0 && second - best < 1e-5 * (1 + best)) doubtful = true;
        return std::max(best, 0.0);
    }

    // lab.frag's throughStone: in, out at the first exit inside the critical
    // angle, bouncing inside at most `bounces` times.
    // `taken`: the bounces before it left; `trapped`: it had not left.
    dvec4 through(dvec3 p, dvec3 n, dvec3 v, double eta, bool& doubtful, int& taken, bool& trapped) const {
        dvec3 d = refracted(v, n, 1 / eta, doubtful);
        if (d == dvec3(0)) return nearestPicture(*pictures, p, 2 * glm::dot(n, v) * n - v, kBackground, doubtful);
        for (int bounce = 0; bounce <= bounces; ++bounce) {
            dvec3 nOut;
            p += exit(p, d, nOut, doubtful) * d;
            dvec3 leaving = refracted(-d, nOut, eta, doubtful);
            if (leaving != dvec3(0)) {
                taken = std::max(taken, bounce);
                return nearestPicture(*pictures, p, leaving, kBackground, doubtful);
            }
            d = d - 2 * glm::dot(d, nOut) * nOut;
        }
        trapped = true;
        return kTrapped;
    }
};

}  // namespace

StoneCheck checkDiamondShading(const Scene& scene, const Lab& lab, ProgramCache& programs, int step,
                               StoneReference reference) {
    SceneRenderer renderer(scene, lab);
    if (step == 6) renderer.params()["diffGain"] = 1;
    const ReferenceSetup setup = setUpReference(renderer, programs, scene, step);
    const auto& params = renderer.params();
    const double index = params.at("index"), gain = params.at("diffGain");
    const bool fresnelOn = step == 5 || (step == 7 && params.at("fresnel") >= 0.5f);
    const bool dispersion =
        step == 7 && (reference.dispersion >= 0 ? reference.dispersion > 0 : params.at("dispersion") >= 0.5f);
    const bool exactShare = reference.exactFresnel > 0;
    const std::vector<PictureRef>& pictures = setup.pictures;
    const std::string& mesh = scene.objects[0].mesh;
    Stone stone;
    stone.faceted = isFaceted(mesh);
    if (stone.faceted) stone.facets = facetsInDouble(mesh);
    stone.bounces = step == 3 ? 0 : reference.bounces >= 0 ? reference.bounces : int(std::lround(params.at("bounces")));
    stone.pictures = &pictures;

    StoneCheck check;
    compareCoveredPixels(setup, check, [&](const CoveredPixel& px, dvec4& want) {
        const dvec3 p = px.p, n = px.n, v = px.v;
        const double c = glm::dot(n, v);
        bool doubtful = false, trapped = false;
        int taken = 0;
        dvec4 exact(0, 0, 0, 1);
        if (step == 1) want = dvec4(0.5 + 0.5 * refracted(v, n, 1 / index, doubtful), 1);
        if (step == 2) want = nearestPicture(pictures, p, refracted(v, n, 1 / index, doubtful), kBackground, doubtful);
        if (step == 6)
            want = dvec4(dvec3(std::min(std::fabs(schlick(c, 1 / index) - fresnel(c, 1 / index)) * gain, 1.0)), 1);
        if (step >= 3 && step != 6) {
            dvec4 mirror = fresnelOn ? nearestPicture(pictures, p, 2 * c * n - v, kBackground, doubtful) : dvec4(0);
            auto weighed = [&](double eta, bool exactly) {
                dvec4 through = stone.through(p, n, v, eta, doubtful, taken, trapped);
                if (!fresnelOn) return through;
                double r = exactly || exactShare ? fresnel(c, 1 / eta) : schlick(c, 1 / eta);
                return through * (1 - r) + mirror * r;
            };
            for (bool exactly : {false, true}) {
                dvec4& out = exactly ? exact : want;
                if (!dispersion) {
                    out = weighed(index, exactly);
                    continue;
                }
                const double lambda[3] = {0.65, 0.55, 0.45};
                for (int ch = 0; ch < 3; ++ch) out[ch] = weighed(peterIndex(lambda[ch]), exactly)[ch];
                out.a = 1;
            }
        }
        if (doubtful) return false;
        check.bouncesTaken = std::max(check.bouncesTaken, taken);
        check.trapped += trapped;
        // Schlick's image against the exact equations', in the same 8-bit steps.
        if (fresnelOn && step != 6)
            for (int k = 0; k < 4; ++k)
                check.schlickVsExactSteps = std::max(check.schlickVsExactSteps,
                                                     int(std::fabs(std::round(std::clamp(want[k], 0.0, 1.0) * 255) -
                                                                   std::round(std::clamp(exact[k], 0.0, 1.0) * 255))));
        return true;
    });
    return check;
}

double schlickShare(double c, double ratio) {
    return schlick(c, ratio);
}
double exactShare(double c, double ratio) {
    return fresnel(c, ratio);
}

double peterIndex(double lambda) {
    double L = lambda * lambda;
    return std::sqrt(1 + 4.3356 * L / (L - 0.1060 * 0.1060) + 0.3306 * L / (L - 0.1750 * 0.1750));
}

}  // namespace texmap
