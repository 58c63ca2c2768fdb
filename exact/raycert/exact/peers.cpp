#include "raycert/exact/peers.h"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/intersections.h>

#include <cmath>
#include <stdexcept>

namespace raycert::peers {

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

template <class K>
typename K::Point_3 point(const Vec3d& v) {
  return typename K::Point_3(v.x, v.y, v.z);
}

template <class K>
typename K::FT t_of(const typename K::Point_3& p, const typename K::Ray_3& r) {
  const typename K::Vector_3 d = r.to_vector(), w = p - r.source();
  return (w * d) / (d * d);
}

// The first t along the linear object L (a Ray_3, or a Segment_3 when tmax is finite) from
// `start` in direction d: intersection() and the point's t, in the kernel's numbers.
template <class K, class L>
std::optional<typename K::FT> first_t(const Object& o, const L& l, const typename K::Point_3& start,
                                      const typename K::Vector_3& d) {
  const auto t_of = [&](const typename K::Point_3& p) { return ((p - start) * d) / (d * d); };
  if (const auto* tri = std::get_if<Triangle>(&o.shape)) {
    const auto x = CGAL::intersection(l, typename K::Triangle_3(point<K>(tri->v0), point<K>(tri->v1), point<K>(tri->v2)));
    if (!x) return std::nullopt;
    if (const auto* p = boost::get<typename K::Point_3>(&*x)) return t_of(*p);
    if (const auto* s = boost::get<typename K::Segment_3>(&*x)) return CGAL::min(t_of(s->source()), t_of(s->target()));
    return std::nullopt;
  }
  if (const auto* pl = std::get_if<Plane>(&o.shape)) {
    const auto x = CGAL::intersection(l, typename K::Plane_3(pl->normal.x, pl->normal.y, pl->normal.z, pl->d));
    if (!x) return std::nullopt;
    if (const auto* p = boost::get<typename K::Point_3>(&*x)) return t_of(*p);
    return typename K::FT(0);  // the ray lies in the plane
  }
  if (const auto* b = std::get_if<Box>(&o.shape)) {
    const typename K::Iso_cuboid_3 box(point<K>(b->min), point<K>(b->max));
    const auto x = CGAL::intersection(l, box);
    if (!x) return std::nullopt;
    if (const auto* p = boost::get<typename K::Point_3>(&*x)) return t_of(*p);
    if (const auto* s = boost::get<typename K::Segment_3>(&*x)) {
      const auto t0 = t_of(s->source()), t1 = t_of(s->target());
      const auto lo = CGAL::min(t0, t1), hi = CGAL::max(t0, t1);
      // the start strictly inside: the first boundary point is the exit, if the segment
      // reaches it (a finite tmax may end it inside the box: no boundary point, a miss)
      if (lo == 0 && box.has_on_bounded_side(start)) {
        const typename K::Point_3 at_hi = start + d * hi;
        if (box.has_on_bounded_side(at_hi)) return std::nullopt;
        return hi;
      }
      return lo;
    }
  }
  return std::nullopt;
}

template <class K>
std::optional<Hit> hit_of(const Object& o, const Ray& ray) {
  // CGAL's rays and segments start at their source: O + tmin·d, constructed in the kernel
  // (in doubles in Epick, exactly in Epeck), as a CGAL user would
  const typename K::Vector_3 d(ray.dir.x, ray.dir.y, ray.dir.z);
  const typename K::Point_3 origin = point<K>(ray.origin);
  const typename K::Point_3 start = ray.tmin == 0 ? origin : origin + d * typename K::FT(ray.tmin);
  const auto finite = [](const typename K::Point_3& p) {
    return std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y())) &&
           std::isfinite(CGAL::to_double(p.z()));
  };
  // CGAL takes finite coordinates only (GMP aborts on an infinity): a start or end that
  // overflows is an error of the peer, counted as such by the campaign
  if (!finite(start)) throw std::domain_error("CGAL peer: the ray's start O + tmin·d is not finite");
  std::optional<typename K::FT> t;
  if (std::isinf(ray.tmax)) {
    t = first_t<K>(o, typename K::Ray_3(start, d), start, d);
  } else {
    const typename K::Point_3 end = origin + d * typename K::FT(ray.tmax);
    if (!finite(end)) throw std::domain_error("CGAL peer: the ray's end O + tmax·d is not finite");
    if (end == start) return std::nullopt;  // tmin = tmax: a point, no CGAL object
    t = first_t<K>(o, typename K::Segment_3(start, end), start, d);
  }
  if (!t) return std::nullopt;
  Hit h;
  h.t = ray.tmin == 0 ? CGAL::to_double(*t) : CGAL::to_double(*t + typename K::FT(ray.tmin));
  h.has = out::t;
  return h;
}

}  // namespace

const char* peer_name(Cgal k) { return k == Cgal::epick ? "cgal_epick" : "cgal_epeck"; }

bool supports(const Object& o) {
  if (o.is_csg() || o.transform) return false;
  return std::holds_alternative<Triangle>(o.shape) || std::holds_alternative<Plane>(o.shape) ||
         std::holds_alternative<Box>(o.shape);
}

std::optional<Hit> first_hit(Cgal k, const Object& o, const Ray& r) {
  if (!supports(o)) return std::nullopt;
  return k == Cgal::epick ? hit_of<Epick>(o, r) : hit_of<Epeck>(o, r);
}

}  // namespace raycert::peers
