#include "raycert/validate/repro.h"

#include <cmath>
#include <cstdlib>
#include <istream>

#include <nlohmann/json.hpp>

#include "raycert/core/error.h"
#include "raycert/scene/json_lines_detail.h"

namespace raycert::validation {

using json = nlohmann::json;

namespace {

std::string hex3(const Vec3d& v) { return "[" + hexfloat(v.x) + ", " + hexfloat(v.y) + ", " + hexfloat(v.z) + "]"; }

double read_number(const json& j, const std::string& where, const std::string& field) {
  if (j.is_number()) return j.get<double>();
  if (!j.is_string()) throw InputError(where + ": " + field, "expected a number (a hexfloat string)");
  double v = 0;
  if (const std::string e = read_csv_number(j.get<std::string>(), v); !e.empty()) throw InputError(where + ": " + field, e);
  return v;
}

Vec3d read_vec(const json& j, const std::string& where, const std::string& field) {
  if (!j.is_array() || j.size() != 3) throw InputError(where + ": " + field, "expected 3 numbers");
  return {read_number(j[0], where, field + "[0]"), read_number(j[1], where, field + "[1]"),
          read_number(j[2], where, field + "[2]")};
}

}  // namespace

std::string reproducer_json(const Reproducer& r) {
  nlohmann::ordered_json head;  // in this order: the first key tells the file kind
  head["raycert_validate"] = 1;
  head["scene"] = r.scene;
  head["precision"] = precision_name(r.options.precision);
  head["against"] = against_name(r.options.against);
  head["normal_sign"] = r.options.normal_as_line ? "any" : "oriented";
  head["ray_id"] = r.ray_id;
  head["verdict"] = verdict_name(r.verdict);
  std::string s = head.dump();
  s.pop_back();
  s += ", \"tol_ulp\": " + hexfloat(r.options.tol_ulp) + ", \"tol_angle_deg\": " + hexfloat(r.options.angle_tolerance_deg()) +
       ", \"tol_uv\": " + hexfloat(r.options.uv_tolerance()) + ", \"t_ulp\": " + hexfloat(r.t_ulp);
  s += ", \"ray\": {\"origin\": " + hex3(r.ray.origin) + ", \"dir\": " + hex3(r.ray.dir) +
       ", \"tmin\": " + hexfloat(r.ray.tmin) + ", \"tmax\": " + hexfloat(r.ray.tmax) + "}";
  const Claim& c = r.claim;
  s += ", \"claim\": {\"hit\": " + std::string(c.hit ? "1" : "0");
  if (c.hit) {
    s += ", \"t\": " + hexfloat(c.t);
    if (!r.object_id.empty()) s += ", \"object\": " + json(r.object_id).dump();
    if (c.prim) s += ", \"prim\": " + std::to_string(*c.prim);
    if (c.point) s += ", \"point\": " + hex3(*c.point);
    if (c.normal) s += ", \"normal\": " + hex3(*c.normal);
    if (c.uv) s += ", \"uv\": [" + hexfloat((*c.uv)[0]) + ", " + hexfloat((*c.uv)[1]) + "]";
  }
  return s + "}}";
}

bool is_validate_reproducer(const std::string& first_line) {
  return first_line.rfind("{\"raycert_validate\"", 0) == 0;
}

std::vector<Reproducer> read_reproducers(std::istream& in, const std::string& filename) {
  std::vector<Reproducer> out;
  detail::for_each_json_line(in, filename, [&](const json& j, const std::string& where, long line_no) {
    Reproducer r;
    r.line = line_no;
    try {
      if (j.at("raycert_validate") != 1) throw InputError(where + ": raycert_validate", "unsupported version");
      r.scene = j.at("scene").get<std::string>();
      r.options.precision = parse_precision(j.at("precision").get<std::string>());
      r.options.against = parse_against(j.at("against").get<std::string>());
      r.options.tol_ulp = read_number(j.at("tol_ulp"), where, "tol_ulp");
      r.options.tol_angle_deg = read_number(j.at("tol_angle_deg"), where, "tol_angle_deg");
      r.options.tol_uv = read_number(j.at("tol_uv"), where, "tol_uv");
      r.options.normal_as_line = j.value("normal_sign", "oriented") == "any";
      r.ray_id = j.at("ray_id").get<std::string>();
      const std::string v = j.at("verdict").get<std::string>();
      int k = 0;
      while (k < verdict_count && v != verdict_name(Verdict(k))) ++k;
      if (k == verdict_count) throw InputError(where + ": verdict", "unknown '" + v + "'");
      r.verdict = Verdict(k);
      r.t_ulp = read_number(j.at("t_ulp"), where, "t_ulp");
      const json& ray = j.at("ray");
      r.ray.origin = read_vec(ray.at("origin"), where, "ray.origin");
      r.ray.dir = read_vec(ray.at("dir"), where, "ray.dir");
      r.ray.tmin = read_number(ray.at("tmin"), where, "ray.tmin");
      r.ray.tmax = read_number(ray.at("tmax"), where, "ray.tmax");
      const json& c = j.at("claim");
      r.claim.hit = c.at("hit") == 1;
      if (r.claim.hit) {
        r.claim.t = read_number(c.at("t"), where, "claim.t");
        if (c.contains("object")) r.object_id = c.at("object").get<std::string>();
        if (c.contains("prim")) r.claim.prim = c.at("prim").get<long>();
        if (c.contains("point")) r.claim.point = read_vec(c.at("point"), where, "claim.point");
        if (c.contains("normal")) r.claim.normal = read_vec(c.at("normal"), where, "claim.normal");
        if (c.contains("uv")) {
          const json& uv = c.at("uv");
          if (!uv.is_array() || uv.size() != 2) throw InputError(where + ": claim.uv", "expected 2 numbers");
          r.claim.uv = std::array<double, 2>{read_number(uv[0], where, "claim.uv[0]"), read_number(uv[1], where, "claim.uv[1]")};
        }
      }
    } catch (const json::exception& e) {
      throw InputError(where, std::string("malformed reproducer: ") + e.what());
    }
    out.push_back(std::move(r));
  });
  return out;
}

}  // namespace raycert::validation
