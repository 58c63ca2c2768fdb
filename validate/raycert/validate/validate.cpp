#include "raycert/validate/validate.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "raycert/core/error.h"
#include "raycert/core/ulp.h"
#include "raycert/exact/trace.h"

namespace raycert::validation {

const char* verdict_name(Verdict v) {
  switch (v) {
    case Verdict::agree: return "agree";
    case Verdict::t_off: return "t_off";
    case Verdict::false_hit: return "false_hit";
    case Verdict::false_miss: return "false_miss";
    case Verdict::wrong_object: return "wrong_object";
    case Verdict::wrong_prim: return "wrong_prim";
    case Verdict::point_off: return "point_off";
    case Verdict::normal_off: return "normal_off";
    case Verdict::uv_off: return "uv_off";
    case Verdict::degenerate_agree: return "degenerate_agree";
    case Verdict::degenerate_differs: return "degenerate_differs";
    case Verdict::malformed: return "malformed";
  }
  return "?";
}

Precision parse_precision(const std::string& s) {
  if (s == "float64") return Precision::float64;
  if (s == "float32") return Precision::float32;
  throw InputError("--precision", "unknown '" + s + "' (float32, float64)");
}

Against parse_against(const std::string& s) {
  if (s == "seen") return Against::seen;
  if (s == "given") return Against::given;
  throw InputError("--against", "unknown '" + s + "' (seen, given)");
}

const char* precision_name(Precision p) { return p == Precision::float32 ? "float32" : "float64"; }
const char* against_name(Against a) { return a == Against::seen ? "seen" : "given"; }

namespace {

double epsilon_of(Precision p) {
  return p == Precision::float32 ? double(std::numeric_limits<float>::epsilon())
                                 : std::numeric_limits<double>::epsilon();
}

constexpr double degrees_per_radian = 57.295779513082320876798154814105;

double to_precision(double x, Precision p) { return p == Precision::float32 ? double(to_float(x)) : x; }

// The spacing of the tracer's numbers at |x| (the smallest subnormal at 0).
double ulp_at(double x, Precision p) {
  x = std::abs(x);
  if (p == Precision::float32) {
    const float f = to_float(x);
    return double(std::nextafter(f, std::numeric_limits<float>::infinity())) - double(f);
  }
  return std::nextafter(x, std::numeric_limits<double>::infinity()) - x;
}

// Angle between two directions in degrees, atan2(|a × b|, a · b): accurate for small angles
// (an arccos of a dot product is not); as lines, up to sign (|a · b|). A zero vector is 90°.
double angle_deg(const Vec3d& a, const Vec3d& b, bool as_line) {
  const Vec3d c = cross(a, b);
  const double s = std::sqrt(dot(c, c)), d = as_line ? std::abs(dot(a, b)) : dot(a, b);
  if (s == 0 && d == 0) return 90;
  return std::atan2(s, d) * degrees_per_radian;
}

// Shapes whose u (and, for the torus, v) is an angle / 2π in [0, 1): distances wrap.
bool u_periodic(const Object& o) {
  return !o.is_csg() && (std::holds_alternative<Sphere>(o.shape) || std::holds_alternative<Torus>(o.shape) ||
                         std::holds_alternative<SurfaceOfRevolution>(o.shape) ||
                         std::holds_alternative<Cylinder>(o.shape) || std::holds_alternative<Cone>(o.shape));
}
bool v_periodic(const Object& o) { return !o.is_csg() && std::holds_alternative<Torus>(o.shape); }

bool is_mesh(const Object& o) { return !o.is_csg() && std::holds_alternative<Mesh>(o.shape); }

double param_distance(double a, double b, bool periodic) {
  const double d = std::abs(a - b);
  return periodic ? std::min(d, std::abs(1 - d)) : d;
}

}  // namespace

double Options::angle_tolerance_deg() const {
  return std::isnan(tol_angle_deg) ? 1024 * epsilon_of(precision) * degrees_per_radian : tol_angle_deg;
}
double Options::uv_tolerance() const { return std::isnan(tol_uv) ? 1024 * epsilon_of(precision) : tol_uv; }

Ray rounded(const Ray& r, Precision p) {
  if (p == Precision::float64) return r;
  Ray s = r;
  for (int i = 0; i < 3; ++i) {
    s.origin[i] = to_precision(r.origin[i], p);
    s.dir[i] = to_precision(r.dir[i], p);
  }
  s.tmin = to_precision(r.tmin, p);
  s.tmax = to_precision(r.tmax, p);
  return s;
}

Judge::Judge(const Scene& scene, Options opt) : scene_(scene), opt_(opt) {
  ids_.reserve(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) ids_.emplace_back(scene.objects[i].id, i);
  std::sort(ids_.begin(), ids_.end());
}

std::optional<std::size_t> Judge::object_index(std::string_view id) const {
  const auto it = std::lower_bound(ids_.begin(), ids_.end(), std::pair<std::string_view, std::size_t>(id, 0));
  if (it == ids_.end() || it->first != id) return std::nullopt;
  return it->second;
}

double Judge::t_ulp(double claimed, double exact) const {
  if (!std::isfinite(claimed)) return std::numeric_limits<double>::infinity();
  // The exact t is the correctly rounded double; rounded again to float it is the nearest
  // float except where the double is exactly halfway between two floats (docs/validate.md).
  if (opt_.precision == Precision::float32)
    return double(ulp_distance(to_float(claimed), to_float(exact)));
  return double(ulp_distance(claimed, exact));
}

bool Judge::meets_at(const Ray& r, std::size_t obj, std::optional<long> prim, double t) const {
  const Object& o = scene_.objects[obj];
  const Query all{Mode::all, out::t};
  if (prim && !o.is_csg()) {
    if (const auto* m = std::get_if<Mesh>(&o.shape)) {
      if (*prim < 0 || std::size_t(*prim) >= m->triangle_count()) return false;
      // the one triangle, posed as the mesh is
      const std::size_t k = std::size_t(*prim);
      const Object tri = make_object(o.id, Shape(trusted_triangle(m->corner(k, 0), m->corner(k, 1), m->corner(k, 2))),
                                     o.transform);
      for (const Event& e : crossings(tri, r, all, Tier::certified).events)
        if (e.hit.t == t) return true;
      return false;
    }
  }
  for (const Event& e : crossings(o, r, all, Tier::certified).events)
    if (e.hit.t == t) return true;
  return false;
}

void Judge::judge_outputs(const Ray& r, const Claim& c, const SceneHit& h, Judgement& j) const {
  const Precision p = opt_.precision;
  const Object& o = scene_.objects[h.object];
  if (c.point && (h.hit.has & out::point)) {
    const Vec3d& x = h.hit.point;
    const double scale = std::max({std::abs(x.x), std::abs(x.y), std::abs(x.z), std::abs(r.origin.x),
                                   std::abs(r.origin.y), std::abs(r.origin.z)});
    double d = 0;
    for (int i = 0; i < 3; ++i) d = std::max(d, std::abs((*c.point)[i] - x[i]));
    j.point_ulp = std::isfinite(d) ? d / ulp_at(scale, p) : std::numeric_limits<double>::infinity();
    if (!(j.point_ulp <= opt_.tol_ulp)) {
      j.verdict = Verdict::point_off;
      return;
    }
  }
  if (c.normal && (h.hit.has & out::normal)) {
    j.angle_deg = angle_deg(*c.normal, h.hit.normal, opt_.normal_as_line);
    if (!(j.angle_deg <= opt_.angle_tolerance_deg())) {
      j.verdict = Verdict::normal_off;
      return;
    }
  }
  if (c.uv && (h.hit.has & out::uv)) {
    j.uv_err = std::max(param_distance((*c.uv)[0], h.hit.u, u_periodic(o)),
                        param_distance((*c.uv)[1], h.hit.v, v_periodic(o)));
    if (!(j.uv_err <= opt_.uv_tolerance())) {
      j.verdict = Verdict::uv_off;
      return;
    }
  }
  j.verdict = Verdict::agree;
}

namespace {
unsigned claimed_outputs(const Claim& c) {
  unsigned outputs = out::t;
  if (c.point) outputs |= out::point;
  if (c.normal) outputs |= out::normal;
  if (c.uv) outputs |= out::uv;
  return outputs;
}
}  // namespace

Judgement Judge::judge(const Ray& given, const Claim& c) const {
  Judgement j;
  const Claim* cp = &c;
  judge_batch(std::span<const Ray>(&given, 1), std::span<const Claim* const>(&cp, 1), std::span<Judgement>(&j, 1));
  return j;
}

// The reference first hits of every claim through trace_first_batch, one batch per set of
// claimed outputs (a file's claims usually share one), then each ray judged against its own.
void Judge::judge_batch(std::span<const Ray> given, std::span<const Claim* const> claims, std::span<Judgement> out) const {
  if (claims.size() != given.size() || out.size() != given.size())
    throw InputError("batch", "one claim and one judgement per ray");
  std::vector<Ray> seen(given.size());
  std::vector<std::size_t> by_outputs[16];
  for (std::size_t i = 0; i < given.size(); ++i) {
    out[i] = Judgement{};
    if (!claims[i]) continue;
    seen[i] = opt_.against == Against::seen ? rounded(given[i], opt_.precision) : given[i];
    try {
      validate(seen[i], "ray");
    } catch (const InputError& e) {
      out[i].note = std::string("the ray rounded to ") + precision_name(opt_.precision) + " is not a ray: " + e.what();
      continue;
    }
    by_outputs[claimed_outputs(*claims[i]) & 15u].push_back(i);
  }
  std::vector<Ray> rays;
  std::vector<std::optional<SceneHit>> hits;
  std::vector<std::uint8_t> fell;
  for (unsigned outputs = 0; outputs < 16; ++outputs) {
    const auto& idx = by_outputs[outputs];
    if (idx.empty()) continue;
    rays.clear();
    for (std::size_t i : idx) rays.push_back(seen[i]);
    hits.assign(rays.size(), std::nullopt);
    fell.assign(rays.size(), 0);
    trace_first_batch(scene_, rays, Query{Mode::first, outputs}, Tier::certified, hits, 1, nullptr, fell);
    for (std::size_t k = 0; k < idx.size(); ++k) out[idx[k]] = judge_with(seen[idx[k]], *claims[idx[k]], hits[k], fell[k] != 0);
  }
}

// Ray r (as judged) against its reference first hit h; `fell_back`: certified asked exact for h.
Judgement Judge::judge_with(const Ray& r, const Claim& c, const std::optional<SceneHit>& h, bool fell_back) const {
  Judgement j;
  certified::Stats st;  // the event lists' fallbacks
  j.exact = h;
  const auto done = [&](Verdict v) {
    j.verdict = v;
    j.fell_back = fell_back || st.fallbacks > 0;
    return j;
  };
  if (!h) return done(c.hit ? Verdict::false_hit : Verdict::agree);

  bool degenerate = h->hit.boundary || h->hit.tangent || h->hit.degenerate || h->hit.undecided;
  if (!degenerate) {
    if (!c.hit) return done(Verdict::false_miss);
    j.t_ulp = t_ulp(c.t, h->hit.t);
    const bool other_object = c.object && *c.object != h->object;
    // a prim is judged on meshes (the triangle); elsewhere tracers number faces their own way
    const bool other_prim = !other_object && c.prim && is_mesh(scene_.objects[h->object]) && *c.prim != h->prim;
    if (other_object || other_prim) {
      // another object or prim at exactly the same t (coincident surfaces): a tie, either
      // answer legitimate; otherwise the wrong one
      if (meets_at(r, c.object.value_or(h->object), c.prim, h->hit.t))
        degenerate = true;
      else
        return done(other_object ? Verdict::wrong_object : Verdict::wrong_prim);
    } else {
      if (!(j.t_ulp <= opt_.tol_ulp)) return done(Verdict::t_off);
      judge_outputs(r, c, *h, j);
      return done(j.verdict);
    }
  }

  // A degenerate ray. Exact's own first hit is always a legitimate answer: a hit at its t on
  // its object, or on another object or triangle the ray meets there, needs nothing more.
  if (c.hit) {
    j.t_ulp = t_ulp(c.t, h->hit.t);
    if (j.t_ulp <= opt_.tol_ulp) {
      const std::size_t obj = c.object.value_or(h->object);
      const bool same_object = obj == h->object, prim_judged = c.prim && is_mesh(scene_.objects[obj]);
      const bool same_prim = !prim_judged || (same_object && *c.prim == h->prim);
      if ((same_object && same_prim) || meets_at(r, obj, prim_judged ? c.prim : std::nullopt, h->hit.t))
        return done(Verdict::degenerate_agree);
    }
  }
  // Otherwise the legitimate answers from exact's events, grouped by t. The events
  // up to the first hit come first (the ray cut just past it, so little is traversed): where
  // that group has a crossing, nothing later is legitimate and the rest is not asked.
  Ray upto = r;
  upto.tmax = std::min(r.tmax, std::nextafter(h->hit.t, std::numeric_limits<double>::infinity()));
  SceneEvents ev = trace_all(scene_, upto, Query{Mode::all, out::t}, Tier::certified, &st);
  const bool crossing_first = std::any_of(ev.events.begin(), ev.events.end(), [](const SceneEvent& e) {
    return std::string_view(e.kind) != "touch";
  });
  if (!crossing_first && upto.tmax < r.tmax) ev = trace_all(scene_, r, Query{Mode::all, out::t}, Tier::certified, &st);
  std::vector<double> legit;  // the t of every group up to the first with a crossing
  bool all_touch = true;
  for (std::size_t i = 0; i < ev.events.size() && all_touch;) {
    const double t = ev.events[i].hit.t;
    legit.push_back(t);
    for (; i < ev.events.size() && ev.events[i].hit.t == t; ++i)
      if (std::string_view(ev.events[i].kind) != "touch") all_touch = false;
  }
  if (legit.empty()) legit.push_back(h->hit.t);  // a list exact could not give: the first hit stands
  if (!c.hit) return done(all_touch ? Verdict::degenerate_agree : Verdict::degenerate_differs);
  double best_t = legit[0];
  j.t_ulp = std::numeric_limits<double>::infinity();
  for (double t : legit)
    if (const double d = t_ulp(c.t, t); d < j.t_ulp) j.t_ulp = d, best_t = t;
  // a legitimate classification with a t, object or prim beyond it is judged as on any ray
  if (!(j.t_ulp <= opt_.tol_ulp)) return done(Verdict::t_off);
  const std::size_t obj = c.object.value_or(h->object);
  if (c.object && !meets_at(r, obj, std::nullopt, best_t)) return done(Verdict::wrong_object);
  if (c.prim && is_mesh(scene_.objects[obj]) && !meets_at(r, obj, c.prim, best_t)) return done(Verdict::wrong_prim);
  return done(Verdict::degenerate_agree);
}

void Summary::add(const Judgement& j) {
  ++rays;
  ++counts[std::size_t(j.verdict)];
  fell_back += j.fell_back;
  if (!std::isnan(j.t_ulp)) {
    int bin = 0;
    if (j.t_ulp >= 1) bin = std::isfinite(j.t_ulp) ? std::min(bins - 1, 1 + int(std::floor(std::log2(j.t_ulp)))) : bins - 1;
    ++t_ulp_hist[std::size_t(bin)];
  }
}

long long Summary::disagreements() const {
  long long n = 0;
  for (int v = 0; v < verdict_count; ++v)
    if (!is_agreement(Verdict(v))) n += counts[std::size_t(v)];
  return n;
}

}  // namespace raycert::validation
