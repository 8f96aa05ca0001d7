#include "scene/ply_loader.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <vector>

#include "error.h"
#include "scene/mesh.h"

namespace tide {
namespace {
struct Type {
    int size = 0;
    bool integer = false, is_signed = false;
};

struct Property {
    std::string name;
    Type type;  // the value's type; for a list, its items' type
    bool list = false;
    Type count;        // a list's length type
    int channel = -1;  // a colour's r, g, b (0, 1, 2) on the vertex or face element; else -1
};

struct Element {
    std::string name;
    uint64_t count = 0;
    int line = 0;
    std::vector<Property> props;
};

enum class Format { Ascii, BinaryLittle, BinaryBig };

struct Header {
    Format format = Format::Ascii;
    std::vector<Element> elements;
    size_t data_start = 0;  // byte offset of the first byte after end_header's newline
    int data_line = 0;      // line number of the first data line (ASCII)
};

// The PLY scalar types, under both their old and their sized names.
bool type_named(const std::string& s, Type& t) {
    static const struct {
        const char* name;
        Type type;
    } types[] = {
        {"char", {1, true, true}},    {"int8", {1, true, true}},     {"uchar", {1, true, false}},
        {"uint8", {1, true, false}},  {"short", {2, true, true}},    {"int16", {2, true, true}},
        {"ushort", {2, true, false}}, {"uint16", {2, true, false}},  {"int", {4, true, true}},
        {"int32", {4, true, true}},   {"uint", {4, true, false}},    {"uint32", {4, true, false}},
        {"float", {4, false, true}},  {"float32", {4, false, true}}, {"double", {8, false, true}},
        {"float64", {8, false, true}}};
    for (const auto& e : types)
        if (s == e.name) {
            t = e.type;
            return true;
        }
    return false;
}

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
        size_t j = i;
        while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
        if (j > i) out.push_back(line.substr(i, j - i));
        i = j;
    }
    return out;
}

Error fail(const std::string& name, int line, const std::string& what) {
    return Error(name + (line > 0 ? ":" + std::to_string(line) : "") + ": " + what);
}

// A header line as quoted in messages: cut short, since it may be a binary file's garbage.
std::string shown(const std::string& line) {
    return "'" + (line.size() > 60 ? line.substr(0, 60) + "..." : line) + "'";
}

// Saturating arithmetic for the declared sizes: a hostile count must not wrap around.
uint64_t sat_mul(uint64_t a, uint64_t b) {
    if (a != 0 && b > std::numeric_limits<uint64_t>::max() / a)
        return std::numeric_limits<uint64_t>::max();
    return a * b;
}
uint64_t sat_add(uint64_t a, uint64_t b) {
    return b > std::numeric_limits<uint64_t>::max() - a ? std::numeric_limits<uint64_t>::max()
                                                        : a + b;
}

// Text lines must be printable ASCII (tabs allowed), with CR only before LF: Assimp's line
// reader also ends lines at NUL, CR and form feed, and the checks here must see its lines.
bool printable(const std::string& line) {
    for (char c : line)
        if (c != '\t' && (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)) return false;
    return true;
}

// The next line from `pos` (without its LF and a CR before it); false at the end of `b`.
bool next_line(const std::string& b, size_t& pos, std::string& line) {
    if (pos >= b.size()) return false;
    size_t eol = b.find('\n', pos);
    size_t end = eol == std::string::npos ? b.size() : eol;
    line.assign(b, pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    pos = eol == std::string::npos ? b.size() : eol + 1;
    return true;
}

// Mitsuba's PLY colours: vertex or face properties r, g, b or red, green, blue become its
// vertex_color and face_color attributes, values as they are (it does not scale integers to
// [0, 1], so they are refused here). The channel, or -1 for any other property.
int colour_channel(const std::string& element, const Property& p, const std::string& name,
                   int line) {
    static const char* names[3][2] = {{"r", "red"}, {"g", "green"}, {"b", "blue"}};
    if (p.list || (element != "vertex" && element != "face")) return -1;
    for (int c = 0; c < 3; ++c)
        if (p.name == names[c][0] || p.name == names[c][1]) {
            if (p.type.integer)
                throw fail(name, line,
                           "colour property '" + p.name +
                               "' is an integer: Mitsuba reads it as "
                               "it is (0 to 255 as a reflectance), so write colours as float or "
                               "double in [0, 1]");
            return c;
        }
    return -1;
}

Header read_header(const std::string& b, const std::string& name) {
    Header h;
    size_t pos = 0;
    int line_no = 0;
    std::string line;
    if (b.compare(0, 3, "ply") != 0 || !next_line(b, pos, line) || line != "ply")
        throw fail(name, 1, "not a PLY file (the first line must be 'ply')");
    line_no = 1;
    bool ended = false;
    while (!ended && next_line(b, pos, line)) {
        ++line_no;
        if (!printable(line)) throw fail(name, line_no, "header line with a control character");
        std::vector<std::string> t = split(line);
        if (line_no == 2) {
            static const char* want =
                " (want 'format ascii|binary_little_endian|binary_big_endian 1.0')";
            if (t.size() != 3 || t[0] != "format" || t[2] != "1.0")
                throw fail(name, line_no, "bad format line " + shown(line) + want);
            if (t[1] == "ascii")
                h.format = Format::Ascii;
            else if (t[1] == "binary_little_endian")
                h.format = Format::BinaryLittle;
            else if (t[1] == "binary_big_endian")
                h.format = Format::BinaryBig;
            else
                throw fail(name, line_no, "bad format line " + shown(line) + want);
            continue;
        }
        if (t.empty()) throw fail(name, line_no, "blank line in the header");
        if (t[0] == "comment" || t[0] == "obj_info") continue;
        if (t[0] == "end_header" && t.size() == 1) {
            ended = true;
        } else if (t[0] == "element" && t.size() == 3) {
            Element e;
            e.name = t[1];
            e.line = line_no;
            const std::string& c = t[2];
            // Assimp keeps counts as 32-bit unsigned integers.
            bool digits = !c.empty() && c.size() <= 10 &&
                          c.find_first_not_of("0123456789") == std::string::npos;
            if (!digits || std::strtoull(c.c_str(), nullptr, 10) > 0xffffffffull)
                throw fail(name, line_no, "element count '" + c + "' is not a number below 2^32");
            e.count = std::strtoull(c.c_str(), nullptr, 10);
            // Assimp 5.2 sizes its arrays by an element's first declaration and writes past
            // them for a second, larger one.
            for (const Element& d : h.elements)
                if (d.name == e.name)
                    throw fail(name, line_no,
                               "element '" + e.name + "' declared again (first on line " +
                                   std::to_string(d.line) + ")");
            h.elements.push_back(e);
        } else if (t[0] == "property" && (t.size() == 3 || (t.size() == 5 && t[1] == "list"))) {
            if (h.elements.empty()) throw fail(name, line_no, "property before any element");
            Property p;
            p.list = t.size() == 5;
            p.name = t.back();
            if (!type_named(t[t.size() - 2], p.type))
                throw fail(name, line_no, "unknown property type '" + t[t.size() - 2] + "'");
            if (p.list && (!type_named(t[2], p.count) || !p.count.integer))
                throw fail(name, line_no,
                           "a list's length type must be an integer type, not '" + t[2] + "'");
            p.channel = colour_channel(h.elements.back().name, p, name, line_no);
            h.elements.back().props.push_back(p);
        } else {
            throw fail(name, line_no, "unknown header line " + shown(line));
        }
    }
    if (line_no < 2) throw fail(name, 2, "the format line is missing");
    if (!ended) throw fail(name, line_no, "the header has no end_header line (truncated file?)");
    h.data_start = pos;
    h.data_line = line_no + 1;
    return h;
}

const Element* find(const Header& h, const std::string& name) {
    for (const Element& e : h.elements)
        if (e.name == name) return &e;
    return nullptr;
}

// Declared element counts against the file size, before anything is allocated: a binary element
// needs at least count x (its scalars' bytes + its lists' length bytes), an ASCII one at least
// one byte per value.
void check_sizes(const std::string& b, const Header& h, const std::string& name) {
    const uint64_t avail = b.size() - h.data_start;
    const bool binary = h.format != Format::Ascii;
    uint64_t need = 0;
    for (const Element& e : h.elements) {
        uint64_t per = 0;
        for (const Property& p : e.props) per += binary ? (p.list ? p.count : p.type).size : 1;
        if (per == 0 && e.count > 0)
            throw fail(name, e.line, "element '" + e.name + "' has no properties");
        need = sat_add(need, sat_mul(e.count, per));
        if (need > avail)
            throw fail(name, e.line,
                       "element '" + e.name + "' declares " + std::to_string(e.count) +
                           " entries, which need at least " + std::to_string(need) +
                           (binary ? " bytes" : " values") + " of data (with those before it), " +
                           "but only " + std::to_string(avail) +
                           " bytes follow the header (truncated file or wrong count)");
    }
}

int64_t read_int(const std::string& b, size_t pos, const Type& t, bool big_endian) {
    uint64_t u = 0;
    for (int k = 0; k < t.size; ++k) {
        unsigned char c = static_cast<unsigned char>(b[pos + (big_endian ? k : t.size - 1 - k)]);
        u = (u << 8) | c;
    }
    if (t.is_signed && t.size < 8 && (u >> (8 * t.size - 1)) & 1)
        return static_cast<int64_t>(u) - (int64_t(1) << (8 * t.size));
    return static_cast<int64_t>(u);
}

// Assimp 5.2 reads a face's texcoord list in pairs, one per corner, without bounding it by the
// face's corners (it reads past the index array): such a list must fit the face.
struct FaceLists {
    bool face = false;
    uint64_t corners = 0, texcoords = 0;
    void start(const Element& e) {
        face = e.name == "face";
        corners = texcoords = 0;
    }
    void list(const Property& p, uint64_t n) {
        if (face && (p.name == "vertex_indices" || p.name == "vertex_index")) corners = n;
        if (face && p.name == "texcoord") texcoords = n;
    }
    void check(const std::string& name, int line, uint64_t i) const {
        if (texcoords > 2 * corners)
            throw fail(name, line,
                       "face " + std::to_string(i) + ": texcoord list of " +
                           std::to_string(texcoords) + " values for " + std::to_string(corners) +
                           " corners (two per corner at most)");
    }
};

// The colours of the vertex and face elements (colour_channel), one per entry, filled by the
// walks below, which read every value anyway.
struct Colours {
    std::vector<glm::vec3> vertex, face;
    std::vector<glm::vec3>* of(const Element& e, const std::string& name) {
        int channels = 0;
        for (const Property& p : e.props) channels |= p.channel >= 0 ? 1 << p.channel : 0;
        if (channels == 0) return nullptr;
        if (channels != 7)
            throw fail(name, e.line,
                       "element '" + e.name +
                           "' has some colour channels but not "
                           "all three (r, g, b or red, green, blue)");
        std::vector<glm::vec3>& c = e.name == "vertex" ? vertex : face;
        c.assign(e.count, glm::vec3(0.0f));
        return &c;
    }
};

// A binary float or double.
double read_real(const std::string& b, size_t pos, const Type& t, bool big_endian) {
    uint64_t bits = static_cast<uint64_t>(read_int(b, pos, Type{t.size, true, false}, big_endian));
    if (t.size == 4) {
        uint32_t u = static_cast<uint32_t>(bits);
        float f;
        std::memcpy(&f, &u, 4);
        return f;
    }
    double d;
    std::memcpy(&d, &bits, 8);
    return d;
}

// Walks the binary data element by element so that every list fits in the file: Assimp sizes
// a list by its length field before reading it.
void check_binary(const std::string& b, const Header& h, const std::string& name,
                  Colours& colours) {
    const bool big = h.format == Format::BinaryBig;
    uint64_t pos = h.data_start;
    const uint64_t size = b.size();
    for (const Element& e : h.elements) {
        bool lists = false;
        uint64_t stride = 0;
        for (const Property& p : e.props) {
            lists = lists || p.list;
            stride += p.type.size;
        }
        auto truncated = [&](uint64_t i) {
            return fail(name, 0,
                        "truncated binary data: element '" + e.name + "' " + std::to_string(i) +
                            " of " + std::to_string(e.count) + " runs past the end of the file (" +
                            std::to_string(size) + " bytes)");
        };
        std::vector<glm::vec3>* colour = colours.of(e, name);
        if (!lists && !colour) {  // fixed stride (no overflow: check_sizes has bounded the size)
            pos += e.count * stride;
            if (pos > size) throw truncated(e.count - 1);
            continue;
        }
        FaceLists faces;
        for (uint64_t i = 0; i < e.count; ++i) {
            faces.start(e);
            for (const Property& p : e.props) {
                if (!p.list) {
                    if (pos + p.type.size > size) throw truncated(i);
                    if (p.channel >= 0)
                        (*colour)[i][p.channel] =
                            static_cast<float>(read_real(b, pos, p.type, big));
                    pos += p.type.size;
                    continue;
                }
                if (pos + p.count.size > size) throw truncated(i);
                int64_t n = read_int(b, pos, p.count, big);
                pos += p.count.size;
                if (n < 0)
                    throw fail(name, 0,
                               "element '" + e.name + "' " + std::to_string(i) + ": list '" +
                                   p.name + "' has negative length " + std::to_string(n));
                if (static_cast<uint64_t>(n) > (size - pos) / p.type.size) throw truncated(i);
                pos += static_cast<uint64_t>(n) * p.type.size;
                faces.list(p, static_cast<uint64_t>(n));
            }
            faces.check(name, 0, i);
        }
    }
}

bool is_number(const std::string& s) {
    errno = 0;
    char* end = nullptr;
    std::strtod(s.c_str(), &end);
    return end != s.c_str() && *end == '\0';
}

// Walks the ASCII data as Assimp reads it, one line per element: every value a number, every
// list no longer than what its line holds.
void check_ascii(const std::string& b, const Header& h, const std::string& name, Colours& colours) {
    size_t pos = h.data_start;
    int line_no = h.data_line - 1;
    std::string line;
    FaceLists faces;
    for (const Element& e : h.elements) {
        std::vector<glm::vec3>* colour = colours.of(e, name);
        for (uint64_t i = 0; i < e.count; ++i) {
            faces.start(e);
            // Built only for messages: this loop runs once per vertex and face.
            auto which = [&] { return "element '" + e.name + "' " + std::to_string(i); };
            if (!next_line(b, pos, line))
                throw fail(name, line_no,
                           "the data ends early: " + which() + " of " + std::to_string(e.count) +
                               " is missing");
            ++line_no;
            if (!printable(line)) throw fail(name, line_no, "data line with a control character");
            std::vector<std::string> t = split(line);
            if (t.empty()) throw fail(name, line_no, "blank line in the data (" + which() + ")");
            size_t k = 0;
            for (const Property& p : e.props) {
                if (k >= t.size()) throw fail(name, line_no, which() + " has too few values");
                if (!p.list) {
                    if (!is_number(t[k]))
                        throw fail(name, line_no, "'" + t[k] + "' is not a number");
                    if (p.channel >= 0)
                        (*colour)[i][p.channel] = std::strtof(t[k].c_str(), nullptr);
                    ++k;
                    continue;
                }
                const std::string& c = t[k++];
                if (c.empty() || c.size() > 10 ||
                    c.find_first_not_of("0123456789") != std::string::npos)
                    throw fail(name, line_no,
                               which() + ": list length '" + c + "' is not a non-negative integer");
                uint64_t n = std::strtoull(c.c_str(), nullptr, 10);
                if (n > t.size() - k)
                    throw fail(name, line_no,
                               which() + ": list of " + std::to_string(n) +
                                   " values, but the line holds only " +
                                   std::to_string(t.size() - k));
                for (uint64_t j = 0; j < n; ++j)
                    if (!is_number(t[k + j]))
                        throw fail(name, line_no, "'" + t[k + j] + "' is not a number");
                k += n;
                faces.list(p, n);
            }
            faces.check(name, line_no, i);
        }
    }
}

Colours check_layout(const std::string& b, const Header& h, const std::string& name) {
    const Element* v = find(h, "vertex");
    if (!v) throw fail(name, 0, "no vertex element");
    for (const char* axis : {"x", "y", "z"}) {
        bool found = false;
        for (const Property& p : v->props) found = found || (!p.list && p.name == axis);
        if (!found)
            throw fail(name, v->line, std::string("element vertex has no property ") + axis);
    }
    // Assimp 5.2 keeps only one triangle of each strip list.
    if (const Element* s = find(h, "tristrips"))
        throw fail(name, s->line,
                   "element tristrips is not supported (faces only): Assimp 5.2 drops triangles "
                   "of strips");
    const Element* f = find(h, "face");
    if (!f || f->count == 0) throw fail(name, 0, "no faces (the header declares no face element)");
    // Assimp converts indices to unsigned integers whatever their type (a NaN float included).
    for (const Property& p : f->props)
        if (p.list && (p.name == "vertex_indices" || p.name == "vertex_index") && !p.type.integer)
            throw fail(name, f->line, "element face: list '" + p.name + "' must hold integers");
    check_sizes(b, h, name);
    Colours colours;
    if (h.format == Format::Ascii)
        check_ascii(b, h, name, colours);
    else
        check_binary(b, h, name, colours);
    return colours;
}

bool finite(const aiVector3D& v) {
    return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Positions and normals must be finite and faces must name existing vertices, checked before
// Assimp triangulates (it reads the vertices of every polygon it cuts).
void check_mesh(const aiMesh& m, const std::string& name) {
    for (unsigned i = 0; i < m.mNumVertices; ++i) {
        if (!finite(m.mVertices[i]))
            throw fail(name, 0, "vertex " + std::to_string(i) + " is not finite");
        if (m.mNormals && !finite(m.mNormals[i]))
            throw fail(name, 0, "vertex " + std::to_string(i) + " has a non-finite normal");
        if (m.mTextureCoords[0] && !finite(m.mTextureCoords[0][i]))
            throw fail(name, 0,
                       "vertex " + std::to_string(i) + " has non-finite texture coordinates");
    }
    for (unsigned f = 0; f < m.mNumFaces; ++f)
        for (unsigned k = 0; k < m.mFaces[f].mNumIndices; ++k)
            if (m.mFaces[f].mIndices[k] >= m.mNumVertices)
                throw fail(name, 0,
                           "face " + std::to_string(f) + " refers to vertex " +
                               std::to_string(m.mFaces[f].mIndices[k]) + ", but there are " +
                               std::to_string(m.mNumVertices) + " vertices");
}
}  // namespace

MeshData load_ply_memory(const std::string& bytes, const std::string& name) {
    Header h = read_header(bytes, name);
    const Colours colours = check_layout(bytes, h, name);

    Assimp::Importer importer;
    // No post-processing at first: positions stay as in the file, in file order, for the checks.
    const aiScene* scene = importer.ReadFileFromMemory(bytes.data(), bytes.size(), 0, "ply");
    if (!scene) throw fail(name, 0, std::string("cannot read PLY: ") + importer.GetErrorString());
    bool polygons = false;
    for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
        const aiMesh& m = *scene->mMeshes[i];
        check_mesh(m, name);
        for (unsigned f = 0; f < m.mNumFaces; ++f) polygons |= m.mFaces[f].mNumIndices > 3;
    }
    // Only where there is something to cut: Assimp's triangulation asserts (and aborts the
    // process) on a mesh it marked as polygons without a face above three corners, which a
    // face with no corners makes (found by tests/fuzz/fuzz_ply).
    // Face colours follow Assimp's faces one to one, which its triangulation would cut.
    if (polygons && !colours.face.empty())
        throw fail(name, 0,
                   "face colours on faces of more than three corners are not supported "
                   "(triangulate the mesh first)");
    if (polygons) scene = importer.ApplyPostProcessing(aiProcess_Triangulate);
    if (!scene) throw fail(name, 0, std::string("cannot read PLY: ") + importer.GetErrorString());

    MeshData out;
    uint32_t first_vertex = 0;  // of this mesh, so that the vertex ids of meshes differ
    for (unsigned i = 0; i < scene->mNumMeshes; ++i) {
        const aiMesh& m = *scene->mMeshes[i];
        for (unsigned f = 0; f < m.mNumFaces; ++f) {
            const aiFace& face = m.mFaces[f];
            if (face.mNumIndices != 3) continue;  // points and lines
            Triangle t;
            TriangleShading sh;
            float* v = &t.v0x;
            for (int k = 0; k < 3; ++k) {
                unsigned j = face.mIndices[k];
                v[3 * k] = m.mVertices[j].x;
                v[3 * k + 1] = m.mVertices[j].y;
                v[3 * k + 2] = m.mVertices[j].z;
                if (m.mNormals)
                    sh.n[k] = glm::vec3(m.mNormals[j].x, m.mNormals[j].y, m.mNormals[j].z);
                if (m.mTextureCoords[0])
                    sh.uv[k] = glm::vec2(m.mTextureCoords[0][j].x, m.mTextureCoords[0][j].y);
            }
            clean_normals(sh);
            out.triangles.push_back(t);
            out.shading.push_back(sh);
            for (int k = 0; k < 3 && !colours.vertex.empty(); ++k) {
                size_t j = first_vertex + face.mIndices[k];
                if (j >= colours.vertex.size())
                    throw fail(name, 0,
                               "vertex colours: vertex " + std::to_string(j) + " of " +
                                   std::to_string(colours.vertex.size()));
                out.vertex_color.push_back(colours.vertex[j]);
            }
            if (!colours.face.empty()) out.face_color.push_back(colours.face.at(f));
            for (int k = 0; k < 3; ++k) out.vertex_ids.push_back(first_vertex + face.mIndices[k]);
        }
        first_vertex += m.mNumVertices;
    }
    if (out.triangles.empty()) throw fail(name, 0, "no faces (no face has three vertices)");
    return out;
}

MeshData load_ply(const std::string& path) {
    return load_ply_memory(read_mesh_file(path, "PLY"), path);
}
}  // namespace tide
