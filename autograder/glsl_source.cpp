#include "autograder/glsl_source.h"

#include <algorithm>
#include <cctype>
#include <sstream>

namespace texmap {

namespace {

bool identChar(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

struct Macro {
    std::vector<std::string> params;
    bool functionLike = false;
    std::string body;
};

// A line's expansion stops growing here: macros that double at each level
// would otherwise take the grader's memory, not just its time.
constexpr size_t kMaxExpansion = 1 << 20;

// The identifier at text[i...], or "" when none starts there.
std::string identifierAt(const std::string& text, size_t i) {
    if (i >= text.size() || !identChar(text[i]) || (i > 0 && identChar(text[i - 1]))) return "";
    size_t j = i;
    while (j < text.size() && identChar(text[j])) ++j;
    return text.substr(i, j - i);
}

// A function-like macro's body with each parameter, as a whole token,
// replaced by its argument (no pattern built from the student's text).
std::string substitute(const Macro& macro, const std::vector<std::string>& args) {
    std::string out;
    const std::string& body = macro.body;
    for (size_t i = 0; i < body.size();) {
        std::string word = identifierAt(body, i);
        if (word.empty()) {
            out += body[i++];
            continue;
        }
        auto p = std::find(macro.params.begin(), macro.params.end(), word);
        size_t a = size_t(p - macro.params.begin());
        out += p != macro.params.end() && a < args.size() ? args[a] : word;
        i += word.size();
    }
    return out;
}

// Expands macros in `text` (one line of code), up to a depth that stops a
// self-referencing macro.
std::string expand(const std::string& text, const std::map<std::string, Macro>& macros, int depth = 0) {
    if (depth > 16) return text;
    std::string out;
    bool changed = false;
    for (size_t i = 0; i < text.size();) {
        if (!identChar(text[i]) || (i > 0 && identChar(text[i - 1]))) {
            out += text[i++];
            continue;
        }
        size_t j = i;
        while (j < text.size() && identChar(text[j])) ++j;
        std::string word = text.substr(i, j - i);
        auto m = macros.find(word);
        if (m == macros.end()) {
            out += word, i = j;
            continue;
        }
        if (!m->second.functionLike) {
            out += " " + m->second.body + " ", i = j, changed = true;
            continue;
        }
        size_t k = j;
        while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k]))) ++k;
        if (k >= text.size() || text[k] != '(') {
            out += word, i = j;
            continue;
        }
        // Arguments, split at top-level commas.
        std::vector<std::string> args(1);
        int level = 0;
        size_t p = k + 1;
        for (; p < text.size(); ++p) {
            char c = text[p];
            if (c == '(') level++;
            if (c == ')' && level-- == 0) break;
            if (c == ',' && level == 0)
                args.emplace_back();
            else
                args.back() += c;
        }
        out += " " + substitute(m->second, args) + " ", i = p + 1, changed = true;
        if (out.size() > kMaxExpansion) return text;  // a blow-up: read the line as written
    }
    return changed ? expand(out, macros, depth + 1) : out;
}

std::string collapse(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (std::isspace(static_cast<unsigned char>(c))) {
            if (!out.empty() && out.back() != ' ') out += ' ';
        } else {
            out += c;
        }
    }
    while (!out.empty() && out.back() == ' ') out.pop_back();
    return out;
}

// "#define NAME body" or "#define NAME(a, b) body", read by hand: a regex
// over a student's line of any length could overflow the stack. A line that
// is no well-formed #define is false (the compiler says what is wrong).
bool readDefine(const std::string& line, std::string& name, Macro& macro) {
    size_t i = line.find_first_not_of(" \t");
    if (i == std::string::npos || line[i] != '#') return false;
    i = line.find_first_not_of(" \t", i + 1);
    if (i == std::string::npos || line.compare(i, 6, "define") != 0) return false;
    i += 6;
    if (i >= line.size() || (line[i] != ' ' && line[i] != '\t')) return false;
    i = line.find_first_not_of(" \t", i);
    name = identifierAt(line, i == std::string::npos ? line.size() : i);
    if (name.empty() || std::isdigit(static_cast<unsigned char>(name[0]))) return false;
    i += name.size();
    macro = Macro();
    if (i < line.size() && line[i] == '(') {
        size_t close = line.find(')', i);
        if (close == std::string::npos) return false;
        macro.functionLike = true;
        std::istringstream params(line.substr(i + 1, close - i - 1));
        for (std::string p; std::getline(params, p, ',');) macro.params.push_back(collapse(p));
        i = close + 1;
    }
    size_t body = line.find_first_not_of(" \t", i);
    macro.body = body == std::string::npos ? "" : line.substr(body);
    return true;
}

// Every identifier followed by '(' (spaces between allowed).
std::set<std::string> callsIn(const std::string& body) {
    std::set<std::string> calls;
    for (size_t i = 0; i < body.size();) {
        std::string word = identifierAt(body, i);
        if (word.empty()) {
            ++i;
            continue;
        }
        i += word.size();
        size_t k = i;
        while (k < body.size() && body[k] == ' ') ++k;
        if (k < body.size() && body[k] == '(' && !std::isdigit(static_cast<unsigned char>(word[0]))) calls.insert(word);
    }
    return calls;
}

}  // namespace

std::string stripComments(const std::string& text) {
    std::string out = text;
    for (size_t i = 0; i + 1 < out.size(); ++i) {
        if (out[i] == '/' && out[i + 1] == '/') {
            while (i < out.size() && out[i] != '\n') out[i++] = ' ';
        } else if (out[i] == '/' && out[i + 1] == '*') {
            size_t end = out.find("*/", i + 2);
            end = end == std::string::npos ? out.size() : end + 2;
            for (; i < end; ++i)
                if (out[i] != '\n') out[i] = ' ';
            --i;
        }
    }
    return out;
}

GlslSource readGlsl(const std::string& text) {
    std::map<std::string, Macro> macros;
    std::string code;
    std::istringstream in(stripComments(text));
    for (std::string line; std::getline(in, line);) {
        // A continued #define joins its next line.
        while (!line.empty() && line.back() == '\\') {
            std::string more;
            if (!std::getline(in, more)) break;
            line.pop_back(), line += " " + more;
            code += "\n";
        }
        std::string name;
        Macro macro;
        if (readDefine(line, name, macro)) {
            macros[name] = macro;
            code += "\n";
            continue;
        }
        if (line.find_first_not_of(" \t") != std::string::npos && line[line.find_first_not_of(" \t")] == '#') {
            code += "\n";  // other directives
            continue;
        }
        code += expand(line, macros) + "\n";
    }
    GlslSource source;
    // A definition: TYPE NAME ( ... ) { at brace depth 0.
    int depth = 0, line = 1;
    for (size_t i = 0; i < code.size(); ++i) {
        char c = code[i];
        if (c == '\n') line++;
        if (c == '}') depth--;
        if (c != '{') continue;
        if (depth++ != 0) continue;
        size_t close = code.find_last_not_of(" \t\n", i == 0 ? 0 : i - 1);
        if (close == std::string::npos || code[close] != ')') continue;
        int level = 0;
        size_t open = close;
        for (; open > 0; --open) {
            if (code[open] == ')') level++;
            if (code[open] == '(' && --level == 0) break;
        }
        size_t end = open;
        while (end > 0 && std::isspace(static_cast<unsigned char>(code[end - 1]))) --end;
        size_t start = end;
        while (start > 0 && identChar(code[start - 1])) --start;
        std::string name = code.substr(start, end - start);
        if (name.empty()) continue;
        int bodyDepth = 1;
        size_t j = i + 1;
        for (; j < code.size() && bodyDepth > 0; ++j) {
            if (code[j] == '{') bodyDepth++;
            if (code[j] == '}') bodyDepth--;
        }
        GlslFunction f;
        f.name = name;
        f.body = collapse(code.substr(i + 1, j - i - 2));
        f.line = line;
        f.calls = callsIn(f.body);
        source.functions[name] = f;
    }
    return source;
}

}  // namespace texmap
