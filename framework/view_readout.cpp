#include "framework/view_readout.h"

#include <chrono>

namespace texmap {

static std::map<std::string, ViewMeasure>& measures() {
    static std::map<std::string, ViewMeasure> all;
    return all;
}

void setViewMeasure(const std::string& lab, ViewMeasure measure) {
    measures()[lab] = std::move(measure);
}

static double now() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

ViewReadout::ViewReadout(const std::string& lab) {
    auto it = measures().find(lab);
    if (it != measures().end()) measure_ = it->second;
}

ViewReadout::~ViewReadout() {
    if (running_.valid()) running_.wait();
}

bool ViewReadout::update(const std::string& key, const std::function<ViewShown()>& capture) {
    if (!measure_) return false;
    bool arrived = false;
    if (running_.valid() && running_.wait_for(std::chrono::seconds(0)) == std::future_status::ready) {
        std::string answer = running_.get();
        // An answer for a view no longer shown would mislead: measured again below.
        if (runningKey_ == key) text_ = answer, measuredKey_ = key, arrived = true;
    }
    if (key != key_) key_ = key, changedAt_ = now();
    // A quarter of a second still: a drag measures once, when it stops.
    if (!running_.valid() && key != measuredKey_ && now() - changedAt_ > 0.25) {
        runningKey_ = key;
        running_ = std::async(std::launch::async, [measure = measure_, shown = capture()] {
            try {
                return measure(shown);
            } catch (const std::exception& e) {
                return std::string("Not measured: ") + e.what();
            }
        });
    }
    return arrived;
}

std::string ViewReadout::text() const {
    if (text_.empty()) return "Measuring against the ground truth...";
    return key_ == measuredKey_ ? text_ : text_ + " (the view changed: measuring it)";
}

}  // namespace texmap
