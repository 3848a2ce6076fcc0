// The one refinement loop: measure, stop when nothing is over the tolerance, propose the next round, refuse a round
// that would pass the face limit, take it. --max-uv-error (project), adaptive and uniform displacement, and the
// rate selection of patch tessellation all run it, so they share one round limit, one face-limit rule (a limit,
// never overshot) and one set of stop reasons in their reports.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>

namespace texmap {

// Rounds at most, by default, for every refinement (each options struct's max_rounds starts here).
inline constexpr int kDefaultMaxRounds = 40;

enum class RefineStop {
  None,        // no refinement was asked for
  Tolerance,   // every element within the tolerance ("tolerance reached")
  Level,       // a uniform refinement reached its level ("uniform level reached")
  FaceLimit,   // the next round would pass max_faces ("face limit")
  RoundLimit,  // max_rounds rounds taken ("round limit")
  RateLimit,   // what is over the tolerance cannot be refined further, e.g. at the maximum rate ("rate limit")
};

// The report's words for each stop ("" for None).
const char* stop_reason(RefineStop s);
// Whether the result meets what was asked (Tolerance or Level; None too: nothing was asked).
inline bool target_met(RefineStop s) { return s == RefineStop::None || s == RefineStop::Tolerance || s == RefineStop::Level; }

struct RefineLimits {
  size_t max_faces = 0;
  int max_rounds = kDefaultMaxRounds;
};

// Runs rounds until a stop, counting them in `rounds`:
//   measure()          -> bool: true while something is over the tolerance (and prepares what propose needs)
//   propose()          -> std::optional<Next>: the next round's result, or nullopt when nothing can be refined more
//   faces(const Next&) -> double: the faces the proposal has (or would make)
//   accept(Next&&)     takes the round (and reports progress)
// `met` is the stop returned when measure() says nothing is left (Tolerance, or Level for uniform refinement).
template <class Next, class Measure, class Propose, class Faces, class Accept>
RefineStop refine_until(const RefineLimits& limits, int& rounds, RefineStop met, Measure&& measure, Propose&& propose,
                        Faces&& faces, Accept&& accept) {
  while (true) {
    if (!measure()) return met;
    if (rounds >= limits.max_rounds) return RefineStop::RoundLimit;
    std::optional<Next> next = propose();
    if (!next) return RefineStop::RateLimit;
    if (faces(*next) > static_cast<double>(limits.max_faces)) return RefineStop::FaceLimit;
    accept(std::move(*next));
    ++rounds;
  }
}

}  // namespace texmap
