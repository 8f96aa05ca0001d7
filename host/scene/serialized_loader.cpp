#include "scene/serialized_loader.h"

#include <zlib.h>

#include <cmath>
#include <cstring>

#include "error.h"
#include "scene/mesh.h"

namespace tide {
namespace {
constexpr uint16_t kHeader = 0x041C;
enum : uint32_t {
    kHasNormals = 0x0001,
    kHasTexcoords = 0x0002,
    kHasColors = 0x0008,
    kDouble = 0x2000,
};

Error fail(const std::string& path, const std::string& what) {
    return Error(path + ": serialized mesh: " + what);
}

template <typename T>
T load_le(const std::string& bytes, size_t at) {  // little-endian, as the format is
    T v;
    std::memcpy(&v, bytes.data() + at, sizeof v);
    return v;
}

// The mesh's zlib stream, inflated on demand.
class ZReader {
  public:
    ZReader(const std::string& path, const std::string& bytes, size_t begin) : path_(path) {
        std::memset(&z_, 0, sizeof z_);
        if (inflateInit(&z_) != Z_OK) throw fail(path, "zlib cannot start");
        z_.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(bytes.data() + begin));
        z_.avail_in = static_cast<uInt>(std::min<size_t>(bytes.size() - begin, UINT32_MAX));
    }
    ~ZReader() { inflateEnd(&z_); }
    ZReader(const ZReader&) = delete;
    ZReader& operator=(const ZReader&) = delete;

    void read(void* dst, size_t n) {
        unsigned char* out = static_cast<unsigned char*>(dst);
        while (n > 0) {
            uInt chunk = static_cast<uInt>(std::min<size_t>(n, 1u << 30));
            z_.next_out = out;
            z_.avail_out = chunk;
            int rc = inflate(&z_, Z_NO_FLUSH);
            size_t got = chunk - z_.avail_out;
            out += got;
            n -= got;
            if (n == 0) break;
            if (rc == Z_STREAM_END || (rc == Z_BUF_ERROR && z_.avail_in == 0))
                throw fail(path_, "the compressed data ends early");
            if (rc != Z_OK)
                throw fail(path_, std::string("corrupt compressed data (zlib: ") +
                                      (z_.msg ? z_.msg : "error") + ")");
        }
    }
    template <typename T>
    T get() {
        T v;
        read(&v, sizeof v);
        return v;
    }
    // n values of float or double, as floats; each must be finite.
    std::vector<float> values(size_t n, bool dbl, const char* what) {
        std::vector<float> v(n);
        if (dbl) {
            std::vector<double> d(n);
            read(d.data(), 8 * n);
            for (size_t i = 0; i < n; ++i) v[i] = static_cast<float>(d[i]);
        } else {
            read(v.data(), 4 * n);
        }
        for (float x : v)
            if (!std::isfinite(x)) throw fail(path_, std::string("a non-finite ") + what);
        return v;
    }

  private:
    std::string path_;
    z_stream z_;
};

// Where mesh `index`'s header starts: 0, or its entry of the end-of-file table.
size_t mesh_offset(const std::string& path, const std::string& bytes, uint16_t version, int index) {
    if (index == 0) return 0;
    if (bytes.size() < 8) throw fail(path, "no table of meshes at its end");
    uint32_t count = load_le<uint32_t>(bytes, bytes.size() - 4);
    if (static_cast<uint32_t>(index) >= count)
        throw fail(path, "shape_index " + std::to_string(index) + " out of range (the file has " +
                             std::to_string(count) + " meshes)");
    size_t entry = version == 4 ? 8 : 4, back = 4 + entry * (count - index);
    if (back > bytes.size()) throw fail(path, "the table of meshes is cut off");
    size_t at = bytes.size() - back;
    uint64_t offset =
        version == 4 ? load_le<uint64_t>(bytes, at) : uint64_t(load_le<uint32_t>(bytes, at));
    if (offset > bytes.size() || bytes.size() - offset < 4)  // (offset + 4 could wrap)
        throw fail(path, "a mesh offset lies past the end");
    if (load_le<uint16_t>(bytes, offset) != kHeader)
        throw fail(path, "mesh " + std::to_string(index) + " has no header at its offset");
    return static_cast<size_t>(offset);
}
}  // namespace

MeshData load_serialized(const std::string& path, int shape_index) {
    return load_serialized_memory(read_mesh_file(path, "serialized mesh"), path, shape_index);
}

MeshData load_serialized_memory(const std::string& bytes, const std::string& path,
                                int shape_index) {
    if (shape_index < 0) throw fail(path, "shape_index must be >= 0");
    if (bytes.size() < 4 || load_le<uint16_t>(bytes, 0) != kHeader)
        throw fail(path, "not a Mitsuba serialized file (no 0x041C header)");
    uint16_t version = load_le<uint16_t>(bytes, 2);
    if (version != 3 && version != 4)
        throw fail(path, "version " + std::to_string(version) + " (Tide reads 3 and 4)");
    size_t begin = mesh_offset(path, bytes, version, shape_index) + 4;

    ZReader z(path, bytes, begin);
    uint32_t flags = z.get<uint32_t>();
    if (version == 4)
        for (int i = 0; z.get<char>() != 0; ++i)
            if (i > 4096) throw fail(path, "a mesh name longer than 4096 bytes");
    uint64_t nv = z.get<uint64_t>(), nt = z.get<uint64_t>();
    // Each vertex and triangle takes at least 12 bytes of the inflated stream, which deflate
    // compresses at most about 1032:1.
    const uint64_t most = 1100 * static_cast<uint64_t>(bytes.size());
    if (nv == 0 || nt == 0) throw fail(path, "an empty mesh");
    if (nv > most / 12 || nt > most / 12 || nv > UINT32_MAX)
        throw fail(path, std::to_string(nv) + " vertices and " + std::to_string(nt) +
                             " triangles cannot fit in a file of " + std::to_string(bytes.size()) +
                             " bytes");
    const bool dbl = (flags & kDouble) != 0;
    std::vector<float> p = z.values(3 * nv, dbl, "position"), n, uv;
    if (flags & kHasNormals) n = z.values(3 * nv, dbl, "normal");
    if (flags & kHasTexcoords) uv = z.values(2 * nv, dbl, "texture coordinate");
    if (flags & kHasColors) z.values(3 * nv, dbl, "colour");
    std::vector<uint32_t> idx(3 * nt);
    z.read(idx.data(), 4 * idx.size());

    MeshData mesh;
    mesh.triangles.reserve(nt);
    mesh.shading.reserve(nt);
    for (uint64_t t = 0; t < nt; ++t) {
        Triangle tri;
        TriangleShading sh;
        float* v = &tri.v0x;
        for (int k = 0; k < 3; ++k) {
            uint32_t j = idx[3 * t + k];
            if (j >= nv)
                throw fail(path, "triangle " + std::to_string(t) + " uses vertex " +
                                     std::to_string(j) + " of " + std::to_string(nv));
            for (int c = 0; c < 3; ++c) v[3 * k + c] = p[3 * j + c];
            if (!n.empty()) sh.n[k] = glm::vec3(n[3 * j], n[3 * j + 1], n[3 * j + 2]);
            if (!uv.empty()) sh.uv[k] = glm::vec2(uv[2 * j], uv[2 * j + 1]);
        }
        clean_normals(sh);
        for (int k = 0; k < 3; ++k) mesh.vertex_ids.push_back(idx[3 * t + k]);
        mesh.triangles.push_back(tri);
        mesh.shading.push_back(sh);
    }
    return mesh;
}
}  // namespace tide
