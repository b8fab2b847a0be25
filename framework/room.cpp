#include "framework/room.h"

#include "framework/format.h"

namespace texmap {
namespace {

const char* kPictureVertex = R"(
in vec3 position; in vec2 texCoords; out vec2 xy;
uniform mat4 world2clip;
void main() { gl_Position = world2clip * vec4(position, 1.0); xy = texCoords; }
)";
// Read as lab 3's pictureColor reads it: xy in [0,1] across the picture.
const char* kPictureFragment = R"(
in vec2 xy; out vec4 color;
uniform sampler2D picture;
void main() { color = vec4(texture(picture, xy).rgb, 1.0); }
)";
const char* kLineVertex = R"(
in vec3 position; in vec3 normal; out vec3 tint;
uniform mat4 world2clip;
void main() { gl_Position = world2clip * vec4(position, 1.0); tint = normal; }
)";
const char* kLineFragment = R"(
in vec3 tint; out vec4 color;
void main() { color = vec4(tint, 1.0); }
)";

glm::mat4 world2clip(const Camera& camera, int width, int height) {
    return camera.eye2clip(float(width) / float(height)) * camera.world2eye();
}

}  // namespace

RoomOverlay::RoomOverlay()
    : pictures_(compileProgram({{"room.vert", kPictureVertex}}, {{"room.frag", kPictureFragment}})),
      lines_(compileProgram({{"rays.vert", kLineVertex}}, {{"rays.frag", kLineFragment}})) {
    glGenVertexArrays(1, &vao_);
    glGenBuffers(1, &vbo_);
}

RoomOverlay::~RoomOverlay() {
    glDeleteBuffers(1, &vbo_);
    glDeleteVertexArrays(1, &vao_);
}

// Five floats a vertex: position, then two more (texture coordinates) or
// three (a colour, fed through the "normal" attribute).
void RoomOverlay::upload(const std::vector<float>& vertices) {
    glBindVertexArray(vao_);
    glBindBuffer(GL_ARRAY_BUFFER, vbo_);
    glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(vertices.size() * sizeof(float)), vertices.data(), GL_STREAM_DRAW);
}

void RoomOverlay::drawPictures(const Scene& scene, const SceneRenderer& renderer, const Camera& camera, int width,
                               int height) {
    if (scene.pictures.empty()) return;
    glEnable(GL_DEPTH_TEST);
    glDisable(GL_CULL_FACE);  // a picture is seen from both sides
    pictures_.use();
    pictures_.set("world2clip", world2clip(camera, width, height));
    pictures_.set("picture", 0);
    for (const PictureDesc& p : scene.pictures) {
        const Texture* texture = renderer.texture(p.texture);
        if (!texture) continue;
        const glm::vec3 x = p.width * p.axisX, y = p.height * p.axisY;
        const glm::vec3 corner[4] = {p.origin, p.origin + x, p.origin + y, p.origin + x + y};
        const float uv[4][2] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}};
        std::vector<float> v;
        for (int i = 0; i < 4; ++i) v.insert(v.end(), {corner[i].x, corner[i].y, corner[i].z, uv[i][0], uv[i][1]});
        upload(v);
        glEnableVertexAttribArray(0);
        glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 5 * sizeof(float), nullptr);
        glEnableVertexAttribArray(2);
        glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, 5 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
        glDisableVertexAttribArray(1);
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, texture->id());
        glBindSampler(0, 0);
        glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
    }
    glDisableVertexAttribArray(2);
    glBindVertexArray(0);
}

void RoomOverlay::drawSegments(const std::vector<InspectedSegment>& segments, const Camera& camera, int width,
                               int height) {
    if (segments.empty()) return;
    std::vector<float> v;
    for (const InspectedSegment& s : segments)
        for (const glm::vec3& p : {s.from, s.to}) v.insert(v.end(), {p.x, p.y, p.z, s.color.r, s.color.g, s.color.b});
    glDisable(GL_DEPTH_TEST);
    lines_.use();
    lines_.set("world2clip", world2clip(camera, width, height));
    upload(v);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
    glDisableVertexAttribArray(2);
    glDrawArrays(GL_LINES, 0, GLsizei(v.size() / 6));
    glDisableVertexAttribArray(1);
    glBindVertexArray(0);
}

bool projectToImage(glm::vec3 world, const Camera& camera, int width, int height, glm::vec2& at) {
    glm::vec4 clip = world2clip(camera, width, height) * glm::vec4(world, 1);
    if (clip.w <= 0) return false;
    glm::vec2 ndc = glm::vec2(clip) / clip.w;
    at = glm::vec2((ndc.x + 1) * 0.5f * float(width), (1 - ndc.y) * 0.5f * float(height));
    return true;
}

std::vector<PictureLabel> pictureLabels(const Scene& scene) {
    std::vector<PictureLabel> out;
    for (size_t k = 0; k < scene.pictures.size(); ++k) {
        const PictureDesc& p = scene.pictures[k];
        const std::string n = std::to_string(k + 1);
        out.push_back({p.origin, "o" + n});
        out.push_back({p.origin + p.width * p.axisX, "o" + n + " + w u_x"});
        out.push_back({p.origin + p.height * p.axisY, "o" + n + " + h u_y"});
    }
    return out;
}

}  // namespace texmap
