#include "raycert/scene/shape.h"

#include "raycert/core/error.h"
#include "raycert/scene/bounds.h"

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
  Object o{std::move(id), std::move(shape), {}, std::move(transform), nullptr};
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

const char* csg_op_name(CsgOp op) {
  switch (op) {
    case CsgOp::union_: return "union";
    case CsgOp::intersection: return "intersection";
    case CsgOp::difference: return "difference";
  }
  return "?";
}

bool csg_operand(const Object& o) {
  return o.is_csg() || std::visit([](const auto& sh) { return ShapeTraits<std::decay_t<decltype(sh)>>::solid; }, o.shape);
}

Object make_csg(std::string id, CsgOp op, std::vector<Object> children, const std::string& field) {
  if (children.empty()) throw InputError(field + ".children", "a csg object needs at least one child");
  auto c = std::make_shared<Csg>();
  c->op = op;
  for (std::size_t i = 0; i < children.size(); ++i) {
    const Object& ch = children[i];
    if (!csg_operand(ch))
      throw InputError(field + ".children[" + std::to_string(i) + "]",
                       std::string("a csg child must be a solid (") + csg_solid_names() + ") or csg, got " +
                           shape_type_name(ch.shape));
    c->leaves += ch.is_csg() ? ch.csg->leaves : 1;
  }
  c->children = std::move(children);
  c->refresh_bounds();
  Object o;
  o.id = std::move(id);
  o.csg = std::move(c);
  return o;
}

void Csg::refresh_bounds() {
  const auto b = csg_bounds(*this);
  bounded = b.has_value();
  if (b) {
    box_lo = b->lo;
    box_hi = b->hi;
  }
}

std::string csg_solid_names() {
  std::string s;
  for_each_shape([&](auto t) {
    using S = typename decltype(t)::type;
    if (ShapeTraits<S>::solid) s += std::string(s.empty() ? "" : ", ") + std::string(ShapeTraits<S>::name);
  });
  return s;
}

const char* object_type_name(const Object& o) { return o.is_csg() ? "csg" : shape_type_name(o.shape); }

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
