// Options every mesh-writing command shares, and how a write is reported.
#pragma once

#include "mesh/formats.h"

#include <nlohmann/json_fwd.hpp>

namespace CLI {
class App;
}

namespace texmap::cli {

void add_write_options(CLI::App& sub, WriteOptions& w, bool& in_place);
void print_write_report(const WriteReport& r, const std::string& path);
nlohmann::json write_report_json(const WriteReport& r);

}  // namespace texmap::cli
