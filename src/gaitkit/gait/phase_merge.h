#pragma once

// Repairs of a per-frame contact state (true: the foot is down) before events are read off it.
//
// MergeShortRuns: every run of one state shorter than `min_frames` that is bounded by the
// other state on both sides is absorbed by its neighbours, the shortest first, repeatedly,
// until no such run is left. A single pass that flips alternate runs (the old rule) can leave
// a short run behind, or make a new one by joining two; on chattering input that became a
// whole stride with a 13 ms stance. Runs that touch the clip's first or last frame are cut by
// the clip, their length unknown, and are left alone.
//
// MergeSameFootprint: a "swing" between two stances whose footprints (median foot X over each
// stance's frames) lie within `same_footprint_m` of each other is no swing: the foot came back
// to where it stood (a marker glitch, a shuffle, a fit wobble). The two stances and the gap
// become one stance. A swing that moves the foot forward by a stride is never merged.

#include <Eigen/Core>
#include <vector>

namespace gaitkit {

// Returns the number of runs absorbed.
int MergeShortRuns(std::vector<bool>* state, int min_frames);

int MergeSameFootprint(std::vector<bool>* contact, const std::vector<Eigen::Vector2d>& foot_m,
                       double same_footprint_m);

}  // namespace gaitkit
