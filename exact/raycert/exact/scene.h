// Reading a scene with every check: raycert::read_scene (src/, no CGAL) checks every field
// it can decide in floating point and exact sums; a convex polyhedron's half-spaces must
// also have a common point, which takes an exact linear program (check_nonempty, CGAL).
// Every caller that reads a scene from a user — the command, the reproducer reader, the
// scene fuzz target — reads it through here.
#pragma once

#include <istream>
#include <string>

#include "raycert/scene/scene_io.h"
#include "raycert/scene/shape.h"

namespace raycert::exact {

// As raycert::read_scene, and every convex polyhedron non-empty (an InputError naming
// `objects[k].planes` at the object's position otherwise).
// `precision` as raycert::read_scene's.
[[nodiscard]] Scene read_scene(std::istream& in, const std::string& filename, Precision precision = Precision::float64);
// A scene of one mesh from a mesh file (raycert::scene_of_mesh_file).
[[nodiscard]] Scene scene_of_mesh_file(const std::string& path, Precision precision = Precision::float64);
// A scene file by its name: a mesh file (the extension .obj, .off, .ply or .stl, in any
// case) as a scene of one mesh, id `mesh`; anything else as a scene (JSON). Every check of read_scene;
// InputError naming the file when it cannot be opened.
[[nodiscard]] Scene read_scene_file(const std::string& path, Precision precision = Precision::float64);

}  // namespace raycert::exact
