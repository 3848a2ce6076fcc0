// JSON and one-line descriptions of mapping results, shared by the commands that project.
#pragma once

#include "mapping/project/project_report.h"
#include "mapping/uv_quality.h"
#include "mapping/displace/displace.h"

#include <nlohmann/json_fwd.hpp>

namespace texmap::cli {

std::string describe_surface(const Surface& s);
nlohmann::json surface_json(const Surface& s);
nlohmann::json project_report_json(const ProjectReport& r, const ProjectOptions& opt);
nlohmann::json uv_quality_json(const UVQuality& q);
// Every field of a DisplaceReport (displace and solid --as displace); `uniform`: tolerance_reached is null then.
nlohmann::json displace_report_json(const DisplaceReport& r, bool uniform);

}  // namespace texmap::cli
