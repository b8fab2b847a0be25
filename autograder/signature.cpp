#include "autograder/signature.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "framework/error.h"

namespace texmap {

namespace {

struct TypeInfo {
    GlslType type;
    const char* name;
    int components;
};

const TypeInfo kTypes[] = {
    {GlslType::Void, "void", 0},           {GlslType::Float, "float", 1}, {GlslType::Int, "int", 1},
    {GlslType::Bool, "bool", 1},           {GlslType::Vec2, "vec2", 2},   {GlslType::Vec3, "vec3", 3},
    {GlslType::Vec4, "vec4", 4},           {GlslType::IVec2, "ivec2", 2}, {GlslType::IVec3, "ivec3", 3},
    {GlslType::IVec4, "ivec4", 4},         {GlslType::Mat3, "mat3", 9},   {GlslType::Mat4, "mat4", 16},
    {GlslType::Sampler2D, "sampler2D", 1},
};

const TypeInfo& info(GlslType t) {
    return kTypes[int(t)];
}

GlslType parseType(const std::string& word, const std::string& text) {
    for (const TypeInfo& t : kTypes)
        if (word == t.name) return t.type;
    throw Error("function signature '" + text + "': unknown type '" + word + "'");
}

std::string number(double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.7g", x);
    return buf;
}

}  // namespace

const char* glslName(GlslType t) {
    return info(t).name;
}
int componentCount(GlslType t) {
    return info(t).components;
}

bool isIntegral(GlslType t) {
    return t == GlslType::Int || t == GlslType::Bool || t == GlslType::IVec2 || t == GlslType::IVec3 ||
           t == GlslType::IVec4 || t == GlslType::Sampler2D;
}

std::vector<GlslType> Signature::inputs() const {
    std::vector<GlslType> out;
    for (const GlslParam& p : params)
        if (p.in) out.push_back(p.type);
    return out;
}

std::vector<GlslType> Signature::outputs() const {
    std::vector<GlslType> out;
    if (returns != GlslType::Void) out.push_back(returns);
    for (const GlslParam& p : params)
        if (p.out) out.push_back(p.type);
    return out;
}

std::vector<std::string> Signature::outputNames() const {
    std::vector<std::string> out;
    if (returns != GlslType::Void) out.push_back("");
    for (const GlslParam& p : params)
        if (p.out) out.push_back(p.name);
    return out;
}

Signature parseSignature(const std::string& text) {
    Signature s;
    s.text = text;
    size_t open = text.find('('), close = text.rfind(')');
    if (open == std::string::npos || close == std::string::npos || close < open)
        throw Error("function signature '" + text + "': expected TYPE NAME(PARAMS)");
    std::istringstream head(text.substr(0, open));
    std::string type;
    head >> type >> s.name;
    if (s.name.empty()) throw Error("function signature '" + text + "': expected TYPE NAME(PARAMS)");
    s.returns = parseType(type, text);
    if (s.returns == GlslType::Sampler2D) throw Error("function signature '" + text + "': cannot return a sampler");
    std::string list = text.substr(open + 1, close - open - 1);
    std::istringstream params(list);
    for (std::string one; std::getline(params, one, ',');) {
        std::istringstream words(one);
        std::vector<std::string> w;
        for (std::string x; words >> x;) w.push_back(x);
        if (w.empty() && s.params.empty() && list.find_first_not_of(" \t") == std::string::npos) break;
        GlslParam p{};
        size_t k = 0;
        if (w.size() == 3 && (w[0] == "in" || w[0] == "out" || w[0] == "inout")) {
            p.out = w[0] != "in";
            p.in = w[0] != "out";
            k = 1;
        } else if (w.size() != 2) {
            throw Error("function signature '" + text + "': cannot read parameter '" + one + "'");
        } else {
            p.in = true;
        }
        p.type = parseType(w[k], text);
        p.name = w[k + 1];
        if (p.type == GlslType::Void || (p.out && p.type == GlslType::Sampler2D))
            throw Error("function signature '" + text + "': parameter '" + p.name + "' cannot be " + w[k] +
                        (p.out ? " out" : ""));
        s.params.push_back(p);
    }
    return s;
}

std::string showValue(GlslType type, const double* v) {
    switch (type) {
        case GlslType::Void:
            return "nothing";
        case GlslType::Bool:
            return v[0] != 0 ? "true" : "false";
        case GlslType::Float:
        case GlslType::Int:
        case GlslType::Sampler2D:
            return number(v[0]);
        case GlslType::Mat3:
        case GlslType::Mat4: {
            int n = type == GlslType::Mat3 ? 3 : 4;
            std::string s = std::string(glslName(type)) + "(";
            for (int c = 0; c < n; ++c) {
                s += c ? ", (" : "(";
                for (int r = 0; r < n; ++r) s += (r ? ", " : "") + number(v[c * n + r]);
                s += ")";
            }
            return s + ")";
        }
        default: {
            std::string s = "(";
            for (int i = 0; i < componentCount(type); ++i) s += (i ? ", " : "") + number(v[i]);
            return s + ")";
        }
    }
}

}  // namespace texmap
