#include "gaitkit/gait/event_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "gaitkit/util/units.h"

namespace gaitkit {
namespace {

std::string Fixed(double v, int decimals) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

// The whole stride (kept or kept out) of leg `leg` that has an event at time t.
const Stride* StrideAt(const GaitAnalysis& a, int leg, double t, bool touchdown) {
  auto match = [&](const Stride& s) {
    if (s.leg != leg) return false;
    if (touchdown) return s.touchdown_s == t || s.next_touchdown_s == t;
    return s.liftoff_s == t;
  };
  // A touchdown ends one stride and opens the next: name the one it opens when there is one.
  const Stride* found = nullptr;
  for (const std::vector<Stride>* list : {&a.strides, &a.kept_out}) {
    for (const Stride& s : *list) {
      if (!match(s)) continue;
      if (!found || s.touchdown_s == t) found = &s;
    }
  }
  return found;
}

}  // namespace

std::string EventsCsv(const GaitAnalysis& a) {
  std::string out = std::string(kEventsCsvHeader) + "\n";
  for (std::size_t l = 0; l < a.legs.size(); ++l) {
    const LegGait& g = a.legs[l];
    const ContactEvents& c = g.contacts;
    // (time, touchdown?, refined?)
    std::vector<std::tuple<double, bool, bool>> events;
    for (std::size_t i = 0; i < c.touchdown_s.size(); ++i) {
      if (i < g.touchdown_observed.size() && !g.touchdown_observed[i]) continue;
      events.emplace_back(c.touchdown_s[i], true,
                          i < c.touchdown_refined.size() && c.touchdown_refined[i]);
    }
    for (std::size_t i = 0; i < c.liftoff_s.size(); ++i) {
      if (i < g.liftoff_observed.size() && !g.liftoff_observed[i]) continue;
      events.emplace_back(c.liftoff_s[i], false,
                          i < c.liftoff_refined.size() && c.liftoff_refined[i]);
    }
    std::sort(events.begin(), events.end());
    for (const auto& [t, touchdown, refined] : events) {
      const Stride* s = StrideAt(a, static_cast<int>(l), t, touchdown);
      out += g.name + "," + (touchdown ? "touchdown" : "liftoff") + "," + Fixed(t, 5) + "," +
             (refined ? "height_refined" : "speed_threshold") + "," +
             (s ? std::to_string(s->index) : "") + "," + (s ? s->status : "partial") + "\n";
    }
  }
  return out;
}

std::string StepsCsv(const GaitAnalysis& a) {
  std::string out = std::string(kStepsCsvHeader) + "\n";
  for (const Step& s : a.steps) {
    out += a.legs[s.from_leg].name + "," + a.legs[s.to_leg].name + "," +
           Fixed(s.from_touchdown_s, 5) + "," + Fixed(s.touchdown_s, 5) + "," +
           Fixed(s.length_m * kMToMm, 3) + "," + Fixed(s.duration_s, 5) + "\n";
  }
  return out;
}

}  // namespace gaitkit
