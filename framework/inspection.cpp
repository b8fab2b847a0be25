#include "framework/inspection.h"

#include <cmath>

#include "framework/format.h"

namespace texmap {

namespace {

std::string number(double x) {
    if (std::isnan(x)) return "NaN";
    if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
    return format("%.5g", x);
}

std::string numbers(const std::vector<double>& v) {
    if (v.size() == 1) return number(v[0]);
    std::string out = "(";
    for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + number(v[i]);
    return out + ")";
}

}  // namespace

std::string inspectionText(const Inspection& in) {
    std::string out = in.heading + "\n";
    if (!in.error.empty()) return out + "  " + in.error + "\n";
    if (!in.covered) return out + "  the object does not cover this pixel: only the background is drawn there\n";
    size_t width = 0;
    for (const InspectedQuantity& q : in.quantities) width = std::max(width, q.name.size());
    for (const InspectedQuantity& q : in.quantities) {
        out += "  " + q.name + std::string(width - q.name.size() + 2, ' ');
        out += q.yours.empty() ? "-" : numbers(q.yours);
        if (!q.solution.empty()) out += (q.differs ? "   DIFFERS, solution " : "   solution ") + numbers(q.solution);
        if (!q.note.empty()) out += "   " + q.note;
        out += "\n";
    }
    if (!in.checks.empty()) out += "  checks that need no answer:\n";
    for (const InspectedCheck& c : in.checks)
        out += std::string(c.holds ? "    ok    " : "    FAILS ") + c.what + (c.detail.empty() ? "" : ": " + c.detail) +
               "\n";
    return out;
}

}  // namespace texmap
