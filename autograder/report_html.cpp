#include "autograder/report_html.h"

#include <cstdio>
#include <filesystem>

#include "autograder/result_formats.h"
#include "framework/files.h"

namespace texmap {

static std::string escape(const std::string& s) {
    std::string out;
    for (char c : s) {
        if (c == '<')
            out += "&lt;";
        else if (c == '>')
            out += "&gt;";
        else if (c == '&')
            out += "&amp;";
        else if (c == '"')
            out += "&quot;";
        else
            out += c;
    }
    return out;
}

void writeHtmlReport(const GradeResult& r, const std::string& dir) {
    char total[64];
    std::snprintf(total, sizeof total, "%.2f / %.2f", r.score(), r.maxScore());
    std::string html = R"(<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>Texmap Labs grade</title>
<style>
body { font: 15px/1.4 system-ui, sans-serif; margin: 2em; background: #fafafa; color: #222; }
table { border-collapse: collapse; } td, th { padding: 2px 10px; text-align: left; }
.pass { color: #1a7f37; } .fail { color: #c62828; }
.test { background: #fff; border: 1px solid #ddd; border-radius: 6px; padding: 1em; margin: 1em 0; }
.images { display: flex; gap: 1em; } .images figure { margin: 0; }
.images img { width: 256px; image-rendering: pixelated; border: 1px solid #ccc; background: #888; }
pre { white-space: pre-wrap; background: #f3f3f3; padding: .6em; }
.fix li { margin-bottom: 1em; }
</style></head><body>
<h1>Texmap Labs: )" + std::string(total) +
                       R"(</h1>
<p>Renderer: )" + escape(r.renderer) +
                       R"(</p>
<table><tr><th>lab</th><th>test</th><th>verdict</th><th>points</th></tr>
)";
    for (const auto& t : r.tests) {
        char pts[64];
        std::snprintf(pts, sizeof pts, "%.2f / %.2f", t.score, t.maxScore);
        html += "<tr><td>" + escape(t.lab) + "</td><td><a href=\"#" + escape(t.lab + "-" + t.id) + "\">" +
                escape(t.id) + "</a></td><td class=\"" + (t.verdict == Verdict::Pass ? "pass" : "fail") + "\">" +
                verdictName(t.verdict) + "</td><td>" + pts + "</td></tr>\n";
    }
    html += "</table>\n";
    // What to fix, root causes first (result_formats.h's reportOrder): each
    // with what it explains, linked to the tests' own sections below.
    std::vector<const TestResult*> order = reportOrder(r);
    if (!order.empty()) html += "<h2 id=\"what-to-fix\">What to fix</h2>\n<ol class=\"fix\">\n";
    for (const TestResult* t : order) {
        auto link = [](const TestResult& u) {
            return "<a href=\"#" + escape(u.lab + "-" + u.id) + "\">" + escape(u.lab + " " + u.id) + "</a>";
        };
        html += "<li>" + link(*t) + " <span class=\"fail\">" + verdictName(t->verdict) + "</span><pre>" +
                escape(testText(*t, r.hintLevel)) + "</pre>";
        std::string explained;
        for (const auto& u : r.tests)
            if (explains(*t, u)) explained += (explained.empty() ? "" : ", ") + link(u);
        if (!explained.empty())
            html += "<p>These tests use " + escape(t->name) +
                    " and fail too; grade again once it passes: " + explained + "</p>";
        html += "</li>\n";
    }
    if (!order.empty()) html += "</ol>\n";
    for (const auto& t : r.tests) {
        html += "<div class=\"test\" id=\"" + escape(t.lab + "-" + t.id) + "\"><h2>" + escape(t.lab + " " + t.id) +
                " <span class=\"" + (t.verdict == Verdict::Pass ? "pass" : "fail") + "\">" + verdictName(t.verdict) +
                "</span></h2>\n";
        std::string base = t.lab + "/" + t.id.substr(t.id.find(':') + 1);
        if (t.kind == "image" && std::filesystem::exists(dir + "/" + base + "-yours.png")) {
            html += "<div class=\"images\">";
            for (const char* which : {"expected", "yours", "difference"})
                html += std::string("<figure><img src=\"") + escape(base) + "-" + which + ".png\" alt=\"" + which +
                        "\"><figcaption>" + which + (std::string(which) == "difference" ? " (x8)" : "") +
                        "</figcaption></figure>";
            html += "</div>\n";
        }
        html += "<pre>" + escape(testText(t, r.hintLevel)) + "</pre></div>\n";
    }
    // The tests open this page in a real browser and read how many images loaded.
    html += R"(<script>
window.addEventListener('load', function () {
  var imgs = Array.from(document.images);
  document.body.dataset.imagesLoaded = imgs.filter(function (i) { return i.complete && i.naturalWidth > 0; }).length;
  document.body.dataset.imagesTotal = imgs.length;
});
</script>
</body></html>
)";
    writeFileAtomic(dir + "/index.html", html);
}

}  // namespace texmap
