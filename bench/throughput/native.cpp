#include "throughput/native.h"

#include "throughput/parallel.h"

namespace tide::bench {
void Hits::resize(size_t n) {
    for (std::vector<float>* c : {&t, &px, &py, &pz, &nx, &ny, &nz}) c->resize(n);
    prim.resize(n);
}

NativeTracer::NativeTracer(const Bvh& bvh, const std::vector<uint32_t>& prim_info, int threads)
    : bvh_(bvh), prim_info_(prim_info), threads_(threads) {}

void NativeTracer::trace(const RayBatch& b, Hits& out) const {
    out.resize(b.size());
    const BvhNode* nodes = bvh_.nodes.data();
    const Triangle* tris = bvh_.tris.data();
    const uint32_t* info = prim_info_.data();
    const int any = b.any_hit ? 1 : 0;
    parallel_chunks(
        b.size(), threads_, chunk_for(b.size(), threads_), [&](size_t begin, size_t end) {
            for (size_t i = begin; i < end; ++i) {
                Vec3 org = vec3(b.ox[i], b.oy[i], b.oz[i]), dir = vec3(b.dx[i], b.dy[i], b.dz[i]);
                Hit h = bvh_trace(nodes, tris, info, org, dir, b.tmax[i], any);
                out.t[i] = h.t;
                if (any) {
                    out.prim[i] = h.prim == TIDE_NO_HIT ? TIDE_NO_HIT : 0u;
                    continue;
                }
                out.prim[i] = h.prim;
                // What extend computes for a hit (without shading normals and uvs).
                Vec3 p = org, ng = vec3(0.0f, 0.0f, 1.0f);
                if (h.prim != TIDE_NO_HIT) {
                    Triangle tri = load_triangle(tris, h.prim);
                    p = tri_point(tri, h.b1, h.b2);
                    ng = v_normalize(tri_normal(tri));
                }
                out.px[i] = p.x;
                out.py[i] = p.y;
                out.pz[i] = p.z;
                out.nx[i] = ng.x;
                out.ny[i] = ng.y;
                out.nz[i] = ng.z;
            }
        });
}
}  // namespace tide::bench
