// toml_reader.h: the one strict way our TOML files are read (scenes, test
// plans, known mistakes and variants). Every value is checked for its type
// and range, and a key nobody asked for is an error, all named by
// file:line:column: a misspelt key or a "2" where a number belongs must never
// read as a default without a word. Not a schema language: each reader asks
// for its keys in code.
#pragma once
#include <toml++/toml.h>

#include <cmath>
#include <cstdio>
#include <glm/glm.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "framework/error.h"

namespace texmap {

// Parses `text` (from `path`, for messages); a syntax error throws Error at its place.
inline toml::table parseToml(const std::string& text, const std::string& path) {
    try {
        return toml::parse(text, path);
    } catch (const toml::parse_error& e) {
        throw Error(where(path, int(e.source().begin.line), int(e.source().begin.column)) +
                    std::string(e.description()));
    }
}

// Reads one TOML table, remembering which keys were asked for, so finish()
// can reject the rest. `context` prefixes key names in messages ("camera.").
class TomlReader {
  public:
    TomlReader(const toml::table& table, const std::string& path, std::string context)
        : table_(table), path_(path), context_(std::move(context)) {}

    [[noreturn]] void fail(const toml::node& node, const std::string& message) const {
        throw Error(where(path_, int(node.source().begin.line), int(node.source().begin.column)) + message);
    }
    [[noreturn]] void failHere(const std::string& message) const { fail(table_, message); }
    const toml::table& table() const { return table_; }
    const std::string& path() const { return path_; }
    const toml::node* node(const char* key) {
        used_.insert(key);
        return table_.get(key);
    }
    bool has(const char* key) const { return table_.get(key) != nullptr; }
    double number(const char* key, double fallback, double lo, double hi) {
        const toml::node* n = node(key);
        if (!n) return fallback;
        std::optional<double> v = n->value<double>();
        if (!v || n->is_boolean() || n->is_string()) fail(*n, context_ + key + " must be a number");
        if (!(*v >= lo && *v <= hi)) {
            char range[128];
            std::snprintf(range, sizeof range, " = %g is out of range [%g, %g]", *v, lo, hi);
            fail(*n, context_ + key + range);
        }
        return *v;
    }
    int integer(const char* key, int fallback, int lo, int hi) {
        const toml::node* n = node(key);
        if (n && !n->is_integer()) fail(*n, context_ + key + " must be an integer");
        return int(number(key, fallback, lo, hi));
    }
    bool boolean(const char* key, bool fallback) {
        const toml::node* n = node(key);
        if (!n) return fallback;
        if (!n->is_boolean()) fail(*n, context_ + key + " must be true or false");
        return *n->value<bool>();
    }
    std::string string(const char* key, const std::string& fallback, bool required = false) {
        const toml::node* n = node(key);
        if (!n) {
            if (required) failHere("missing required key '" + context_ + key + "'");
            return fallback;
        }
        if (!n->is_string()) fail(*n, context_ + key + " must be a string");
        return *n->value<std::string>();
    }
    // An array of strings (empty when absent).
    std::vector<std::string> strings(const char* key) {
        std::vector<std::string> out;
        const toml::node* n = node(key);
        if (!n) return out;
        const toml::array* list = n->as_array();
        if (!list) fail(*n, context_ + key + " must be an array of strings");
        for (const toml::node& e : *list) {
            if (!e.is_string()) fail(e, context_ + key + " must be an array of strings");
            out.push_back(*e.value<std::string>());
        }
        return out;
    }
    template <int N>
    glm::vec<N, float> vec(const char* key, glm::vec<N, float> fallback) {
        const toml::node* n = node(key);
        if (!n) return fallback;
        const toml::array* a = n->as_array();
        if (!a || a->size() != N) fail(*n, context_ + key + " must be an array of " + std::to_string(N) + " numbers");
        glm::vec<N, float> v;
        for (int i = 0; i < N; ++i) {
            std::optional<double> x = (*a)[size_t(i)].value<double>();
            if (!x || !std::isfinite(*x)) fail((*a)[size_t(i)], context_ + key + " must hold finite numbers");
            v[i] = float(*x);
        }
        return v;
    }
    // [key] as a table, or null when absent.
    const toml::table* subtable(const char* key) {
        const toml::node* n = node(key);
        if (!n) return nullptr;
        if (!n->is_table()) fail(*n, std::string("[") + context_ + key + "] must be a table");
        return n->as_table();
    }
    // [[key]]: an array of tables (empty when absent).
    std::vector<const toml::table*> tables(const char* key) {
        std::vector<const toml::table*> out;
        const toml::node* n = node(key);
        if (!n) return out;
        const toml::array* a = n->as_array();
        if (!a) fail(*n, std::string("'") + context_ + key + "' must be written [[" + context_ + key + "]]");
        for (const toml::node& e : *a) {
            if (!e.is_table()) fail(e, std::string("each [[") + context_ + key + "]] must be a table");
            out.push_back(e.as_table());
        }
        return out;
    }
    // Every key of the table was asked for; else the first other one is an error.
    void finish() const {
        for (auto&& [key, value] : table_)
            if (!used_.count(std::string(key.str())))
                throw Error(where(path_, int(key.source().begin.line), int(key.source().begin.column)) +
                            "unknown key '" + context_ + std::string(key.str()) + "'");
    }

  private:
    const toml::table& table_;
    const std::string& path_;
    std::string context_;
    std::set<std::string> used_;
};

}  // namespace texmap
