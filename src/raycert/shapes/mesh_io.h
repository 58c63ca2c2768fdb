// Mesh files as users have them: Wavefront OBJ (mesh.h), OFF, PLY and STL, read into the
// mesh type with every coordinate exactly as stored — float32 data becomes the double it
// denotes, double data is kept, decimal text goes through strtod (correctly rounded in
// glibc) — and every polygon fanned as (0, m, m + 1), in file order, so that prim k is the
// file's k-th triangle. Zero-area triangles are dropped or refused (DegeneratePolicy).
//
// OFF: the header keyword `OFF` with the optional prefixes `ST`, `C`, `N` (texture
//   coordinates, colours, normals: values after x y z on a vertex line, ignored), the
//   counts `vertices faces edges` (on the header's line or the next), one vertex per line,
//   one face per line (`n i_1 … i_n`, 0-based, then an optional colour); `#` comments and
//   blank lines anywhere. `4OFF`, `nOFF` and binary OFF are errors.
// PLY (version 1.0): ascii, binary_little_endian and binary_big_endian; an element `vertex`
//   with properties `x y z` of any scalar type, an element `face` with a list property
//   `vertex_indices` (or `vertex_index`) of any integer type; every other element and
//   property is read past (its bytes or values checked, its content unused).
// STL: binary when the file's size is 84 + 50·N for the count N in bytes 80–83; ASCII when
//   it begins with `solid` and is not that size; any other file is a binary STL whose
//   count disagrees with its size, an error. Corners equal as points (−0 = +0) become one
//   vertex, so a closed STL mesh shares its edges as the other formats do.
//
// Errors are InputError naming the file and the place: `t.off:12: …` (text formats: the
// line), `t.ply: face 7: …` (binary PLY: the element), and for a file that ends too early
// the byte offset where the missing data begins (`t.stl: truncated at byte 1284: …`).
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "raycert/shapes/mesh.h"

namespace raycert {

enum class MeshFormat : unsigned char { obj, off, ply, stl };

// By the extension, in any case (`.obj`, `.off`, `.ply`, `.stl`); nullopt for another.
[[nodiscard]] std::optional<MeshFormat> mesh_format_of(const std::string& path);

// `bytes`: the whole file; `name`: the file, for messages.
[[nodiscard]] Mesh parse_off(std::string_view bytes, const std::string& name,
                             DegeneratePolicy degenerate = DegeneratePolicy::drop);
[[nodiscard]] Mesh parse_ply(std::string_view bytes, const std::string& name,
                             DegeneratePolicy degenerate = DegeneratePolicy::drop);
[[nodiscard]] Mesh parse_stl(std::string_view bytes, const std::string& name,
                             DegeneratePolicy degenerate = DegeneratePolicy::drop);

// The reader the extension names; InputError for another extension or a file that cannot
// be read.
[[nodiscard]] Mesh read_mesh_file(const std::string& path, DegeneratePolicy degenerate = DegeneratePolicy::drop);

}  // namespace raycert
