// Mitsuba's serialized meshes (.serialized, versions 3 and 4): a 0x041C header, then per mesh a
// zlib stream of flags, name (version 4), vertex and triangle counts, positions, normals,
// texture coordinates and colours (float or double, as the flags say) and uint32 indices; an
// end-of-file table of the meshes' offsets selects mesh `shape_index`. Colours are skipped
// (Mitsuba's serialized shape skips them too). Read with Debian's zlib.
//
// A broken or hostile file is an error naming the file, never a huge allocation or a read
// past the end: counts are checked against what the stream can hold, indices against the
// vertex count, values for being finite.
#pragma once
#include <string>

#include "scene/scene.h"

namespace tide {
MeshData load_serialized(const std::string& path, int shape_index);

// The same for a file's bytes already in memory; `name` stands for the file in messages.
MeshData load_serialized_memory(const std::string& bytes, const std::string& name, int shape_index);
}  // namespace tide
