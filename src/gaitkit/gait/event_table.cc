#include "gaitkit/gait/event_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include "gaitkit/util/csv_writer.h"
#include "gaitkit/util/units.h"

namespace gaitkit {
namespace {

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

std::string EventsCsv(const GaitAnalysis& a, const std::vector<double>& time_s) {
  CsvWriter csv(kEventsCsvHeader);
  const int n = static_cast<int>(time_s.size());
  const double dt = n > 1 ? (time_s.back() - time_s.front()) / (n - 1) : 1;
  auto nearest_frame = [&](double t) {
    return n == 0 ? 0
                  : static_cast<int>(std::clamp(std::lround((t - time_s.front()) / dt), 0L,
                                                static_cast<long>(n - 1)));
  };
  for (std::size_t l = 0; l < a.legs.size(); ++l) {
    const LegGait& g = a.legs[l];
    const ContactEvents& c = g.contacts;
    // (time, touchdown?, how it was timed)
    std::vector<std::tuple<double, bool, EventTiming>> events;
    for (std::size_t i = 0; i < c.touchdown_s.size(); ++i) {
      if (i < g.touchdown_observed.size() && !g.touchdown_observed[i]) continue;
      events.emplace_back(c.touchdown_s[i], true, c.touchdown_timing[i]);
    }
    for (std::size_t i = 0; i < c.liftoff_s.size(); ++i) {
      if (i < g.liftoff_observed.size() && !g.liftoff_observed[i]) continue;
      events.emplace_back(c.liftoff_s[i], false, c.liftoff_timing[i]);
    }
    std::sort(events.begin(), events.end());
    for (const auto& [t, touchdown, how] : events) {
      const Stride* s = StrideAt(a, static_cast<int>(l), t, touchdown);
      csv.Text(g.name).Text(touchdown ? "touchdown" : "liftoff").Fixed(t, 5);
      csv.Int(nearest_frame(t)).Text(EventTimingName(how));
      s ? csv.Int(s->index) : csv.Empty();
      csv.Quoted(s ? s->status : "partial").EndRow();  // a reason may hold commas
    }
  }
  return csv.Take();
}

std::string StepsCsv(const GaitAnalysis& a) {
  CsvWriter csv(kStepsCsvHeader);
  for (const Step& s : a.steps) {
    csv.Text(a.legs[s.from_leg].name).Text(a.legs[s.to_leg].name);
    csv.Fixed(s.from_touchdown_s, 5).Fixed(s.touchdown_s, 5);
    csv.Fixed(s.length_m * kMToMm, 3).Fixed(s.duration_s, 5).EndRow();
  }
  return csv.Take();
}

}  // namespace gaitkit
