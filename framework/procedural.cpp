#include "framework/procedural.h"

#include <algorithm>
#include <cmath>

namespace texmap {

Image makeCheckerboard(int width, int height, int cells) {
    Image image(width, height, 4, false);
    const float dark[4] = {0.1f, 0.1f, 0.12f, 1}, light[4] = {0.95f, 0.9f, 0.8f, 1};
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            bool odd = ((x * cells / width) + (y * cells / height)) % 2;
            image.set(x, y, odd ? dark : light);
        }
    return image;
}

Image makeSinusoid(int width, int height) {
    Image image(width, height, 4, false);
    for (int x = 0; x < width; ++x) {
        const double pi = 3.14159265358979323846;
        float v = float(0.5 + 0.5 * std::cos(2 * pi * (x + 0.5) / 8));
        const float p[4] = {v, v, v, 1};
        for (int y = 0; y < height; ++y) image.set(x, y, p);
    }
    return image;
}

// An "F" in a cell of size c (image coordinates, y down): no rotation or
// mirror of it looks like itself.
static bool inLetterF(int x, int y, int c) {
    auto box = [&](float x0, float y0, float x1, float y1) {
        return x >= x0 * c && x < x1 * c && y >= y0 * c && y < y1 * c;
    };
    return box(0.3f, 0.2f, 0.42f, 0.8f) || box(0.3f, 0.2f, 0.75f, 0.32f) || box(0.3f, 0.45f, 0.62f, 0.57f);
}

Image makeUvGrid(int width, int height, int cells) {
    Image image(width, height, 4, false);
    const int cw = std::max(1, width / cells), ch = std::max(1, height / cells);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            float s = (x + 0.5f) / width, t = (y + 0.5f) / height;
            float p[4] = {s, t, 0.35f, 1};
            bool line = x % cw == 0 || y % ch == 0;
            if (line) p[0] = p[1] = p[2] = 1;
            if (inLetterF(x % cw, y % ch, std::min(cw, ch))) p[0] = p[1] = p[2] = 0.05f;
            image.set(x, y, p);
        }
    return image;
}

std::vector<Image> makeTexelCodeLevels(int width, int height) {
    std::vector<Image> levels;
    for (int level = 0;; ++level) {
        Image image(width, height, 4, true);
        for (int j = 0; j < height; ++j)
            for (int i = 0; i < width; ++i) {
                float p[4] = {(i + 0.5f) / width, (j + 0.5f) / height, level / 16.0f, 1};
                image.set(i, j, p);
            }
        levels.push_back(std::move(image));
        if (width == 1 && height == 1) break;
        width = std::max(1, width / 2), height = std::max(1, height / 2);
    }
    return levels;
}

const std::vector<ProceduralTexture>& proceduralTextures() {
    static const std::vector<ProceduralTexture> list = {
        {"checker", [](int w, int h, int cells) { return std::vector<Image>{makeCheckerboard(w, h, cells)}; }},
        {"uvgrid", [](int w, int h, int cells) { return std::vector<Image>{makeUvGrid(w, h, cells)}; }},
        {"sinusoid", [](int w, int h, int) { return std::vector<Image>{makeSinusoid(w, h)}; }},
        {"texelcode", [](int w, int h, int) { return makeTexelCodeLevels(w, h); }, true},
    };
    return list;
}

const ProceduralTexture* findProcedural(const std::string& name) {
    for (const ProceduralTexture& p : proceduralTextures())
        if (name == p.name) return &p;
    return nullptr;
}

std::string proceduralNames() {
    std::string out;
    const auto& list = proceduralTextures();
    for (size_t i = 0; i < list.size(); ++i)
        out += std::string(i == 0 ? "" : i + 1 == list.size() ? " or " : ", ") + list[i].name;
    return out;
}

}  // namespace texmap
