#include "framework/runner.h"

#include "framework/gl.h"  // before GLFW and ImGui's GLFW backend
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>
#ifdef __EMSCRIPTEN__
#include <emscripten.h>
#endif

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
#include "framework/renderer.h"
#include "framework/room.h"
#include "framework/runner_inspector.h"
#include "framework/runner_panel.h"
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

bool reloadAsked = false;  // reloadStudentFiles: the page and the window share one thread

// Frames to draw after anything changes: ImGui settles over two or three.
constexpr int kSettleFrames = 3;

// The scene's images: at its own size (as graded, and for the S key), and
// at the size it fills the window, each with the comparison's beside it.
struct Images {
    std::unique_ptr<Framebuffer> mine, reference, large, largeReference;
    void make(const Scene& s) {
        mine = std::make_unique<Framebuffer>(s.width, s.height, s.format, s.depth);
        reference = std::make_unique<Framebuffer>(s.width, s.height, s.format, s.depth);
        large.reset(), largeReference.reset();  // made at the window's size when drawn
    }
};

// How the picture is shown: keys C, D, P, H and the mouse's orbit.
struct View {
    std::unique_ptr<OrbitControl> orbit;
    bool orbiting = false, moved = false;
    bool showReference = false, showDifference = false, panel = true;
    // By default the scene is drawn at the size it has on screen, sharp in a
    // lecture hall; P shows it at its own size, pixel for pixel, as graded
    // (a golden image, which has that size, is always compared that way).
    bool pixelExact = false;
    float gain = 8;
    double lastX = 0, lastY = 0;
};

struct Runner {
    RunOptions options;
    const Lab& lab;
    Window window;
    std::vector<std::string> scenes;
    size_t sceneIndex = 0;
    std::unique_ptr<Scene> scene;
    std::unique_ptr<SceneRenderer> renderer;
    std::unique_ptr<ReloadingPrograms> program, reference;  // reference: the solution, where there is one
    std::unique_ptr<Texture> golden;                        // where there is no solution
    std::string goldenShown;                                // "scene@step" of `golden`
    Images images;
    View view;
    Program present;
    std::unique_ptr<Mesh> square;
    // The G key's "GL calls" panel. Calls are recorded only while it is open:
    // opening it sets the scene up again, recorded.
    bool callsOpen = false, recordSetup = false;
    CallsPanel calls;
    ScenePanel scenePanel;  // pictures, light and meshes, edited in place
    // The hung pictures drawn where they hang, and the inspector's rays:
    // only in the picture that fills the window, never in the graded one.
    std::unique_ptr<RoomOverlay> room;
    bool showRoom = false;
    WindowInspector inspector;  // the right-clicked pixel's numbers, until another
    std::string shaders;        // the student files' folder shown
    // A measure of the picture shown, where a layer above adds one (lab 1's
    // error against its ground truth), and the scene's own draw time.
    std::unique_ptr<ViewReadout> readout;
    int step = 1;
    // Frames still to draw (with none left the loop only sleeps), and frames
    // until the S key's screenshot: two, so that a panel ImGui is still
    // measuring (it hides an auto-sized window for a frame) is in it.
    int framesToDraw = kSettleFrames, screenshotIn = 0;
    int lastWidth = 0, lastHeight = 0;
    double frameMs = 0, drawMs = 0;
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
        shaders = dir;
        inspector = WindowInspector(std::move(options.inspector));  // the one owner of what it compiles
        room = std::make_unique<RoomOverlay>();
        showRoom = o.lecture;  // `demo` shows the room; the panel turns it on or off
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

    // What the inspector keeps compiled goes while the window's context is current.
    ~Runner() { inspector.release(); }

    void redraw() { framesToDraw = kSettleFrames; }

    void loadCurrentScene(int wantedStep) {
        scene = std::make_unique<Scene>(loadScene(scenes[sceneIndex]));
        renderer = std::make_unique<SceneRenderer>(*scene, lab);
        images.make(*scene);
        view.orbit = std::make_unique<OrbitControl>(scene->camera);
        view.moved = false;
        step = lab.stepFor(*scene, std::clamp(wantedStep, 0, lab.lastStep()));
        goldenShown.clear();
        scenePanel.reset(*scene);
        recordSetup = callsOpen;
        inspector.clear();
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

    // The scene's textures and meshes made again, and drawn once, with the
    // calls recorded; the menu's sampler changes so far are made again after.
    void recordSceneSetup() {
        GlCallLog setup, changes;
        std::map<std::string, Sampler> chosen;
        {
            RecordGlCalls recording(setup);
            chosen = remakeRenderer();
            renderScene(*program, *images.mine);
        }
        calls.setup(setup);
        {
            RecordGlCalls recording(changes);
            reapplySamplers(chosen);
        }
        if (!changes.calls.empty()) calls.changed(changes);
        std::printf("GL calls for %s:\n%s", stem().c_str(), calls.text().c_str());
    }

    // What the panel asked for, done between frames.
    void apply(const PanelRequests& asked) {
        for (const auto& [name, s] : asked.samplerSets) {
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
        if (asked.meshEdited) {
            // The images too, since the depth buffer may have come or gone.
            reapplySamplers(remakeRenderer());
            images.make(*scene);
        }
        if (asked.scene >= 0) sceneIndex = size_t(asked.scene), loadCurrentScene(0);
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

    Comparison comparison() const {
        return {reference ? Comparison::With::Solution : golden ? Comparison::With::Golden : Comparison::With::Nothing};
    }

    void installInput() {
        window.onKey = [this](int key, int action, int) {
            redraw();
            if (action != GLFW_PRESS || ImGui::GetIO().WantCaptureKeyboard) return;
            if (key == GLFW_KEY_RIGHT) setStep(step + 1);
            if (key == GLFW_KEY_LEFT) setStep(step - 1);
            if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) setStep(key - GLFW_KEY_0);
            if (key == GLFW_KEY_C) view.showReference = !view.showReference;
            if (key == GLFW_KEY_D) view.showDifference = !view.showDifference;
            if (key == GLFW_KEY_S) screenshotIn = 2;
            if (key == GLFW_KEY_R) view.orbit = std::make_unique<OrbitControl>(scene->camera), view.moved = false;
            if (key == GLFW_KEY_H) view.panel = !view.panel;
            if (key == GLFW_KEY_P) view.pixelExact = !view.pixelExact;
            if (key == GLFW_KEY_G) callsOpen = !callsOpen, recordSetup = callsOpen;
            if (key == GLFW_KEY_O) showRoom = !showRoom;
            if (key == GLFW_KEY_ESCAPE) window.close();
        };
        window.onMouseButton = [this](int button, int action, double x, double y) {
            redraw();
            if (button == GLFW_MOUSE_BUTTON_RIGHT && action == GLFW_PRESS && !ImGui::GetIO().WantCaptureMouse)
                inspectAt(x, y);
            view.orbiting =
                button == GLFW_MOUSE_BUTTON_LEFT && action == GLFW_PRESS && !ImGui::GetIO().WantCaptureMouse;
            view.lastX = x, view.lastY = y;
        };
        window.onCursor = [this](double x, double y) {
            redraw();
            // Holding I and hovering inspects as a right click does.
            if (glfwGetKey(window.handle(), GLFW_KEY_I) == GLFW_PRESS && !ImGui::GetIO().WantCaptureMouse)
                inspectAt(x, y);
            if (view.orbiting && scene->hasCamera)
                view.orbit->drag(float(x - view.lastX), float(y - view.lastY)), view.moved = true;
            view.lastX = x, view.lastY = y;
        };
        window.onScroll = [this](double dy) {
            redraw();
            if (!ImGui::GetIO().WantCaptureMouse && scene->hasCamera) view.orbit->scroll(float(dy)), view.moved = true;
        };
    }

    void setStep(int s) { step = std::clamp(s, 1, lab.lastStep()); }

    // What the inspector was last asked depends on: asked again when it
    // changes. Not the camera: the rays stay where they are in the world,
    // and an orbit would ask again every frame.
    std::string inspectKey(int px, int py) const {
        return format("%d|%d|%d|%d|%zu", px, py, step, program->builds(), sceneIndex);
    }

    void inspect(int px, int py) {
        if (!inspector.available()) return;
        Scene shownScene = *scene;
        shownScene.camera = camera();
        for (TextureDesc& t : shownScene.textures) t.sampler = renderer->sampler(t.name);
        InspectRequest q;
        q.scene = &shownScene, q.step = step, q.params = renderer->params(), q.x = px, q.y = py;
        q.shaders = shaders, q.solution = options.solution;
        inspector.ask(q, inspectKey(px, py));
        redraw();
    }

    void inspectAt(double x, double y) {
        int w, h, px, py;
        letterbox(lastWidth, lastHeight, w, h);
        const Inspection& at = inspector.found();
        if (inspector.available() && pixelUnder(x, y, lastWidth, lastHeight, w, h, *scene, px, py) &&
            (px != at.x || py != at.y))
            inspect(px, py);
    }
    Camera camera() const { return view.moved ? view.orbit->camera() : scene->camera; }
    std::string stem() const { return fs::path(scenes[sceneIndex]).stem().string(); }

    // Everything the picture at the scene's size depends on, for the readout.
    std::string shownKey() const {
        Camera c = camera();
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
        ViewShown v{*scene, step, renderer->params(), images.mine->read()};
        v.scene.camera = camera();
        for (TextureDesc& t : v.scene.textures) t.sampler = renderer->sampler(t.name);
        return v;
    }

    // The scene image at its own size, and the whole window as it is on
    // screen (panel and any error banner included).
    void screenshot(int width, int height) {
        std::string base = options.screenshotDir + "/texmap-" + lab.id + "-" + stem() + "-step" + std::to_string(step);
        saveImage(images.mine->read(), base + ".png");
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        saveImage(readPixels(width, height), base + "-window.png");
        std::printf("screenshot: %s.png (and -window.png)\n", base.c_str());
        if (options.saved) options.saved(base + ".png"), options.saved(base + "-window.png");
    }

    // The program this step and scene need (compiled the first time, or
    // again after a save); false when none has ever compiled.
    bool renderScene(ReloadingPrograms& p, Framebuffer& target) {
        Program* program = p.program(renderer->defines(step));
        if (!program) return false;
        target.bind();
        renderer->draw(*program, step, camera(), target.width(), target.height());
        return true;
    }

    // The scene's image as it fills the window, keeping its aspect.
    void letterbox(int width, int height, int& w, int& h) const {
        float scale = std::min(float(width) / float(scene->width), float(height) / float(scene->height));
        w = std::max(1, int(float(scene->width) * scale)), h = std::max(1, int(float(scene->height) * scale));
    }

    // A golden image has the scene's size: compared with it, so is the scene.
    bool drawsLarge(const Comparison& c) const {
        bool comparing = view.showReference || view.showDifference;
        return !view.pixelExact && !(comparing && c.with == Comparison::With::Golden);
    }

    // Yours at the scene's size always (the S key's screenshot, the
    // readout); at the window's size, and the solution at whichever size is
    // shown, only where shown.
    void renderImages(const Comparison& c, int width, int height) {
        auto drawStart = std::chrono::steady_clock::now();
        renderScene(*program, *images.mine);
        if (readout->active()) {
            glFinish();  // the draw's own time, for the readout
            double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - drawStart).count();
            drawMs = drawMs == 0 ? ms : drawMs * 0.8 + ms * 0.2;
        }
        const bool comparing = c.with == Comparison::With::Solution && (view.showReference || view.showDifference);
        if (!drawsLarge(c)) {
            if (comparing) renderScene(*reference, *images.reference);
            return;
        }
        int w, h;
        letterbox(width, height, w, h);
        if (!images.large || images.large->width() != w || images.large->height() != h) {
            images.large = std::make_unique<Framebuffer>(w, h, scene->format, scene->depth);
            images.largeReference = std::make_unique<Framebuffer>(w, h, scene->format, scene->depth);
        }
        renderScene(*program, *images.large);
        if (comparing) renderScene(*reference, *images.largeReference);
        if (view.showReference || view.showDifference) return;  // what is compared stays as drawn
        images.large->bind();
        if (showRoom) room->drawPictures(*scene, *renderer, camera(), w, h);
        room->drawSegments(inspector.found().segments, camera(), w, h);
    }

    void presentImage(const Comparison& c, int width, int height) {
        int w, h;
        letterbox(width, height, w, h);
        glBindFramebuffer(GL_FRAMEBUFFER, 0);
        glViewport(0, 0, width, height);
        glClearColor(0.08f, 0.08f, 0.09f, 1);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glViewport((width - w) / 2, (height - h) / 2, w, h);
        glDisable(GL_DEPTH_TEST);
        present.use();
        const bool big = drawsLarge(c);
        GLuint mine = (big ? images.large : images.mine)->colorTexture();
        GLuint theirs = c.with == Comparison::With::Solution
                            ? (big ? images.largeReference : images.reference)->colorTexture()
                        : c.with == Comparison::With::Golden ? golden->id()
                                                             : mine;
        glActiveTexture(GL_TEXTURE0);
        glBindTexture(GL_TEXTURE_2D, view.showReference ? theirs : mine);
        glActiveTexture(GL_TEXTURE1);
        glBindTexture(GL_TEXTURE_2D, theirs);
        glActiveTexture(GL_TEXTURE0);
        present.set("image", 0);
        present.set("reference", 1);
        present.set("difference", view.showDifference ? 1 : 0);
        present.set("gain", view.gain);
        square->draw();
    }

    std::string timingText(const Comparison& c) const {
        std::string t = drawsLarge(c) && images.large
                            ? format("%.2f ms/frame at %dx%d (P: %dx%d, as graded)", frameMs, images.large->width(),
                                     images.large->height(), scene->width, scene->height)
                            : format("%.2f ms/frame at %dx%d, as graded (P: fill the window)", frameMs, scene->width,
                                     scene->height);
        if (readout->active())
            t += format("\n%.2f ms to draw at %dx%d (glFinish). %s", drawMs, scene->width, scene->height,
                        readout->text().c_str());
        return t;
    }

    // The room's and the inspector's labels, where their points are drawn.
    void drawLabels(const Comparison& c, int width, int height) {
        if (!drawsLarge(c) || !images.large || view.showReference || view.showDifference) return;
        const int w = images.large->width(), h = images.large->height();
        drawOverlayLabels(*scene, camera(), showRoom, inspector.found(), w, h, float(width - w) / 2,
                          float(height - h) / 2);
    }

    // The panels, in an ImGui frame; what the side panel asked for is done after.
    void drawUi(const Comparison& c, int width, int height) {
        ImGui_ImplOpenGL3_NewFrame();
        ImGui_ImplGlfw_NewFrame();
        ImGui::NewFrame();
        drawErrorBanner(program->error(), width, height, options.lecture);
        PanelRequests asked;
        if (view.panel) {
            PanelView pv{lab,
                         *scene,
                         *renderer,
                         scenePanel,
                         scenes,
                         sceneIndex,
                         step,
                         view.gain,
                         program->error(),
                         timingText(c),
                         c,
                         view.showReference,
                         view.showDifference,
                         options.solution,
                         options.lecture};
            pv.room = scene->pictures.empty() ? nullptr : &showRoom;
            pv.inspects = inspector.available();
            asked = drawRunnerPanel(pv, height);
        }
        if (callsOpen) calls.draw(width, options.lecture, &callsOpen);
        drawLabels(c, width, height);
        if (inspector.active() && !drawInspectionPanel(inspector.found(), width, height, options.lecture))
            inspector.clear(), redraw();  // closed: the rays go too
        ImGui::Render();
        ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
        apply(asked);
    }

    // Files saved, the window resized, a measure come in: true if anything
    // changed what the window shows.
    bool changed(int width, int height) {
        bool any = program->poll();
        if (reloadAsked) reloadAsked = false, program->invalidate(), any = true;
        if (reference && reference->poll()) any = true;
        if (width != lastWidth || height != lastHeight) lastWidth = width, lastHeight = height, any = true;
        // Only where a layer added a measure: the key is a string built each turn.
        if (readout->active() && readout->update(shownKey(), [this] { return shown(); })) any = true;
        return any;
    }

    void reportCompile(int buildsBefore) {
        const bool built = program->builds() != buildsBefore, errorChanged = program->error() != lastError;
        if (built) std::printf("%s: compiled step %d\n", lab.id.c_str(), step);
        if ((built || errorChanged) && options.compiled) options.compiled(program->error());
        if (!errorChanged) return;
        lastError = program->error();
        if (!lastError.empty()) std::fprintf(stderr, "%s", lastError.c_str());
        redraw();
    }

    // One turn of the loop; false once the window is to close. Natively the
    // loop below calls it; in the browser, the page at each display refresh.
    bool frame() {
        // Natively it wakes for input at once, and four times a second to look
        // for saved files; the browser delivers input between frames.
        if (!kWebGl) window.waitEvents(framesToDraw > 0 ? 0.0 : 0.25);
        auto start = std::chrono::steady_clock::now();
        int width, height;
        window.framebufferSize(width, height);
        if (changed(width, height)) redraw();
        if (framesToDraw <= 0 && screenshotIn == 0) return !window.shouldClose();  // nothing changed: draw nothing
        framesToDraw--;
        updateGolden();
        if (recordSetup) recordSetup = false, recordSceneSetup();
        const Inspection& asked = inspector.found();
        if (inspector.stale(inspectKey(asked.x, asked.y))) inspect(asked.x, asked.y);
        const Comparison c = comparison();
        int builds = program->builds();
        renderImages(c, width, height);
        reportCompile(builds);
        presentImage(c, width, height);
        drawUi(c, width, height);
        // After the panel is drawn and before the swap: the window shot shows what is on screen.
        if (screenshotIn > 0 && --screenshotIn == 0) screenshot(width, height);
        window.swapBuffers();
        double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
        frameMs = frameMs * 0.9 + ms * 0.1;
        return !window.shouldClose();
    }

    int loop() {
        while (frame()) {
        }
        return 0;
    }
};

}  // namespace

void reloadStudentFiles() {
    reloadAsked = true;
}

int runLab(const RunOptions& options) {
    const Lab& lab = findLab(options.lab);
    RunOptions o = options;
    if (o.screenshotDir.empty()) o.screenshotDir = projectRoot() + "/screenshots";  // git-ignored
    fs::create_directories(o.screenshotDir);
    // The window is made before ImGui, and ImGui is shut down before it goes.
    auto runner = std::make_unique<Runner>(o, lab);
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGui::GetIO().IniFilename = nullptr;  // no imgui.ini left in the student's folder
    ImGui_ImplGlfw_InitForOpenGL(runner->window.handle(), true);
    ImGui_ImplOpenGL3_Init(kWebGl ? "#version 300 es" : "#version 330 core");
#ifdef __EMSCRIPTEN__
    // The page calls a frame at each display refresh; the runner and ImGui
    // live as long as the page. This does not return.
    emscripten_set_main_loop_arg([](void* r) { static_cast<Runner*>(r)->frame(); }, runner.release(), 0, true);
#endif
    int status = runner->loop();
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    return status;
}

}  // namespace texmap
