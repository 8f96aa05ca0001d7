// Stanford PLY meshes (ascii, binary_little_endian, binary_big_endian 1.0) through Assimp:
// positions, vertex normals (nx ny nz) where present, texture coordinates (u v, s t,
// texture_u texture_v) where present, taken as they are (no v flip, as Mitsuba). Faces are
// triangulated; faces of fewer than three vertices are dropped; tristrips are not read.
//
// The header is read and checked here before Assimp sees the file, and so is the layout of the
// data it declares (element counts against the file size, list lengths, ASCII values), so that
// a broken or hostile file is an error naming the file and line, never a huge allocation or a
// read past the end inside Assimp.
#pragma once
#include <string>

#include "scene/scene.h"

namespace tide {
// Throws tide::Error naming the file (and the line, where there is one) on bad input.
MeshData load_ply(const std::string& path);

// The same for a PLY file's bytes already in memory; `name` stands for the file in messages.
MeshData load_ply_memory(const std::string& bytes, const std::string& name);
}  // namespace tide
