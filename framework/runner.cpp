#include "framework/runner.h"

#include "framework/gl.h"  // before GLFW and ImGui's GLFW backend
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>

#include "framework/calls_panel.h"
#include "framework/format.h"
#include "framework/framebuffer.h"
#include "framework/lab.h"
#include "framework/panel_text.h"
#include "framework/renderer.h"
#include "framework/scene_panel.h"
#include "framework/view_readout.h"
#include "framework/window.h"

namespace texmap {
namespace {

namespace fs = std::filesystem;

// Shows a scene image in the window, or the amplified difference of two.
const char* kPresentVertex = R"(
in vec3 position; in vec2 texCoords; out vec2 uv;
void main() { gl_Position = vec4(position, 1.0); uv = vec2(texCoords.x, 1.0 - texCoords.y); }
)";
const char* kPresentFragment = R"(
in vec2 uv; out vec4 color;
uniform sampler2D image; uniform sampler2D reference; uniform int difference; uniform float gain;
void main() {
    vec4 a = texture(image, uv);
    color = difference == 1 ? vec4(min(abs(a - texture(reference, uv)).rgb * gain, vec3(1.0)), 1.0)
                            : vec4(a.rgb, 1.0);
}
)";

std::vector<std::string> sceneFiles(const Lab& lab) {
    std::vector<std::string> files;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(lab.folder() + "/scenes", ec))
        if (e.path().extension() == ".toml") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

struct Runner {
    RunOptions options;
    const Lab& lab;
    Window window;
    std::vector<std::string> scenes;
    size_t sceneIndex = 0;
    std::unique_ptr<Scene> scene;
    std::unique_ptr<SceneRenderer> renderer;
    std::unique_ptr<Framebuffer> image, referenceImage;
    std::unique_ptr<ReloadingPrograms> program, reference;
    std::unique_ptr<Texture> golden;  // where no solution is at hand
    std::string goldenShown;          // "scene@step" of `golden`
    Program present;
    std::unique_ptr<Mesh> square;
    std::unique_ptr<OrbitControl> orbit;
    bool orbiting = false, moved = false, showReference = false, showDifference = false, panel = true;
    // The G key's "GL calls" panel. Calls are recorded only while it is open:
    // opening it sets the scene up again, recorded.
    bool callsOpen = false, recordSetup = false;
    CallsPanel calls;
    ScenePanel scenePanel;  // pictures, light and meshes, edited in place
    // Frames until the S key's screenshot: two, so that a panel ImGui is
    // still measuring (it hides an auto-sized window for a frame) is in it.
    int screenshotIn = 0;
    // Frames still to draw: input, a reload or a resize asks for a few (ImGui
    // settles over two or three); with none left the loop only sleeps.
    int framesToDraw = 3;
    int lastWidth = 0, lastHeight = 0;
    // By default the scene is drawn at the size it has on screen, sharp in a
    // lecture hall; P shows it at its own size, pixel for pixel, as graded
    // (a golden image, which has that size, is always compared that way).
    bool pixelExact = false;
    std::unique_ptr<Framebuffer> large, largeReference;
    double lastX = 0, lastY = 0, frameMs = 0;
    // A measure of the picture shown, where a layer above adds one (lab 1's
    // error against its ground truth), and the scene's own draw time.
    std::unique_ptr<ViewReadout> readout;
    double drawMs = 0;
    int step = 1;
    float gain = 8;
    std::string lastError;

    Runner(const RunOptions& o, const Lab& l)
        : options(o), lab(l), window(WindowOptions{1280, 720, "Texmap Labs: " + l.id, true}) {
        scenes = sceneFiles(lab);
        if (scenes.empty()) throw Error(lab.folder() + "/scenes: the lab has no scenes");
        // A lab with pictures in files opens OpenImageIO while the programs
        // compile (after the window: the loader opens its driver too). One of
        // procedural textures opens it only for a screenshot.
        auto readsAFile = [](const std::string& path) {
            try {
                Scene scene = loadScene(path);
                return std::any_of(scene.textures.begin(), scene.textures.end(),
                                   [](const TextureDesc& t) { return !t.file.empty(); });
            } catch (const Error&) {
                return false;  // reported when the scene is shown
            }
        };
        if (std::any_of(scenes.begin(), scenes.end(), readsAFile)) startLoadingImageFiles();
        const std::string first = o.scene.empty() ? lab.firstScene : o.scene;
        if (!first.empty()) {
            auto it = std::find_if(scenes.begin(), scenes.end(),
                                   [&](const std::string& s) { return s == first || fs::path(s).stem() == first; });
            if (it == scenes.end()) throw Error(where(first) + "no such scene in " + lab.folder() + "/scenes");
            sceneIndex = size_t(it - scenes.begin());
        }
        std::string dir = shaderDir(lab, o.solution, o.shaders);
        checkStudentFiles(lab, dir);
        program = std::make_unique<ReloadingPrograms>(lab.programFiles(dir));
        std::string solutions = projectRoot() + "/solutions/" + lab.id;  // absent from a student copy
        if (!o.solution && fs::is_directory(solutions))
            reference = std::make_unique<ReloadingPrograms>(lab.programFiles(solutions));
        readout = std::make_unique<ViewReadout>(lab.id);
        present = compileProgram({{"present.vert", kPresentVertex}}, {{"present.frag", kPresentFragment}});
        square = std::make_unique<Mesh>(makeSquare());
        loadCurrentScene(o.step);
        std::printf("%s: %s, %s\nshaders: %s\n", lab.id.c_str(), lab.title.c_str(), window.renderer().c_str(),
                    dir.c_str());
        installInput();
    }

    void loadCurrentScene(int wantedStep) {
        scene = std::make_unique<Scene>(loadScene(scenes[sceneIndex]));
        renderer = std::make_unique<SceneRenderer>(*scene, lab);
        image = std::make_unique<Framebuffer>(scene->width, scene->height, scene->format, scene->depth);
        referenceImage = std::make_unique<Framebuffer>(scene->width, scene->height, scene->format, scene->depth);
        orbit = std::make_unique<OrbitControl>(scene->camera);
        moved = false;
        step = lab.stepFor(*scene, std::clamp(wantedStep, 0, lab.lastStep()));
        goldenShown.clear();
        large.reset(), largeReference.reset();  // another scene: its own size, format and depth
        scenePanel.reset(*scene);
        recordSetup = callsOpen;
    }

    // The renderer made again for the scene as it is now, the panel's sliders
    // kept; returns the menus' samplers, for reapplySamplers.
    std::map<std::string, Sampler> remakeRenderer() {
        std::map<std::string, Sampler> chosen;
        for (const TextureDesc& t : scene->textures) chosen[t.name] = renderer->sampler(t.name);
        const auto params = renderer->params();
        renderer = std::make_unique<SceneRenderer>(*scene, lab);
        renderer->params() = params;
        return chosen;
    }

    void reapplySamplers(const std::map<std::string, Sampler>& chosen) {
        for (const auto& [name, s] : chosen) {
            const Sampler fromScene = renderer->sampler(name);
            if (std::memcmp(&s, &fromScene, sizeof s) != 0) renderer->setSampler(name, s);
        }
    }

    // After the scene panel changed a mesh: the images made again too, since
    // the depth buffer may have come or gone.
    void remakeForEditedMesh() {
        reapplySamplers(remakeRenderer());
        image = std::make_unique<Framebuffer>(scene->width, scene->height, scene->format, scene->depth);
        referenceImage = std::make_unique<Framebuffer>(scene->width, scene->height, scene->format, scene->depth);
        large.reset(), largeReference.reset();
    }

    // The scene's textures and meshes made again, and drawn once, with the
    // calls recorded; the menu's sampler changes so far are made again after.
    void recordSceneSetup() {
        GlCallLog setup, changes;
        std::map<std::string, Sampler> chosen;
        {
            RecordGlCalls recording(setup);
            chosen = remakeRenderer();
            renderScene(*program, *image);
        }
        calls.setup(setup);
        {
            RecordGlCalls recording(changes);
            reapplySamplers(chosen);
        }
        if (!changes.calls.empty()) calls.changed(changes);
        std::printf("GL calls for %s:\n%s", stem().c_str(), calls.text().c_str());
    }

    // The golden image of this scene at this step, where there is one and no
    // solution to compare with: loaded when the scene or the step changes.
    void updateGolden() {
        if (reference || !options.goldenFor) return;
        std::string key = stem() + "@" + std::to_string(step);
        if (key == goldenShown) return;
        goldenShown = key;
        golden.reset();
        std::string path = options.goldenFor(stem(), step);
        if (path.empty() || !fs::is_regular_file(path)) return;
        Sampler nearest;
        nearest.minFilter = nearest.magFilter = GL_NEAREST;
        golden = std::make_unique<Texture>(createTexture(loadImage(path), ImageRows::FlipToGL, nearest));
    }

    void installInput() {
        window.onKey = [this](int key, int action, int) {
            framesToDraw = 3;
            if (action != GLFW_PRESS || ImGui::GetIO().WantCaptureKeyboard) return;
            if (key == GLFW_KEY_RIGHT) setStep(step + 1);
            if (key == GLFW_KEY_LEFT) setStep(step - 1);
            if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) setStep(key - GLFW_KEY_0);
            if (key == GLFW_KEY_C) showReference = !showReference;
            if (key == GLFW_KEY_D) showDifference = !showDifference;
            if (key == GLFW_KEY_S) screenshotIn = 2;
            if (key == GLFW_KEY_R) orbit = std::make_unique<OrbitControl>(scene->camera), moved = false;
            if (key == GLFW_KEY_H) panel = !panel;
            if (key == GLFW_KEY_P) pixelExact = !pixelExact;
            if (key == GLFW_KEY_G) callsOpen = !callsOpen, recordSetup = callsOpen;
            if (key == GLFW_KEY_ESCAPE) window.close();
        };
        window.onMouseButton = [this](int button, int action, double x, double y) {
            framesToDraw = 3;
            orbiting = button == GLFW_MOUSE_BUTTON_LEFT && action == GLFW_PRESS && !ImGui::GetIO().WantCaptureMouse;
            lastX = x, lastY = y;
        };
        window.onCursor = [this](double x, double y) {
            framesToDraw = 3;
            if (orbiting && scene->hasCamera) orbit->drag(float(x - lastX), float(y - lastY)), moved = true;
            lastX = x, lastY = y;
        };
        window.onScroll = [this](double dy) {
            framesToDraw = 3;
            if (!ImGui::GetIO().WantCaptureMouse && scene->hasCamera) orbit->scroll(float(dy)), moved = true;
        };
    }

    void setStep(int s) { step = std::clamp(s, 1, lab.lastStep()); }

    // Everything the picture at the scene's size depends on, for the readout.
    std::string shownKey() const {
        Camera c = moved ? orbit->camera() : scene->camera;
        std::string key = stem() + format("|%d|%d|%d|%.9g %.9g %.9g|%.9g %.9g %.9g|%.9g", step, program->builds(),
                                          int(program->error().empty()), c.eye.x, c.eye.y, c.eye.z, c.target.x,
                                          c.target.y, c.target.z, c.fovyDegrees);
        for (const TextureDesc& t : scene->textures) {
            Sampler s = renderer->sampler(t.name);
            key += format("|%s %d %d %d %d %g %g", t.name.c_str(), s.minFilter, s.magFilter, s.wrapS, s.wrapT,
                          s.anisotropy, s.lodBias);
        }
        for (const auto& [name, value] : renderer->params()) key += format("|%s %g", name.c_str(), value);
        return key;
    }

    ViewShown shown() const {
        ViewShown v{*scene, step, renderer->params(), image->read()};
        v.scene.camera = moved ? orbit->camera() : scene->camera;
        for (TextureDesc& t : v.scene.textures) t.sampler = renderer->sampler(t.name);
        return v;
    }

    std::string stem() const { return fs::path(scenes[sceneIndex]).stem().string(); }

    // The scene image at its own size, and the whole window as it is on
    // screen (panel and any error banner included).
    void screenshot(int width, int height) {
        std::string base = options.screenshotDir + "/texmap-" + lab.id + "-" + stem() + "-step" + std::to_string(step);
        saveImage(image->read(), base + ".png");
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        saveImage(readPixels(width, height), base + "-window.png");
        std::printf("screenshot: %s.png (and -window.png)\n", base.c_str());
    }

    // The program this step and scene need (compiled the first time, or
    // again after a save); false when none has ever compiled.
    bool renderScene(ReloadingPrograms& p, Framebuffer& target) {
        Program* program = p.program(renderer->defines(step));
        if (!program) return false;
        target.bind();
        Camera camera = moved ? orbit->camera() : scene->camera;
        renderer->draw(*program, step, camera, target.width(), target.height());
        return true;
    }

    // The scene's image as it fills the window, keeping its aspect.
    void letterbox(int width, int height, int& w, int& h) const {
        float scale = std::min(float(width) / float(scene->width), float(height) / float(scene->height));
        w = std::max(1, int(float(scene->width) * scale)), h = std::max(1, int(float(scene->height) * scale));
    }

    bool drawsLarge() const { return !pixelExact && !((showReference || showDifference) && !reference && golden); }

    void renderLarge(int width, int height) {
        int w, h;
        letterbox(width, height, w, h);
        if (!large || large->width() != w || large->height() != h) {
            large = std::make_unique<Framebuffer>(w, h, scene->format, scene->depth);
            largeReference = std::make_unique<Framebuffer>(w, h, scene->format, scene->depth);
        }
        renderScene(*program, *large);
        if (reference && (showReference || showDifference)) renderScene(*reference, *largeReference);
    }

    // A compile error comes first: over the dimmed last good image, a banner
    // with file:line: message, across the top of the window.
    void drawErrorBanner(int width, int height) {
        if (program->error().empty()) return;
        ImGui::GetBackgroundDrawList()->AddRectFilled(ImVec2(0, 0), ImVec2(float(width), float(height)),
                                                      IM_COL32(0, 0, 0, 150));
        ImGui::SetNextWindowPos(ImVec2(float(width) * 0.5f, 8), ImGuiCond_Always, ImVec2(0.5f, 0));
        ImGui::SetNextWindowSizeConstraints(ImVec2(float(width) * 0.5f, 0), ImVec2(float(width) - 16, float(height)));
        ImGui::PushStyleColor(ImGuiCol_WindowBg, ImVec4(0.55f, 0.08f, 0.08f, 0.95f));
        beginPanel("compile error", nullptr,
                   ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoInputs,
                   options.lecture);
        ImGui::PushTextWrapPos(float(width) - 40);
        ImGui::TextUnformatted("Not compiled: the image is the last one that did.");
        ImGui::TextUnformatted(program->error().c_str());
        ImGui::PopTextWrapPos();
        endPanel(options.lecture);
        ImGui::PopStyleColor();
    }

    void drawPanel(int height) {
        const float width = options.lecture ? 560.0f : 360.0f;
        ImGui::SetNextWindowPos(ImVec2(8, program->error().empty() ? 8.0f : float(height) * 0.35f), ImGuiCond_Always);
        ImGui::SetNextWindowSizeConstraints(ImVec2(width, 0), ImVec2(width, float(height) - 16));
        beginPanel(lab.id.c_str(), nullptr, ImGuiWindowFlags_AlwaysAutoResize, options.lecture);
        if (!program->error().empty()) {
            ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1, 0.35f, 0.35f, 1));
            ImGui::TextWrapped("%s", program->error().c_str());
            ImGui::PopStyleColor();
            ImGui::Separator();
        }
        if (drawsLarge() && large)
            ImGui::TextWrapped("%.2f ms/frame at %dx%d (P: %dx%d, as graded)", frameMs, large->width(), large->height(),
                               scene->width, scene->height);
        else
            ImGui::TextWrapped("%.2f ms/frame at %dx%d, as graded (P: fill the window)", frameMs, scene->width,
                               scene->height);
        if (readout->active())
            ImGui::TextWrapped("%.2f ms to draw at %dx%d (glFinish). %s", drawMs, scene->width, scene->height,
                               readout->text().c_str());
        ImGui::TextWrapped("Step %d/%d: %s", step, lab.lastStep(), lab.steps[size_t(step - 1)].title.c_str());
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextWrapped("%s", lab.steps[size_t(step - 1)].note.c_str());
        ImGui::PopStyleColor();
        ImGui::SliderInt("step", &step, 1, lab.lastStep());
        if (ImGui::BeginCombo("scene", stem().c_str())) {
            for (size_t i = 0; i < scenes.size(); ++i)
                if (ImGui::Selectable(fs::path(scenes[i]).stem().c_str(), i == sceneIndex) && i != sceneIndex) {
                    sceneIndex = i;
                    loadCurrentScene(0);
                }
            ImGui::EndCombo();
        }
        for (const LabParam& p : lab.params)
            ImGui::SliderFloat(p.name.c_str(), &renderer->params()[p.name], p.lo, p.hi);
        for (const TextureDesc& t : scene->textures)
            if (t.cube.empty()) drawSamplerMenu(t.name);  // a cube map keeps its own (SceneRenderer::setSampler)
        if (scenePanel.draw(*scene)) remakeForEditedMesh();
        ImGui::Separator();
        const char* against = reference ? "solution" : golden ? "golden image" : "nothing (no solution or golden here)";
        ImGui::TextWrapped("C: show %s   D: difference   G: GL calls", against);
        const char* mine = options.solution ? "the solution" : "yours";
        ImGui::Text("showing: %s%s", showReference && (reference || golden) ? against : mine,
                    showDifference ? " (difference)" : "");
        if (showDifference) ImGui::SliderFloat("gain", &gain, 1, 64);
        endPanel(options.lecture);
    }

    void drawSamplerMenu(const std::string& name) {
        if (!ImGui::TreeNode(name.c_str())) return;
        Sampler s = renderer->sampler(name), before = s;
        auto combo = [](const char* label, GLenum& value, std::initializer_list<GLenum> choices, auto nameOf) {
            if (!ImGui::BeginCombo(label, nameOf(value))) return;
            for (GLenum c : choices)
                if (ImGui::Selectable(nameOf(c), c == value)) value = c;
            ImGui::EndCombo();
        };
        combo("min filter", s.minFilter,
              {GL_NEAREST, GL_LINEAR, GL_NEAREST_MIPMAP_NEAREST, GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST_MIPMAP_LINEAR,
               GL_LINEAR_MIPMAP_LINEAR},
              filterName);
        combo("mag filter", s.magFilter, {GL_NEAREST, GL_LINEAR}, filterName);
        std::initializer_list<GLenum> wraps = {GL_REPEAT, GL_MIRRORED_REPEAT, GL_CLAMP_TO_EDGE, GL_CLAMP_TO_BORDER};
        combo("wrap s", s.wrapS, wraps, wrapName);
        combo("wrap t", s.wrapT, wraps, wrapName);
        ImGui::SliderFloat("anisotropy", &s.anisotropy, 1, std::max(1.0f, maxAnisotropy()));
        ImGui::SliderFloat("LOD bias", &s.lodBias, -4, 4);
        if (std::memcmp(&s, &before, sizeof s) != 0) {
            GlCallLog changes;
            std::optional<RecordGlCalls> recording;
            if (callsOpen) recording.emplace(changes);
            renderer->setSampler(name, s);
            recording.reset();
            if (callsOpen) {
                calls.changed(changes);
                std::printf("GL calls for %s, after the menu change:\n%s", stem().c_str(), calls.text().c_str());
            }
        }
        ImGui::TreePop();
    }

    void presentImage(int width, int height) {
        int w, h;
        letterbox(width, height, w, h);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, width, height);
        glClearColor(0.08f, 0.08f, 0.09f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glViewport((width - w) / 2, (height - h) / 2, w, h);
        glDisable(GL_DEPTH_TEST);
        present.use();
        const bool big = drawsLarge();
        GLuint mine = big ? large->colorTexture() : image->colorTexture();
        GLuint theirs = big ? largeReference->colorTexture() : referenceImage->colorTexture();
        GLuint shown = showReference && reference ? theirs : showReference && golden ? golden->id() : mine;
        GLuint other = reference ? theirs : golden ? golden->id() : mine;
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, shown);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, other);
        glActiveTexture(GL_TEXTURE0);
        present.set("image", 0);
        present.set("reference", 1);
        present.set("difference", showDifference ? 1 : 0);
        present.set("gain", gain);
        square->draw();
    }

    int loop() {
        while (!window.shouldClose()) {
            // Wakes for input at once, and four times a second to look for saved files.
            window.waitEvents(framesToDraw > 0 ? 0.0 : 0.25);
            auto start = std::chrono::steady_clock::now();
            if (program->poll()) framesToDraw = 3;
            if (reference && reference->poll()) framesToDraw = 3;
            int width, height;
            window.framebufferSize(width, height);
            if (width != lastWidth || height != lastHeight) lastWidth = width, lastHeight = height, framesToDraw = 3;
            // Only where a layer added a measure: the key is a string built each turn.
            if (readout->active() && readout->update(shownKey(), [this] { return shown(); })) framesToDraw = 2;
            if (framesToDraw <= 0 && screenshotIn == 0) continue;  // nothing changed: draw nothing
            framesToDraw--;
            updateGolden();
            if (recordSetup) recordSetup = false, recordSceneSetup();
            int builds = program->builds();
            auto drawStart = std::chrono::steady_clock::now();
            renderScene(*program, *image);
            if (readout->active()) {
                glFinish();  // the draw's own time, for the readout
                double ms =
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - drawStart).count();
                drawMs = drawMs == 0 ? ms : drawMs * 0.8 + ms * 0.2;
            }
            // The solution at the scene's size only where that size is shown;
            // yours always, for the S key's screenshot.
            if (drawsLarge())
                renderLarge(width, height);
            else if (reference)
                renderScene(*reference, *referenceImage);
            if (program->builds() != builds) std::printf("%s: compiled step %d\n", lab.id.c_str(), step);
            if (program->error() != lastError) {
                lastError = program->error();
                if (!lastError.empty()) std::fprintf(stderr, "%s", lastError.c_str());
                framesToDraw = 3;
            }
            presentImage(width, height);
            ImGui_ImplOpenGL3_NewFrame();
            ImGui_ImplGlfw_NewFrame();
            ImGui::NewFrame();
            drawErrorBanner(width, height);
            if (panel) drawPanel(height);
            if (callsOpen) calls.draw(width, options.lecture, &callsOpen);
            ImGui::Render();
            ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
            // After the panel is drawn and before the swap: the window shot shows what is on screen.
            if (screenshotIn > 0 && --screenshotIn == 0) screenshot(width, height);
            window.swapBuffers();
            double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
            frameMs = frameMs * 0.9 + ms * 0.1;
        }
        return 0;
    }
};

}  // namespace

int runLab(const RunOptions& options) {
    const Lab& lab = findLab(options.lab);
    RunOptions o = options;
    if (o.screenshotDir.empty()) o.screenshotDir = projectRoot() + "/screenshots";  // git-ignored
    fs::create_directories(o.screenshotDir);
    // The window is made before ImGui, and ImGui is shut down before it goes.
    Runner runner(o, lab);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the student's folder
    ImGui_ImplGlfw_InitForOpenGL(runner.window.handle(), true);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    int status = runner.loop();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    return status;
}

}  // namespace texmap
