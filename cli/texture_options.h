// The options every command that samples a map shares: --filter, --wrap, --channel.
#pragma once

#include "mapping/texture/texture.h"

#include <string>

namespace CLI {
class App;
}

namespace texmap::cli {

struct TextureCli {
  std::string filter = "ewa";
  std::string wrap;  // "" = the command's default (periodic in u for cylinder and sphere mappings)
  int channel = -1;  // -1: all channels (lookup) or the first (height maps)
};

// Adds --filter, --wrap and (when with_channel) --channel to a command.
void add_texture_options(CLI::App& sub, TextureCli& t, bool with_channel);
Filter parse_filter(const TextureCli& t);
// "MODE" for both axes or "U_MODE,V_MODE"; `fallback` when t.wrap is empty.
WrapMode parse_wrap(const TextureCli& t, WrapMode fallback);

// Help text shared by the commands: how filters trade speed for accuracy (README table) and channel choice.
extern const char* const kFilterHelp;

}  // namespace texmap::cli
