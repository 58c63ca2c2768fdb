// The files the command line reads and writes (docs/formats.md):
//   scene   JSON {"raycert_scene": 1, "objects": [...]}, read whole into a Scene;
//   rays    CSV  ray,ox,oy,oz,dx,dy,dz,tmin,tmax, streamed one row at a time;
//   hits    CSV  ray,hit,t,object,prim,px,py,pz,nx,ny,nz,u,v, one row per ray;
//   events  CSV  ray,k,t,object,prim,kind, one row per crossing (mode all).
// Every reader error is an InputError whose message starts with the position:
//   scene.json:12:7: objects[2].vertices[1]: expected 3 numbers
//   rays.csv:7: dz: not a number 'abc'
// Lines and columns are 1-based; a column counts bytes. Every double is written as the
// shortest decimal that reads back to the same double (-0 stays -0; inf, -inf, nan), and
// readers accept C99 hexfloat as well.
#pragma once

#include <cstddef>
#include <fstream>
#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "raycert/core/query.h"
#include "raycert/core/ray.h"
#include "raycert/scene/shape.h"

namespace raycert {

// --- scene ---------------------------------------------------------------------------
// Reads a whole scene. `filename` is only used in messages. Throws InputError.
// `check`, when given, is called on every shape with its field path ("objects[2]") and may
// throw InputError naming a field below it; the error is then located in the file like the
// reader's own. Whether a convex polyhedron's half-spaces have a common point takes an
// exact linear program: read user scenes through exact::read_scene (raycert/exact/scene.h),
// which passes that check.
using ShapeCheck = std::function<void(const Shape&, const std::string& path)>;
// The precision a scene is read in: float32 rounds every number of the file (and every
// vertex of an OBJ mesh it names) to the nearest float, as a float32 tracer saw the scene
// (raycert validate --against seen); a shape that rounding makes invalid is an error
// naming its field. Numbers inside an implicit surface's formula are not rounded.
enum class Precision : unsigned char { float64, float32 };
[[nodiscard]] Scene read_scene(std::istream& in, const std::string& filename, const ShapeCheck& check = {},
                               Precision precision = Precision::float64);
// A scene of one mesh, id `mesh`, from a mesh file (OBJ, OFF, PLY or STL by its extension:
// shapes/mesh_io.h; raycert trace and validate take one directly), zero-area triangles
// dropped (reported on stderr); `check` and `precision` as above.
[[nodiscard]] Scene scene_of_mesh_file(const std::string& path, const ShapeCheck& check = {},
                                       Precision precision = Precision::float64);
// A file a command reads, opened: an InputError naming it when it is a folder or cannot
// be opened (with the system's reason).
[[nodiscard]] std::ifstream open_input(const std::string& path);

// One object as the scene file writes it (id, type, parameters, transform), every number
// a C99 hexfloat string ("0x1.8p+1", "inf", "-0x0p+0") so that it reads back to the same
// double: reproducer files embed it (a scene {"raycert_scene": 1, "objects": [it]} reads
// back to the same object).
[[nodiscard]] std::string object_json(const Object& o);
// A double as such a string.
[[nodiscard]] std::string hexfloat(double x);

// --- rays ------------------------------------------------------------------------------
struct RayRow {
  std::string id;
  Ray ray;
  long line = 0;  // 1-based line of the row in the file (the header is line 1)
};

// Streams a rays CSV. The constructor reads and checks the header; next() reads one row,
// returns false at the end of the file and throws InputError on any bad row (a row is
// never skipped). Each ray is checked with raycert::validate.
class RayReader {
 public:
  RayReader(std::istream& in, std::string filename);
  [[nodiscard]] bool next(RayRow& row);
  [[nodiscard]] long line() const { return line_; }

  static constexpr std::string_view header = "ray,ox,oy,oz,dx,dy,dz,tmin,tmax";

 private:
  bool read_line();
  [[noreturn]] void fail(std::string_view column, const std::string& message) const;

  std::istream& in_;
  std::string file_;
  long line_ = 0;
  std::string buf_;
  std::vector<std::string> fields_;
};

// The pieces of the CSV readers, for other readers of the same files (raycert validate):
// splits one line into fields (RFC 4180 quoting within the line; `fields` is reused, `count`
// set), returning an error message or ""; parses a number as the readers do (decimal, C99
// hexfloat, inf, nan; no blanks), returning "not a number '…'" / "out of range '…'" or "";
// and text from a file made safe to print inside quotes.
[[nodiscard]] std::string split_csv_row(std::string_view line, std::vector<std::string>& fields, std::size_t& count);
[[nodiscard]] std::string read_csv_number(const std::string& s, double& out);
[[nodiscard]] std::string shown_text(std::string_view s);

// --- writing ------------------------------------------------------------------------------
// The shortest decimal that reads back (std::strtod) to exactly d; "-0", "inf", "-inf", "nan".
[[nodiscard]] std::string format_double(double d);
void append_double(std::string& out, double d);
// A CSV field, quoted (RFC 4180) when it holds a comma, a quote or a line break.
void append_csv_field(std::string& out, std::string_view s);

// One row per ray. Fields are written when the query asked for them (`outputs`, out::*)
// and the hit has them (Hit::has); otherwise they are empty. `prim` < 0 leaves prim empty.
class HitsWriter {
 public:
  HitsWriter(std::ostream& out, unsigned outputs);
  void write_miss(std::string_view ray);
  void write_hit(std::string_view ray, const Hit& hit, std::string_view object, long prim = -1);

  static constexpr std::string_view header = "ray,hit,t,object,prim,px,py,pz,nx,ny,nz,u,v";

 private:
  std::ostream& out_;
  unsigned outputs_;
  std::string row_;
};

// Mode all: one row per event; k counts 0, 1, ... within a ray.
class EventsWriter {
 public:
  explicit EventsWriter(std::ostream& out);
  void write(std::string_view ray, long k, double t, std::string_view object, std::string_view kind,
             long prim = -1);
  // The k = −1 row of a solid: kind `inside` or `outside` for P(tmin); t and prim empty.
  void write_inside(std::string_view ray, std::string_view object, bool inside);

  static constexpr std::string_view header = "ray,k,t,object,prim,kind";

 private:
  std::ostream& out_;
  std::string row_;
};

}  // namespace raycert
