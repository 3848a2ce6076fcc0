// JSON and one-line descriptions of mapping results, shared by the commands that project.
#pragma once

#include "mapping/project_options.h"
#include "mapping/uv_quality.h"

#include <nlohmann/json.hpp>

namespace texmap::cli {

std::string describe_surface(const Surface& s);
nlohmann::json surface_json(const Surface& s);
nlohmann::json project_report_json(const ProjectReport& r, const ProjectOptions& opt);
nlohmann::json uv_quality_json(const UVQuality& q);

}  // namespace texmap::cli
