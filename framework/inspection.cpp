#include "framework/inspection.h"

#include <cmath>

#include "framework/format.h"

namespace texmap {

std::string showNumbers(const std::vector<double>& v, int digits) {
    auto number = [digits](double x) {
        if (std::isnan(x)) return std::string("NaN");
        if (std::isinf(x)) return std::string(x > 0 ? "inf" : "-inf");
        return format("%.*g", digits, x);
    };
    if (v.size() == 1) return number(v[0]);
    std::string out = "(";
    for (size_t i = 0; i < v.size(); ++i) out += (i ? ", " : "") + number(v[i]);
    return out + ")";
}

std::string inspectionText(const Inspection& in) {
    std::string out = in.heading + "\n";
    if (!in.error.empty()) return out + "  " + in.error + "\n";
    if (!in.covered) return out + "  the object does not cover this pixel: only the background is drawn there\n";
    size_t width = 0;
    for (const InspectedQuantity& q : in.quantities) width = std::max(width, q.name.size());
    for (const InspectedQuantity& q : in.quantities) {
        out += "  " + q.name + std::string(width - q.name.size() + 2, ' ');
        out += q.yours.empty() ? "-" : showNumbers(q.yours, 5);
        if (!q.solution.empty())
            out += (q.differs ? "   DIFFERS, solution " : "   solution ") + showNumbers(q.solution, 5);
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
