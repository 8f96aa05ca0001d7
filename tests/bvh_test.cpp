// Device BVH traversal (the real extend and connect kernels) against brute force over every
// triangle with the same watertight test compiled as C++.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <thread>

#include <glm/gtc/matrix_transform.hpp>

#include "bvh/bvh.h"
#include "cl/program.h"
#include "cl/stage.h"
#include "render/path_state.h"
#include "test_util.h"

namespace tide {
namespace {
// A soup of small random triangles around [-1, 1]^3: deep trees, overlapping boxes, many ties
// of nearly equal distance.
std::vector<Triangle> random_mesh(int n, std::mt19937& rng, float size = 0.08f) {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), s(-size, size);
    std::vector<Triangle> tris;
    for (int i = 0; i < n; ++i) {
        float cx = u(rng), cy = u(rng), cz = u(rng);
        tris.push_back({cx + s(rng), cy + s(rng), cz + s(rng), cx + s(rng), cy + s(rng),
                        cz + s(rng), cx + s(rng), cy + s(rng), cz + s(rng)});
    }
    return tris;
}

Hit brute_force(const std::vector<Triangle>& tris, Vec3 org, Vec3 dir, float tmax, bool any) {
    Hit best{tmax, 0.0f, 0.0f, TIDE_NO_HIT};
    WatertightRay wr = watertight_setup(org, dir);
    for (uint32_t i = 0; i < tris.size(); ++i) {
        TriHit h = watertight_intersect(wr, tris[i], best.t);
        if (h.t > 0.0f) {
            best = {h.t, h.b1, h.b2, i};
            if (any) break;
        }
    }
    return best;
}

// 1e-4 relative, with an absolute floor for hits next to the origin: there t comes from the
// difference of coordinates of size 1, and the device may contract a * b + c into an FMA
// where the host does not, so differences of a few ulps of 1 (1e-7) are expected.
float t_tol(float t) {
    return 1e-4f * t + 1e-6f;
}

struct Rays {
    std::vector<float> ox, oy, oz, dx, dy, dz, tmax;
};

// Origins uniform in [-extent, extent]^3, directions uniform, tmax uniform in [t_lo, t_hi).
Rays random_rays(int n, std::mt19937& rng, float extent = 1.2f, float t_lo = 0.05f,
                 float t_hi = 2.0f) {
    std::uniform_real_distribution<float> u(-extent, extent), t(t_lo, t_hi);
    std::normal_distribution<float> g;
    Rays r;
    for (int i = 0; i < n; ++i) {
        float x = g(rng), y = g(rng), z = g(rng), l = std::sqrt(x * x + y * y + z * z);
        r.ox.push_back(u(rng));
        r.oy.push_back(u(rng));
        r.oz.push_back(u(rng));
        r.dx.push_back(x / l);
        r.dy.push_back(y / l);
        r.dz.push_back(z / l);
        r.tmax.push_back(t(rng));
    }
    return r;
}

class BvhDevice : public ::testing::Test {
  protected:
    void SetUp() override {
        dev_ = test::device();
        ctx_ = cl::Context(dev_.device);
        q_ = cl::CommandQueue(ctx_, dev_.device);
    }
    template <typename T>
    cl::Buffer upload(const std::vector<T>& v) {
        return cl::Buffer(ctx_, CL_MEM_READ_WRITE | CL_MEM_COPY_HOST_PTR, v.size() * sizeof(T),
                          const_cast<T*>(v.data()));
    }
    template <typename T>
    std::vector<T> download(const cl::Buffer& b, size_t n) {
        std::vector<T> v(n);
        q_.enqueueReadBuffer(b, CL_TRUE, 0, n * sizeof(T), v.data());
        return v;
    }
    // A path state holding rays r as camera rays (depth 0), which extend ends at their tmax:
    // here unbounded.
    PathStateBuffers camera_rays(const Rays& r) {
        const size_t n = r.ox.size();
        PathStateBuffers ps;
        ps.allocate(ctx_, n, TIDE_PSG_ALL);
        q_.enqueueWriteBuffer(ps.org_x, CL_TRUE, 0, n * 4, r.ox.data());
        q_.enqueueWriteBuffer(ps.org_y, CL_TRUE, 0, n * 4, r.oy.data());
        q_.enqueueWriteBuffer(ps.org_z, CL_TRUE, 0, n * 4, r.oz.data());
        q_.enqueueWriteBuffer(ps.dir_x, CL_TRUE, 0, n * 4, r.dx.data());
        q_.enqueueWriteBuffer(ps.dir_y, CL_TRUE, 0, n * 4, r.dy.data());
        q_.enqueueWriteBuffer(ps.dir_z, CL_TRUE, 0, n * 4, r.dz.data());
        std::vector<uint32_t> depth0(n, 0u);
        std::vector<float> unbounded(n, TIDE_INF);
        q_.enqueueWriteBuffer(ps.depth, CL_TRUE, 0, n * 4, depth0.data());
        q_.enqueueWriteBuffer(ps.tmax, CL_TRUE, 0, n * 4, unbounded.data());
        return ps;
    }
    // Shadow rays along r (s = d tmax, since connect traces (0, 1]); unoccluded rays add
    // sh_r = 1 to rad_r = 0.
    void shadow_rays(PathStateBuffers& ps, const Rays& r, std::vector<float>& sx,
                     std::vector<float>& sy, std::vector<float>& sz) {
        const size_t n = r.ox.size();
        std::vector<float> one(n, 1.0f), zero(n, 0.0f);
        sx.resize(n);
        sy.resize(n);
        sz.resize(n);
        for (size_t i = 0; i < n; ++i) {
            sx[i] = r.dx[i] * r.tmax[i];
            sy[i] = r.dy[i] * r.tmax[i];
            sz[i] = r.dz[i] * r.tmax[i];
        }
        q_.enqueueWriteBuffer(ps.sh_org_x, CL_TRUE, 0, n * 4, r.ox.data());
        q_.enqueueWriteBuffer(ps.sh_org_y, CL_TRUE, 0, n * 4, r.oy.data());
        q_.enqueueWriteBuffer(ps.sh_org_z, CL_TRUE, 0, n * 4, r.oz.data());
        q_.enqueueWriteBuffer(ps.sh_dir_x, CL_TRUE, 0, n * 4, sx.data());
        q_.enqueueWriteBuffer(ps.sh_dir_y, CL_TRUE, 0, n * 4, sy.data());
        q_.enqueueWriteBuffer(ps.sh_dir_z, CL_TRUE, 0, n * 4, sz.data());
        for (cl::Buffer* b : {&ps.sh_r, &ps.sh_g, &ps.sh_b})
            q_.enqueueWriteBuffer(*b, CL_TRUE, 0, n * 4, one.data());
        for (cl::Buffer* b : {&ps.rad_r, &ps.rad_g, &ps.rad_b, &ps.clamped, &ps.sh_clamped})
            q_.enqueueWriteBuffer(*b, CL_TRUE, 0, n * 4, zero.data());
    }
    // The kernels are built with the tree's own stack size, as renders build them, and with
    // TIDE_INSTANCES for a two-level tree (prim_info then marks its instance records).
    void run(const char* name, PathStateBuffers& ps, const Bvh& bvh, uint32_t n) {
        const bool two_level = !bvh.instances.empty();
        const std::string options = "-DTIDE_BVH_STACK=" + std::to_string(bvh.stack) +
                                    (two_level ? " -DTIDE_INSTANCES" : "");
        if (program_options_ != options) {
            program_ = build_program(ctx_, dev_.device, {"extend.cl", "connect.cl"}, options);
            program_options_ = options;
        }
        cl::Kernel k(program_, name);
        ps.set_args(k);
        std::vector<uint32_t> ids(n);
        for (uint32_t i = 0; i < n; ++i) ids[i] = i;
        cl::Buffer queue = upload(ids), nodes = upload(bvh.nodes), tris = upload(bvh.tris);
        cl_uint a = ps.field_count();
        k.setArg(a++, queue);
        k.setArg(a++, n);
        k.setArg(a++, nodes);
        k.setArg(a++, tris);
        std::vector<uint32_t> kinds(bvh.tris.size(), 0u);  // all triangles, or instances
        const uint32_t inputs = static_cast<uint32_t>(bvh.tris.size() - bvh.instances.size());
        for (size_t i = 0; two_level && i < kinds.size(); ++i)
            if (bvh.order[i] >= inputs) kinds[i] = TIDE_PRIM_INSTANCE | (bvh.order[i] - inputs);
        cl::Buffer info = upload(kinds);
        k.setArg(a++, info);
        cl::Buffer instances = upload(two_level ? bvh.instances : std::vector<Instance>(1));
        if (two_level) k.setArg(a++, instances);
        cl::Buffer unused = upload(std::vector<float>(1, 0.0f));  // normals, uvs: not built
        if (std::string(name) == "extend") {
            k.setArg(a++, unused);
            k.setArg(a++, unused);
        }
        cl::Buffer counters = upload(std::vector<Counters>(1, Counters{}));
        if (std::string(name) == "connect") k.setArg(a++, counters);
        size_t global = (n + 63) / 64 * 64;
        q_.enqueueNDRangeKernel(k, cl::NullRange, cl::NDRange(global), cl::NDRange(64));
        q_.finish();
    }
    DeviceInfo dev_;
    cl::Context ctx_;
    cl::CommandQueue q_;
    cl::Program program_;
    std::string program_options_;
};

TEST_F(BvhDevice, ClosestAndAnyHitMatchBruteForce) {
    const int n_tris = test::small() ? 1000 : 12000;
    const uint32_t n_rays = test::small() ? 256 : 100000;
    std::mt19937 rng(12345);
    // Fewer, larger triangles when small, so hits and misses stay balanced.
    std::vector<Triangle> mesh = random_mesh(n_tris, rng, test::small() ? 0.3f : 0.08f);
    Bvh bvh = build_bvh(mesh);
    Rays r = random_rays(n_rays, rng);

    PathStateBuffers ps = camera_rays(r);
    run("extend", ps, bvh, n_rays);
    std::vector<float> t = download<float>(ps.hit_t, n_rays);
    std::vector<uint32_t> prim = download<uint32_t>(ps.hit_prim, n_rays);

    std::vector<float> sx, sy, sz;
    shadow_rays(ps, r, sx, sy, sz);
    run("connect", ps, bvh, n_rays);
    std::vector<float> unoccluded = download<float>(ps.rad_r, n_rays);

    // Brute force on all cores: 100k rays x 12k triangles x 2 is a few billion tests.
    std::vector<Hit> closest(n_rays);
    std::vector<char> blocked(n_rays);
    std::vector<std::thread> pool;
    unsigned n_threads = std::max(1u, std::thread::hardware_concurrency());
    for (unsigned w = 0; w < n_threads; ++w)
        pool.emplace_back([&, w] {
            for (uint32_t i = w; i < n_rays; i += n_threads) {
                Vec3 o = vec3(r.ox[i], r.oy[i], r.oz[i]), d = vec3(r.dx[i], r.dy[i], r.dz[i]);
                closest[i] = brute_force(bvh.tris, o, d, TIDE_INF, false);
                blocked[i] = brute_force(bvh.tris, o, vec3(sx[i], sy[i], sz[i]), 1.0f, true).prim !=
                             TIDE_NO_HIT;
            }
        });
    for (std::thread& t : pool) t.join();

    int hits = 0, occluded = 0, wrong_closest = 0, wrong_any = 0;
    for (uint32_t i = 0; i < n_rays; ++i) {
        const Hit& ref = closest[i];
        hits += ref.prim != TIDE_NO_HIT;
        bool same = prim[i] == ref.prim ||
                    (prim[i] != TIDE_NO_HIT && ref.prim != TIDE_NO_HIT &&
                     std::fabs(t[i] - ref.t) <= t_tol(ref.t));  // a tie: another primitive at t
        if (!same && ++wrong_closest <= 5)
            ADD_FAILURE() << "ray " << i << ": device prim " << prim[i] << " t " << t[i]
                          << ", brute force prim " << ref.prim << " t " << ref.t;
        if (prim[i] == ref.prim && ref.prim != TIDE_NO_HIT)
            EXPECT_NEAR(t[i], ref.t, t_tol(ref.t)) << "ray " << i;
        bool ref_occ = blocked[i];
        occluded += ref_occ;
        if ((unoccluded[i] == 0.0f) != ref_occ && ++wrong_any <= 5)
            ADD_FAILURE() << "shadow ray " << i << ": device occluded " << (unoccluded[i] == 0.0f)
                          << ", brute force " << ref_occ;
    }
    EXPECT_EQ(wrong_closest, 0);
    EXPECT_EQ(wrong_any, 0);
    // The test is only meaningful if both outcomes occur often.
    EXPECT_GT(hits, static_cast<int>(n_rays / 4));
    EXPECT_LT(hits, static_cast<int>(n_rays));
    EXPECT_GT(occluded, static_cast<int>(n_rays / 10));
    EXPECT_LT(occluded, static_cast<int>(n_rays * 9 / 10));
}

// A two-level BVH (instances of two groups, placed by rotations, translations, uniform and
// non-uniform scales and a mirror, beside world triangles) against brute force over the same
// scene flattened into world space: the same hits (up to ties) and distances, the hit point
// on the ray, the geometric normal the placed group's (Mitsuba's instance normal, the inverse
// transpose: against the winding where the placement mirrors), the same shadow-ray verdicts.
// Control: with one instance's world-to-group transform moved, the hits must differ.
TEST_F(BvhDevice, TwoLevelTreesMatchTheFlattenedScene) {
    const uint32_t n_rays = test::small() ? 512 : 20000;
    std::mt19937 rng(777);
    std::vector<Triangle> group_a = random_mesh(300, rng, 0.3f),
                          group_b = random_mesh(150, rng, 0.3f), world = random_mesh(60, rng, 0.2f);
    std::vector<Triangle> prims = world;
    std::vector<uint32_t> group_of(world.size(), kNoGroup);
    for (const Triangle& t : group_a) prims.push_back(t), group_of.push_back(0);
    for (const Triangle& t : group_b) prims.push_back(t), group_of.push_back(1);
    const glm::vec3 axis[3] = {{0, 1, 0}, {1, 1, 0}, {0.3f, -1, 2}};
    const glm::vec3 scale[6] = {{1, 1, 1},  {0.5f, 0.5f, 0.5f}, {1.6f, 0.6f, 1.0f},
                                {-1, 1, 1}, {0.8f, 1.3f, 0.4f}, {1, 1, 1}};
    std::vector<BvhInstance> placed;
    std::uniform_real_distribution<float> pos(-3.0f, 3.0f), angle(0.0f, 6.28f);
    for (int i = 0; i < 6; ++i) {
        glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(pos(rng), pos(rng), pos(rng)));
        m = glm::rotate(m, angle(rng), glm::normalize(axis[i % 3]));
        placed.push_back({static_cast<uint32_t>(i % 2), glm::scale(m, scale[i])});
    }
    Bvh bvh = build_two_level(prims, nullptr, group_of, 2, placed);
    ASSERT_EQ(bvh.instances.size(), placed.size());
    ASSERT_EQ(bvh.tris.size(), prims.size() + placed.size());  // each group stored once

    // The flattened scene, with each triangle's source and whether its placement mirrors.
    std::vector<Triangle> flat = world;
    std::vector<uint32_t> source(world.size());
    std::vector<float> side(world.size(), 1.0f);
    for (uint32_t i = 0; i < world.size(); ++i) source[i] = i;
    for (const BvhInstance& in : placed) {
        const uint32_t first = in.group == 0 ? static_cast<uint32_t>(world.size())
                                             : static_cast<uint32_t>(world.size() + group_a.size());
        const std::vector<Triangle>& g = in.group == 0 ? group_a : group_b;
        for (uint32_t k = 0; k < g.size(); ++k) {
            const Triangle& t = g[k];
            glm::vec3 v[3] = {{t.v0x, t.v0y, t.v0z}, {t.v1x, t.v1y, t.v1z}, {t.v2x, t.v2y, t.v2z}};
            for (glm::vec3& p : v) p = glm::vec3(in.to_world * glm::vec4(p, 1.0f));
            flat.push_back(
                {v[0].x, v[0].y, v[0].z, v[1].x, v[1].y, v[1].z, v[2].x, v[2].y, v[2].z});
            source.push_back(first + k);
            side.push_back(glm::determinant(glm::mat3(in.to_world)) < 0.0f ? -1.0f : 1.0f);
        }
    }
    Rays r = random_rays(static_cast<int>(n_rays), rng, 1.35f, 0.5f, 6.0f);
    auto mismatches = [&](const Bvh& tree, int* hits, int* occluded) {
        PathStateBuffers ps = camera_rays(r);
        run("extend", ps, tree, n_rays);
        std::vector<float> th = download<float>(ps.hit_t, n_rays);
        std::vector<uint32_t> prim = download<uint32_t>(ps.hit_prim, n_rays);
        std::vector<float> px = download<float>(ps.hit_px, n_rays),
                           py = download<float>(ps.hit_py, n_rays),
                           pz = download<float>(ps.hit_pz, n_rays),
                           nx = download<float>(ps.hit_nx, n_rays),
                           ny = download<float>(ps.hit_ny, n_rays),
                           nz = download<float>(ps.hit_nz, n_rays);
        std::vector<float> sx, sy, sz;
        shadow_rays(ps, r, sx, sy, sz);
        run("connect", ps, tree, n_rays);
        std::vector<float> unoccluded = download<float>(ps.rad_r, n_rays);
        int wrong = 0;
        for (uint32_t i = 0; i < n_rays; ++i) {
            Vec3 org = vec3(r.ox[i], r.oy[i], r.oz[i]), dir = vec3(r.dx[i], r.dy[i], r.dz[i]);
            Hit ref = brute_force(flat, org, dir, TIDE_INF, false);
            bool blocked =
                brute_force(flat, org, vec3(sx[i], sy[i], sz[i]), 1.0f, true).prim != TIDE_NO_HIT;
            *hits += ref.prim != TIDE_NO_HIT;
            *occluded += blocked;
            wrong += (unoccluded[i] == 0.0f) != blocked;
            if ((prim[i] == TIDE_NO_HIT) != (ref.prim == TIDE_NO_HIT)) {
                ++wrong;
                continue;
            }
            if (ref.prim == TIDE_NO_HIT) continue;
            const float tol = 1e-4f * ref.t + 1e-5f;
            if (std::fabs(th[i] - ref.t) > tol) {
                ++wrong;
                continue;
            }
            if (tree.order[prim[i]] != source[ref.prim]) continue;  // a tie at the same t
            Vec3 p = v_add(org, v_scale(dir, ref.t)), n = v_normalize(tri_normal(flat[ref.prim]));
            float dist = std::sqrt(v_length2(v_sub(vec3(px[i], py[i], pz[i]), p)));
            float cos = v_dot(vec3(nx[i], ny[i], nz[i]), n) * side[ref.prim];
            wrong += dist > 1e-4f || cos < 0.9999f;
        }
        return wrong;
    };
    int hits = 0, occluded = 0;
    EXPECT_EQ(mismatches(bvh, &hits, &occluded), 0);
    EXPECT_GT(hits, static_cast<int>(n_rays / 5));
    EXPECT_LT(hits, static_cast<int>(n_rays * 9 / 10));
    EXPECT_GT(occluded, static_cast<int>(n_rays / 10));
    EXPECT_LT(occluded, static_cast<int>(n_rays * 9 / 10));

    Bvh moved = bvh;  // the control
    moved.instances[2].to_group[3] += 0.05f;
    int unused = 0;
    EXPECT_GT(mismatches(moved, &unused, &unused), static_cast<int>(n_rays / 100));
}

// Closed meshes probed from inside (issue 8): the cube [-1, 1]^3 as an 8 x 8 grid per face and
// a subdivided octahedron (vertices on the axes), with rays exactly along the axes, through
// every vertex and edge midpoint, and in random directions, from the centre, from points on
// the axes and from random interior points. A watertight traversal lets none escape.
std::vector<Triangle> closed_cube(int n) {
    std::vector<Triangle> tris;
    for (int axis = 0; axis < 3; ++axis)
        for (int side = -1; side <= 1; side += 2)
            for (int j = 0; j < n; ++j)
                for (int i = 0; i < n; ++i) {
                    auto p = [&](int a, int b) {
                        float q[3];
                        q[axis] = float(side);
                        q[(axis + 1) % 3] = -1.0f + 2.0f * a / n;
                        q[(axis + 2) % 3] = -1.0f + 2.0f * b / n;
                        return vec3(q[0], q[1], q[2]);
                    };
                    Vec3 a = p(i, j), b = p(i + 1, j), c = p(i + 1, j + 1), d = p(i, j + 1);
                    tris.push_back({a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z});
                    tris.push_back({a.x, a.y, a.z, c.x, c.y, c.z, d.x, d.y, d.z});
                }
    return tris;
}
std::vector<Triangle> closed_octahedron(int levels) {
    std::vector<std::array<Vec3, 3>> f;
    const Vec3 ax[6] = {vec3(1, 0, 0),  vec3(-1, 0, 0), vec3(0, 1, 0),
                        vec3(0, -1, 0), vec3(0, 0, 1),  vec3(0, 0, -1)};
    for (int x = 0; x < 2; ++x)
        for (int y = 2; y < 4; ++y)
            for (int z = 4; z < 6; ++z) f.push_back({ax[x], ax[y], ax[z]});
    // Midpoints are computed from the sorted pair, so shared edges split at one point.
    auto mid = [](Vec3 a, Vec3 b) {
        bool s = a.x < b.x || (a.x == b.x && (a.y < b.y || (a.y == b.y && a.z < b.z)));
        Vec3 p = s ? a : b, q = s ? b : a;
        return vec3(0.5f * (p.x + q.x), 0.5f * (p.y + q.y), 0.5f * (p.z + q.z));
    };
    for (int l = 0; l < levels; ++l) {
        std::vector<std::array<Vec3, 3>> g;
        for (const auto& t : f) {
            Vec3 ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
            g.push_back({t[0], ab, ca});
            g.push_back({ab, t[1], bc});
            g.push_back({ca, bc, t[2]});
            g.push_back({ab, bc, ca});
        }
        f.swap(g);
    }
    std::vector<Triangle> tris;
    for (const auto& t : f)
        tris.push_back({t[0].x, t[0].y, t[0].z, t[1].x, t[1].y, t[1].z, t[2].x, t[2].y, t[2].z});
    return tris;
}

TEST_F(BvhDevice, ClosedMeshesLetNoRayEscapeFromInside) {
    // Per mesh: 1e6 in all; under Oclgrind (small) the first 256, along the axes and through
    // the first vertices and edges.
    const uint32_t n_rays = test::small() ? 256 : 500000;
    for (int mesh = 0; mesh < 2; ++mesh) {
        SCOPED_TRACE(mesh == 0 ? "cube" : "octahedron");
        std::vector<Triangle> tris = mesh == 0 ? closed_cube(8) : closed_octahedron(4);
        Bvh bvh = build_bvh(tris);
        // Targets: the axes, every vertex and edge midpoint, then random directions.
        std::vector<Vec3> targets;
        for (int k = 0; k < 3; ++k)
            for (float s : {-1.0f, 1.0f})
                targets.push_back(vec3(k == 0 ? s : 0.0f, k == 1 ? s : 0.0f, k == 2 ? s : 0.0f));
        for (const Triangle& t : tris) {
            targets.push_back(tri_v0(t));
            targets.push_back(v_scale(v_add(tri_v0(t), tri_v1(t)), 0.5f));
            targets.push_back(v_scale(v_add(tri_v1(t), tri_v2(t)), 0.5f));
        }
        const float inner = mesh == 0 ? 0.9f : 0.5f;  // inside the octahedron: |x|+|y|+|z| < 1
        std::vector<Vec3> origins = {vec3(0, 0, 0), vec3(0.5f * inner, 0, 0),
                                     vec3(0, -0.3f * inner, 0), vec3(0, 0, 0.7f * inner)};
        std::mt19937 rng(2026 + mesh);
        std::uniform_real_distribution<float> u(-inner / 1.8f, inner / 1.8f);
        std::normal_distribution<float> g;
        Rays r;
        for (uint32_t i = 0; i < n_rays; ++i) {
            Vec3 o = i < 4 * targets.size() ? origins[i % 4] : vec3(u(rng), u(rng), u(rng));
            Vec3 d =
                i < 4 * targets.size() ? v_sub(targets[i / 4], o) : vec3(g(rng), g(rng), g(rng));
            // Axis rays from axis points stay exact; the others are normalized.
            if (!(d.x == 0 && d.y == 0) && !(d.y == 0 && d.z == 0) && !(d.x == 0 && d.z == 0))
                d = v_normalize(d);
            r.ox.push_back(o.x);
            r.oy.push_back(o.y);
            r.oz.push_back(o.z);
            r.dx.push_back(d.x);
            r.dy.push_back(d.y);
            r.dz.push_back(d.z);
        }
        PathStateBuffers ps = camera_rays(r);
        run("extend", ps, bvh, n_rays);
        std::vector<uint32_t> prim = download<uint32_t>(ps.hit_prim, n_rays);
        std::vector<float> t = download<float>(ps.hit_t, n_rays);
        int escaped = 0;
        for (uint32_t i = 0; i < n_rays; ++i)
            if ((prim[i] == TIDE_NO_HIT || !(t[i] > 0.0f) || t[i] > 4.0f) && ++escaped <= 5)
                ADD_FAILURE() << "ray " << i << " from (" << r.ox[i] << ", " << r.oy[i] << ", "
                              << r.oz[i] << ") along (" << r.dx[i] << ", " << r.dy[i] << ", "
                              << r.dz[i] << ") escaped";
        EXPECT_EQ(escaped, 0);
    }
}

TEST(BvhBuild, EveryTriangleOnceInLeafOrder) {
    std::mt19937 rng(7);
    std::vector<Triangle> mesh = random_mesh(5000, rng);
    Bvh bvh = build_bvh(mesh);
    std::vector<int> seen(mesh.size(), 0);
    for (uint32_t i : bvh.order) seen[i]++;
    for (int s : seen) ASSERT_EQ(s, 1);
    // Each leaf range lies inside its slot's box, every node but the root is some slot's child
    // once, and empty slots (none but after the used ones) have inside-out boxes.
    size_t leaf_tris = 0;
    std::vector<int> parents(bvh.nodes.size(), 0);
    for (const BvhNode& n : bvh.nodes) {
        bool empty_seen = false;
        for (int c = 0; c < TIDE_BVH_WIDTH; ++c) {
            const float lo[3] = {n.bounds[0][c], n.bounds[1][c], n.bounds[2][c]};
            const float hi[3] = {n.bounds[3][c], n.bounds[4][c], n.bounds[5][c]};
            if (lo[0] > hi[0]) {  // empty
                empty_seen = true;
                for (int a = 0; a < 3; ++a) {
                    EXPECT_EQ(lo[a], INFINITY);
                    EXPECT_EQ(hi[a], -INFINITY);
                }
                EXPECT_EQ(n.count[c], 0u);
                continue;
            }
            EXPECT_FALSE(empty_seen) << "a used slot after an empty one";
            if (n.count[c] == 0) {
                ASSERT_LT(n.child[c], bvh.nodes.size());
                EXPECT_GT(n.child[c], 0u);
                parents[n.child[c]]++;
                continue;
            }
            leaf_tris += n.count[c];
            for (uint32_t t = n.child[c]; t < n.child[c] + n.count[c]; ++t) {
                const float* v = &bvh.tris[t].v0x;
                for (int k = 0; k < 9; ++k) {
                    EXPECT_GE(v[k], lo[k % 3]);
                    EXPECT_LE(v[k], hi[k % 3]);
                }
            }
        }
    }
    EXPECT_EQ(leaf_tris, mesh.size());
    EXPECT_EQ(parents[0], 0);
    for (size_t i = 1; i < parents.size(); ++i) EXPECT_EQ(parents[i], 1) << "node " << i;
    // Wide nodes are mostly full: a 5000-triangle soup needs far fewer than the binary tree's
    // thousand-odd inner nodes, in fewer levels.
    EXPECT_LT(bvh.nodes.size() * (TIDE_BVH_WIDTH - 1), 2 * mesh.size());
    EXPECT_LT(bvh.depth, bvh.binary_depth);
}

// Triangles at exponentially spaced positions make the SAH peel a few off per level: a
// chain-like binary tree (depth 26 for these 240), far deeper than a balanced one (8).
TEST(BvhBuild, DeepChainsAreTraversedExactly) {
    std::vector<Triangle> chain;
    std::vector<float> at;
    for (int i = 0; i < 240; ++i) {
        float x = std::pow(1.3f, static_cast<float>(i));
        at.push_back(x);
        chain.push_back({x, -1, -1, x, 1, -1, x, 0, 1});  // a triangle in the plane at x
    }
    Bvh bvh = build_bvh(chain);
    EXPECT_GE(bvh.binary_depth, 20);
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-0.3f, 0.3f);
    for (int i = 0; i < 240; ++i) {
        // From just before triangle i, along +x: the closest hit is triangle i's plane; from
        // beyond the last one, along -x: the last one's.
        Vec3 o = vec3(at[i] * 0.99f, u(rng), u(rng));
        Hit h =
            bvh_trace(bvh.nodes.data(), bvh.tris.data(), nullptr, o, vec3(1, 0, 0), TIDE_INF, 0);
        Hit ref = brute_force(bvh.tris, o, vec3(1, 0, 0), TIDE_INF, false);
        ASSERT_NE(h.prim, TIDE_NO_HIT) << "ray " << i;
        EXPECT_EQ(h.prim, ref.prim) << "ray " << i;
        EXPECT_EQ(bvh.order[h.prim], static_cast<uint32_t>(i));
        Hit any =
            bvh_trace(bvh.nodes.data(), bvh.tris.data(), nullptr, o, vec3(1, 0, 0), TIDE_INF, 1);
        EXPECT_NE(any.prim, TIDE_NO_HIT);
    }
}

TEST(BvhBuild, OneLeafSceneIsOneNodeWithOneChild) {
    std::vector<Triangle> one = {{0, 0, 0, 1, 0, 0, 0, 1, 0}};
    Bvh bvh = build_bvh(one);
    ASSERT_EQ(bvh.nodes.size(), 1u);
    EXPECT_EQ(bvh.nodes[0].count[0], 1u);
    EXPECT_EQ(bvh.nodes[0].child[0], 0u);
    for (int c = 1; c < TIDE_BVH_WIDTH; ++c) EXPECT_EQ(bvh.nodes[0].bounds[0][c], INFINITY);
    // C++ traversal (the shared header) finds it, and misses beside it.
    Hit h = bvh_trace(bvh.nodes.data(), bvh.tris.data(), nullptr, vec3(0.25f, 0.25f, 1.0f),
                      vec3(0.0f, 0.0f, -1.0f), TIDE_INF, 0);
    EXPECT_EQ(h.prim, 0u);
    EXPECT_FLOAT_EQ(h.t, 1.0f);
    h = bvh_trace(bvh.nodes.data(), bvh.tris.data(), nullptr, vec3(0.75f, 0.75f, 1.0f),
                  vec3(0.0f, 0.0f, -1.0f), TIDE_INF, 0);
    EXPECT_EQ(h.prim, TIDE_NO_HIT);
}

}  // namespace
}  // namespace tide
