// Lab 4: the diamond. Students refract the eye ray into the stone as the
// lecture derives it, find where it leaves a sphere or a faceted stone,
// bounce it inside past the critical angle, weigh the mirror against the
// stone by Fresnel's equations, and split white light by diamond's
// dispersion. The pictures are lab 3's, hit with the student's own lab 3
// functions (borrowedFiles).
#include <glm/gtc/matrix_inverse.hpp>
#include <map>

#include "framework/error.h"
#include "framework/lab.h"
#include "framework/mesh.h"
#include "labs/03-mirror/pictures.h"
#include "labs/04-diamond/stone.h"

namespace texmap {
namespace {

const int kMostBounces = 8;

void setUniforms(Program& program, const DrawState& d) {
    glm::mat4 world2model = glm::inverse(d.object.model2world);
    glm::vec3 eyeWorld(glm::inverse(d.world2eye)[3]);
    program.setIfActive("eyeModel", glm::vec3(world2model * glm::vec4(eyeWorld, 1)));
    program.setIfActive("pictureCount", int(std::min(d.scene.pictures.size(), size_t(kMostPictures))));
    setHungPictures(program, d.scene, "lab 4");
    program.setIfActive("channelCount", 3);
    if (!isFaceted(d.object.mesh)) return;
    const auto& facets = facetsOf(d.object.mesh);
    for (size_t i = 0; i < facets.size(); ++i)
        program.setIfActive(("facets[" + std::to_string(i) + "]").c_str(), facets[i]);
}

Lab makeLab() {
    Lab lab;
    lab.id = "04-diamond";
    lab.title = "Diamond";
    lab.firstScene = "diamond";
    lab.libraryFiles = {"../03-mirror/common.glsl", "common.glsl"};
    lab.borrowedFiles = {"03-mirror/mirror.glsl"};
    lab.studentFiles = {"diamond.glsl"};
    const std::vector<std::string> pictures = {"picture0", "picture1", "picture2", "picture3", "picture4", "picture5"};
    lab.steps = {
        {"The refracted eye ray as a colour: refractLecture", "bent towards -n: 1/2.4 of the sine", {}},
        {"The lecture's diamond: the refracted ray meets the pictures",
         "the ray never leaves the stone, as in the lecture", pictures},
        {"Leaving the stone; rays trapped by total internal reflection in dark red",
         "past 24.6 degrees inside, nothing gets out", pictures},
        {"Bounces inside: total internal reflection, up to `bounces` times", "the red fills in with bounce count",
         pictures},
        {"Fresnel: Schlick's mix of the mirror and the stone", "the rim is a mirror, the middle a window", pictures},
        {"Schlick against the exact Fresnel equations, amplified", "they part at grazing angles only", {}},
        {"The full stone: bounces, Fresnel and dispersion", "the fire: blue bends more than red", pictures},
    };
    lab.params = {
        {"index", 0.5f, 4, 2.4f, "the stone's index of refraction (light is that many times slower inside)"},
        {"bounces", 0, float(kMostBounces), 4, "how often a ray may reflect inside (steps 4, 5 and 7)",
         LabParam::Kind::Count},
        {"fresnel", 0, 1, 1, "step 7: on weighs the mirror by Schlick, off shows the stone alone",
         LabParam::Kind::Switch},
        {"dispersion", 0, 1, 1, "step 7: on gives each channel its own index of diamond, off uses `index`",
         LabParam::Kind::Switch},
        {"diffGain", 1, 64, 8, "amplification of the Schlick-against-exact view"},
    };
    lab.setUniforms = setUniforms;
    lab.defines = [](const Specialization& s) {
        bool faceted = !s.mesh().empty() && isFaceted(s.mesh());
        return "#define PICTURES " + std::to_string(std::min(s.pictures(), kMostPictures)) +
               "\n#define MOST_PICTURES " + std::to_string(kMostPictures) + "\n#define FACETED " +
               (faceted ? "1" : "0") + "\n#define FACETS " + std::to_string(faceted ? facetsOf(s.mesh()).size() : 1) +
               "\n#define FRESNEL " + (s.step == 5 || (s.step == 7 && s.param("fresnel") >= 0.5f) ? "1" : "0") +
               "\n#define DISPERSION " + (s.step == 7 && s.param("dispersion") >= 0.5f ? "1" : "0") + "\n";
    };
    return lab;
}

const bool registered = registerLab(makeLab());

}  // namespace
}  // namespace texmap
