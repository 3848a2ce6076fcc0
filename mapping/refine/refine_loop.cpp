#include "refine_loop.h"

namespace texmap {

const char* stop_reason(RefineStop s) {
  switch (s) {
    case RefineStop::None: return "";
    case RefineStop::Tolerance: return "tolerance reached";
    case RefineStop::Level: return "uniform level reached";
    case RefineStop::FaceLimit: return "face limit";
    case RefineStop::RoundLimit: return "round limit";
    case RefineStop::RateLimit: return "rate limit";
  }
  return "";
}

}  // namespace texmap
