#include "raycert/scene/shape.h"

#include "raycert/core/error.h"

namespace raycert {

Tier parse_tier(const std::string& s) {
  if (s == "fast") return Tier::fast;
  if (s == "robust") return Tier::robust;
  if (s == "certified") return Tier::certified;
  if (s == "exact") return Tier::exact;
  throw InputError("--tier", "unknown tier '" + s + "' (fast, robust, certified, exact)");
}

const char* tier_name(Tier t) {
  switch (t) {
    case Tier::fast: return "fast";
    case Tier::robust: return "robust";
    case Tier::certified: return "certified";
    case Tier::exact: return "exact";
  }
  return "?";
}

const char* shape_type_name(const Shape& s) {
  return std::visit([](const auto& sh) { return ShapeTraits<std::decay_t<decltype(sh)>>::name.data(); }, s);
}

Object make_object(std::string id, Shape shape, std::optional<Transform> transform) {
  Object o{std::move(id), std::move(shape), {}, std::move(transform)};
  std::visit(
      [&](const auto& sh) {
        using S = std::decay_t<decltype(sh)>;
        if constexpr (std::is_same_v<typename FastDataFor<S>::type, decltype(fast::prepare<double>(sh))>)
          o.fast.template emplace<shape_index<S>>(fast::prepare<double>(sh));
        else
          o.fast.template emplace<shape_index<S>>();  // built on first use
      },
      o.shape);
  return o;
}

const char* event_kind_name(EventKind k) {
  switch (k) {
    case EventKind::enter: return "enter";
    case EventKind::leave: return "leave";
    case EventKind::touch: return "touch";
    case EventKind::cross: return "cross";
  }
  return "?";
}

Mode parse_mode(const std::string& s) {
  if (s == "first") return Mode::first;
  if (s == "any") return Mode::any;
  if (s == "all") return Mode::all;
  throw InputError("--mode", "unknown mode '" + s + "' (first, any, all)");
}

std::string mode_name(Mode m) {
  switch (m) {
    case Mode::any: return "any";
    case Mode::first: return "first";
    case Mode::all: return "all";
  }
  return "?";
}

unsigned parse_outputs(const std::string& s) {
  unsigned o = 0;
  std::size_t start = 0;
  while (start <= s.size()) {
    const std::size_t end = std::min(s.find(',', start), s.size());
    const std::string w = s.substr(start, end - start);
    if (w == "t") o |= out::t;
    else if (w == "point") o |= out::point;
    else if (w == "normal") o |= out::normal;
    else if (w == "uv") o |= out::uv;
    else if (!w.empty()) throw InputError("--outputs", "unknown output '" + w + "' (t, point, normal, uv)");
    start = end + 1;
  }
  return o;
}

}  // namespace raycert
