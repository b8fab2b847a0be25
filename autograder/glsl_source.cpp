#include "glsl_source.h"

#include <cctype>
#include <regex>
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
        std::string body = m->second.body;
        for (size_t a = 0; a < m->second.params.size() && a < args.size(); ++a)
            body = std::regex_replace(body, std::regex("\\b" + m->second.params[a] + "\\b"), args[a]);
        out += " " + body + " ", i = p + 1, changed = true;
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
    const std::regex define(R"(^\s*#\s*define\s+([A-Za-z_]\w*)(\(([^)]*)\))?\s*(.*)$)");
    for (std::string line; std::getline(in, line);) {
        // A continued #define joins its next line.
        while (!line.empty() && line.back() == '\\') {
            std::string more;
            if (!std::getline(in, more)) break;
            line.pop_back(), line += " " + more;
            code += "\n";
        }
        std::smatch m;
        if (std::regex_match(line, m, define)) {
            Macro macro;
            macro.functionLike = m[2].matched;
            std::istringstream params(m[3].str());
            for (std::string p; std::getline(params, p, ',');) macro.params.push_back(collapse(p));
            macro.body = m[4];
            macros[m[1]] = macro;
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
        static const std::regex call(R"(([A-Za-z_]\w*)\s*\()");
        for (std::sregex_iterator it(f.body.begin(), f.body.end(), call), e; it != e; ++it) f.calls.insert((*it)[1]);
        source.functions[name] = f;
    }
    return source;
}

std::vector<std::string> forbiddenCalls(const GlslSource& source, const std::string& from,
                                        const std::set<std::string>& forbidden) {
    std::vector<std::string> out;
    std::map<std::string, std::string> path = {{from, from}};  // breadth first: the shortest way to each
    std::vector<std::string> todo = {from};
    for (size_t next = 0; next < todo.size(); ++next) {
        auto f = source.functions.find(todo[next]);
        if (f == source.functions.end()) continue;
        const std::string& here = path[todo[next]];
        for (const std::string& c : f->second.calls) {
            if (forbidden.count(c)) out.push_back(here + " calls " + c + "()");
            if (source.functions.count(c) && !path.count(c)) path[c] = here + " -> " + c, todo.push_back(c);
        }
    }
    return out;
}

}  // namespace texmap
