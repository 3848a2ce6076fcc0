// The intermediate surfaces: one line per surface in `Surface`. Names, option checks, fitting and the report all
// come from this list (a new surface is its header and one line here).
#pragma once

#include "box.h"
#include "cylinder.h"
#include "mesh_surface.h"
#include "plane.h"
#include "sphere.h"
#include "torus.h"

#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <variant>

namespace texmap {

using Surface = std::variant<PlaneSurface, CylinderSurface, SphereSurface, BoxSurface, TorusSurface, MeshSurface>;

namespace surface_detail {
template <size_t... I>
std::optional<size_t> index_of(std::string_view name, std::index_sequence<I...>) {
  std::optional<size_t> out;
  ((name == std::variant_alternative_t<I, Surface>::name ? (out = I, true) : false) || ...);
  return out;
}
template <size_t... I>
Surface fit_at(size_t k, const FitInput& in, const ProjectOptions& opt, std::index_sequence<I...>) {
  Surface s;
  ((k == I ? (s = std::variant_alternative_t<I, Surface>::fit(in, opt), true) : false) || ...);
  return s;
}
template <size_t... I>
std::vector<std::string> names(std::index_sequence<I...>, unsigned pin) {
  std::vector<std::string> out;
  ((pin == 0 || (std::variant_alternative_t<I, Surface>::accepts & pin) ? (out.emplace_back(std::variant_alternative_t<I, Surface>::name), 0) : 0),
   ...);
  return out;
}
template <size_t... I>
unsigned accepts_at(size_t k, std::index_sequence<I...>) {
  unsigned a = 0;
  ((k == I ? (a = std::variant_alternative_t<I, Surface>::accepts, true) : false) || ...);
  return a;
}
using Indices = std::make_index_sequence<std::variant_size_v<Surface>>;
}  // namespace surface_detail

// The index in `Surface` of the surface called `name`, if any.
inline std::optional<size_t> surface_index(std::string_view name) { return surface_detail::index_of(name, surface_detail::Indices{}); }
// Every surface's name, in the registry's order; with pin != 0, only those that read that option.
inline std::vector<std::string> surface_name_list(unsigned pin = 0) { return surface_detail::names(surface_detail::Indices{}, pin); }
// The same joined: "plane, cylinder, ...".
inline std::string surface_names(unsigned pin = 0) {
  std::string out;
  for (const std::string& n : surface_name_list(pin)) out += (out.empty() ? "" : ", ") + n;
  return out;
}
inline unsigned surface_accepts(size_t index) { return surface_detail::accepts_at(index, surface_detail::Indices{}); }
inline Surface fit_surface_at(size_t index, const FitInput& in, const ProjectOptions& opt) {
  return surface_detail::fit_at(index, in, opt, surface_detail::Indices{});
}

inline const char* surface_name(const Surface& s) {
  return std::visit([](const auto& x) { return std::decay_t<decltype(x)>::name; }, s);
}
inline const Frame& surface_frame(const Surface& s) {
  return std::visit([](const auto& x) -> const Frame& { return x.frame; }, s);
}
inline double u_period(const Surface& s) { return std::visit([](const auto& x) { return x.u_period(); }, s); }
inline double v_period(const Surface& s) { return std::visit([](const auto& x) { return x.v_period(); }, s); }
inline std::vector<SurfaceField> surface_fields(const Surface& s) { return std::visit([](const auto& x) { return x.fields(); }, s); }

}  // namespace texmap
