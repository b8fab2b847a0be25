#include "autograder/glsl_calls.h"

#include <glslang/Include/intermediate.h>
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ShaderLang.h>

#include <cstddef>
#include <mutex>
#include <sstream>

#include "framework/error.h"

namespace texmap {

namespace {

using namespace glslang;

// The built-ins a rule may name. glslang turns each call of one into an
// operator node, whatever overload (texture(sampler2D, vec2, float) is
// EOpTexture too), so the operator is what is looked for.
const std::map<TOperator, const char*>& builtinNames() {
    static const std::map<TOperator, const char*> names = {
        {EOpReflect, "reflect"},
        {EOpRefract, "refract"},
        {EOpFaceForward, "faceforward"},
        {EOpPow, "pow"},
        {EOpExp, "exp"},
        {EOpExp2, "exp2"},
        {EOpLog, "log"},
        {EOpLog2, "log2"},
        {EOpSqrt, "sqrt"},
        {EOpInverseSqrt, "inversesqrt"},
        {EOpNormalize, "normalize"},
        {EOpLength, "length"},
        {EOpDistance, "distance"},
        {EOpDot, "dot"},
        {EOpCross, "cross"},
        {EOpMix, "mix"},
        {EOpClamp, "clamp"},
        {EOpMatrixInverse, "inverse"},
        {EOpDPdx, "dFdx"},
        {EOpDPdy, "dFdy"},
        {EOpFwidth, "fwidth"},
        {EOpTextureQuerySize, "textureSize"},
        {EOpTextureQueryLod, "textureQueryLod"},
        {EOpTextureQueryLevels, "textureQueryLevels"},
        {EOpTexture, "texture"},
        {EOpTextureProj, "textureProj"},
        {EOpTextureLod, "textureLod"},
        {EOpTextureOffset, "textureOffset"},
        {EOpTextureFetch, "texelFetch"},
        {EOpTextureFetchOffset, "texelFetchOffset"},
        {EOpTextureProjOffset, "textureProjOffset"},
        {EOpTextureLodOffset, "textureLodOffset"},
        {EOpTextureProjLod, "textureProjLod"},
        {EOpTextureProjLodOffset, "textureProjLodOffset"},
        {EOpTextureGrad, "textureGrad"},
        {EOpTextureGradOffset, "textureGradOffset"},
        {EOpTextureProjGrad, "textureProjGrad"},
        {EOpTextureProjGradOffset, "textureProjGradOffset"},
        {EOpTextureGather, "textureGather"},
        {EOpTextureGatherOffset, "textureGatherOffset"},
        {EOpTextureGatherOffsets, "textureGatherOffsets"},
    };
    return names;
}

// GLSL 1.x names a plan may still list; glslang maps them to the same operators.
const std::map<std::string, std::string> kAliases = {{"texture2D", "texture"},
                                                     {"texture2DLod", "textureLod"},
                                                     {"texture2DProj", "textureProj"},
                                                     {"texture2DProjLod", "textureProjLod"}};

// The limits a GL 3.3 driver reports at least (the spec's minimums, raised to
// what Mesa gives), set by name: the struct grows between glslang releases,
// and its default-limits library is not packaged everywhere.
const TBuiltInResource& limits() {
    static const TBuiltInResource r = [] {
        TBuiltInResource l{};
        // Every int limit (all the fields before `limits`; releases add some)
        // a generous 64 first, so no stage's built-in arrays are empty; the
        // ones that matter to our shaders are set below.
        static_assert(offsetof(TBuiltInResource, limits) % sizeof(int) == 0, "ints before the bools");
        int* each = reinterpret_cast<int*>(&l);
        for (size_t i = 0; i < offsetof(TBuiltInResource, limits) / sizeof(int); ++i) each[i] = 64;
        l.maxLights = 8, l.maxClipPlanes = 8, l.maxTextureUnits = 32, l.maxTextureCoords = 32;
        l.maxVertexAttribs = 16, l.maxVertexUniformComponents = 4096, l.maxVaryingFloats = 128;
        l.maxVertexTextureImageUnits = 32, l.maxCombinedTextureImageUnits = 96, l.maxTextureImageUnits = 32;
        l.maxFragmentUniformComponents = 4096, l.maxDrawBuffers = 8, l.maxVertexUniformVectors = 1024;
        l.maxVaryingVectors = 32, l.maxFragmentUniformVectors = 1024, l.maxVertexOutputVectors = 32;
        l.maxFragmentInputVectors = 32, l.minProgramTexelOffset = -8, l.maxProgramTexelOffset = 7;
        l.maxClipDistances = 8, l.maxVaryingComponents = 128, l.maxVertexOutputComponents = 128;
        l.maxFragmentInputComponents = 128, l.maxGeometryInputComponents = 64, l.maxGeometryOutputComponents = 128;
        l.maxSamples = 4, l.maxCullDistances = 8, l.maxCombinedClipAndCullDistances = 8;
        l.limits.nonInductiveForLoops = l.limits.whileLoops = l.limits.doWhileLoops = true;
        l.limits.generalUniformIndexing = l.limits.generalAttributeMatrixVectorIndexing = true;
        l.limits.generalVaryingIndexing = l.limits.generalSamplerIndexing = true;
        l.limits.generalVariableIndexing = l.limits.generalConstantMatrixVectorIndexing = true;
        return l;
    }();
    return r;
}

class Collector : public TIntermTraverser {
  public:
    Collector(GlslCallGraph& graph, const std::vector<std::string>& names) : graph_(graph), names_(names) {}

    bool visitAggregate(TVisit, TIntermAggregate* node) override {
        if (node->getOp() == EOpFunction) {
            current_ = node->getName().c_str();
            GlslCallGraph::Function& f = graph_.functions[current_];
            f.name = current_.substr(0, current_.find('('));
            f.where = where(node->getLoc());
            return true;
        }
        if (node->getOp() == EOpFunctionCall && node->isUserDefined() && !current_.empty())
            graph_.functions[current_].calls.insert(node->getName().c_str());
        note(node->getOp(), node->getLoc());
        return true;
    }
    bool visitUnary(TVisit, TIntermUnary* node) override { return note(node->getOp(), node->getLoc()), true; }
    bool visitBinary(TVisit, TIntermBinary* node) override { return note(node->getOp(), node->getLoc()), true; }

  private:
    GlslCallGraph& graph_;
    const std::vector<std::string>& names_;
    std::string current_;  // the function being walked; "" at global scope

    void note(TOperator op, const TSourceLoc& loc) {
        auto name = builtinNames().find(op);
        if (name == builtinNames().end() || current_.empty()) return;
        graph_.functions[current_].builtins.emplace(name->second, where(loc));
    }
    std::string where(const TSourceLoc& loc) const {
        // String 0 is the preamble; a student's own #line may name any number.
        bool known = loc.string >= 1 && size_t(loc.string) <= names_.size();
        return (known ? names_[size_t(loc.string - 1)] : std::string("<preamble>")) + ":" + std::to_string(loc.line);
    }
};

// glslang's messages ("ERROR: 2:14: 'x' : undeclared identifier") with the
// string number replaced by its file; the first few only.
std::string mappedLog(const std::string& log, const std::vector<std::string>& names) {
    std::istringstream in(log);
    std::string out;
    int kept = 0;
    for (std::string line; std::getline(in, line) && kept < 5;) {
        const std::string tag = "ERROR: ";
        if (line.compare(0, tag.size(), tag) != 0) continue;
        std::string rest = line.substr(tag.size());
        size_t colon = rest.find(':');
        size_t n = 0;
        bool number = colon != std::string::npos && colon > 0 && colon < 9;
        for (size_t i = 0; number && i < colon; ++i) number = std::isdigit(static_cast<unsigned char>(rest[i]));
        if (number) n = std::stoul(rest.substr(0, colon));
        if (number && n >= 1 && n <= names.size()) rest = names[n - 1] + rest.substr(colon);
        out += (kept++ ? "; " : "") + rest;
    }
    while (!out.empty() && (out.back() == ' ' || out.back() == '.')) out.pop_back();
    return out.empty() ? "glslang could not read the program" : out;
}

// Backslash-newline removed, as GLSL 4.20 and Mesa at every version read it
// (glslang takes it only from 4.20): the lines it joined come back after the
// joined line, so every later line keeps its number.
std::string spliceLines(const std::string& text) {
    if (text.compare(0, 3, "\xEF\xBB\xBF") == 0)
        return spliceLines(text.substr(3));  // a BOM, as compileProgram drops it
    std::string out;
    out.reserve(text.size() + 1);
    int pending = 0;
    for (size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '\\' && i + 1 < text.size() && (text[i + 1] == '\n' || text.compare(i + 1, 2, "\r\n") == 0)) {
            i += text[i + 1] == '\n' ? 1 : 2;
            ++pending;
            continue;
        }
        out += text[i];
        if (text[i] == '\n') out.append(size_t(pending), '\n'), pending = 0;
    }
    return out + std::string(size_t(pending), '\n');
}

}  // namespace

void prepareCallGraphs() {
    readCallGraph("#version 330 core\n", {{"<warm-up>", "void warmUp() {}\n"}});
}

bool isTrackedBuiltin(const std::string& name) {
    if (kAliases.count(name)) return true;
    for (const auto& [op, known] : builtinNames())
        if (name == known) return true;
    return false;
}

GlslCallGraph readCallGraph(const std::string& preamble, const std::vector<ShaderFile>& files) {
    static std::once_flag initialised;
    std::call_once(initialised, [] { InitializeProcess(); });  // process-wide tables, kept until exit
    // String 0 is the preamble, string k file k; each file ends its last
    // line, as compileProgram's "#line" lines do, so a // comment there
    // cannot swallow the next file's first line.
    std::vector<std::string> names, texts = {preamble};
    for (const ShaderFile& f : files) names.push_back(f.path), texts.push_back(spliceLines(f.text) + "\n");
    std::vector<const char*> strings, labels = {"<preamble>"};
    std::vector<int> lengths;
    for (const std::string& t : texts) strings.push_back(t.c_str()), lengths.push_back(int(t.size()));
    for (const std::string& n : names) labels.push_back(n.c_str());
    TShader shader(EShLangFragment);
    shader.setStringsWithLengthsAndNames(strings.data(), lengths.data(), labels.data(), int(strings.size()));
    // Forward compatible off, as the driver compiles: deprecated built-ins parse too.
    if (!shader.parse(&limits(), 330, ECoreProfile, false, false, EShMsgDefault))
        throw Error(mappedLog(shader.getInfoLog(), names));
    GlslCallGraph graph;
    Collector collector(graph, names);
    if (TIntermNode* root = shader.getIntermediate()->getTreeRoot()) root->traverse(&collector);
    return graph;
}

std::string glslDialectErrors(GlslDialect dialect, bool fragment, const std::string& defines,
                              const std::vector<ShaderFile>& files) {
    static std::once_flag initialised;
    std::call_once(initialised, [] { InitializeProcess(); });
    std::vector<std::string> names, texts = {versionPreamble(dialect) + defines};
    for (const ShaderFile& f : files) names.push_back(f.path), texts.push_back(spliceLines(f.text) + "\n");
    std::vector<const char*> strings, labels = {"<preamble>"};
    std::vector<int> lengths;
    for (const std::string& t : texts) strings.push_back(t.c_str()), lengths.push_back(int(t.size()));
    for (const std::string& n : names) labels.push_back(n.c_str());
    TShader shader(fragment ? EShLangFragment : EShLangVertex);
    shader.setStringsWithLengthsAndNames(strings.data(), lengths.data(), labels.data(), int(strings.size()));
    const bool es = dialect == GlslDialect::Es300;
    // The version line in string 0 decides; forward compatible as a strict driver is.
    if (shader.parse(&limits(), es ? 300 : 330, es ? EEsProfile : ECoreProfile, false, true, EShMsgDefault)) return "";
    return mappedLog(shader.getInfoLog(), names);
}

std::vector<std::string> forbiddenCalls(const GlslCallGraph& graph, const std::string& from,
                                        const std::set<std::string>& forbidden, const std::set<std::string>& stopAt) {
    std::set<std::string> wanted;
    for (const std::string& f : forbidden) wanted.insert(kAliases.count(f) ? kAliases.at(f) : f);
    std::vector<std::string> out;
    std::map<std::string, std::string> path;  // signature -> the shortest way there, breadth first
    std::vector<std::string> todo;
    for (const auto& [signature, f] : graph.functions)
        if (f.name == from) path[signature] = from, todo.push_back(signature);
    for (size_t next = 0; next < todo.size(); ++next) {
        const GlslCallGraph::Function& f = graph.functions.at(todo[next]);
        const std::string here = path[todo[next]];
        for (const auto& [builtin, at] : f.builtins)
            if (wanted.count(builtin)) out.push_back(here + " calls " + builtin + "() at " + at);
        for (const std::string& callee : f.calls)
            if (graph.functions.count(callee) && !path.count(callee) && !stopAt.count(graph.functions.at(callee).name))
                path[callee] = here + " -> " + graph.functions.at(callee).name, todo.push_back(callee);
    }
    return out;
}

}  // namespace texmap
