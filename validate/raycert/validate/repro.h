// Validation reproducers: JSON lines, one judged ray each, that `raycert replay` re-judges.
//   {"raycert_validate": 1, "scene": PATH, "precision": "float32", "against": "seen",
//    "tol_ulp": 4, "tol_angle_deg": …, "tol_uv": …, "ray_id": "17",
//    "ray": {"origin": [x, y, z], "dir": [x, y, z], "tmin": a, "tmax": b},
//    "claim": {"hit": 1, "t": …, "object": "id", "prim": 3, "point": […], "normal": […], "uv": [u, v]},
//    "verdict": "false_miss", "t_ulp": 12}
// Every double is a C99 hexfloat string (it reads back to the same double). The scene is
// named by its absolute path, not embedded (a mesh of 10^5 triangles per line would not do).
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "raycert/validate/validate.h"

namespace raycert::validation {

struct Reproducer {
  std::string scene;  // path
  Options options;
  std::string ray_id;
  Ray ray;
  Claim claim;
  std::string object_id;  // the claim's object, by id (empty: none)
  Verdict verdict = Verdict::malformed;
  double t_ulp = 0;  // NaN when not measured
  long line = 0;     // in the file read
};

[[nodiscard]] std::string reproducer_json(const Reproducer& r);
// Whether the first line of `first_line` is a validation reproducer (the replay command
// tells the two kinds of reproducer file apart by it).
[[nodiscard]] bool is_validate_reproducer(const std::string& first_line);
// Throws InputError naming the file, the line and the field.
[[nodiscard]] std::vector<Reproducer> read_reproducers(std::istream& in, const std::string& filename);

}  // namespace raycert::validation
