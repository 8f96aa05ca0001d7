#include "throughput/embree.h"

#include <chrono>
#include <cmath>
#include <cstring>

#include "error.h"
#include "throughput/parallel.h"

namespace tide::bench {
namespace {
// Embree reports errors through a callback from C code, which must not throw: the first
// error is kept and checked after the build.
void keep_error(void* user, RTCError code, const char* message) {
    std::string* first = static_cast<std::string*>(user);
    if (first->empty())
        *first = "Embree error " + std::to_string(static_cast<int>(code)) + ": " +
                 (message ? message : "");
}

void set_ray(RTCRay& r, const RayBatch& b, size_t i) {
    r.org_x = b.ox[i];
    r.org_y = b.oy[i];
    r.org_z = b.oz[i];
    r.dir_x = b.dx[i];
    r.dir_y = b.dy[i];
    r.dir_z = b.dz[i];
    r.tnear = 0.0f;
    r.tfar = b.tmax[i];
    r.time = 0.0f;
    r.mask = 0xffffffffu;
    r.id = 0;
    r.flags = 0;
}

// One ray per call.
void trace_one(RTCScene scene, const RayBatch& b, size_t i, Hits& out) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    if (b.any_hit) {
        RTCRay r;
        set_ray(r, b, i);
        rtcOccluded1(scene, &ctx, &r);
        out.t[i] = r.tfar;  // -inf when occluded
        out.prim[i] = r.tfar < 0.0f ? 0u : TIDE_NO_HIT;
        return;
    }
    RTCRayHit rh;
    set_ray(rh.ray, b, i);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene, &ctx, &rh);
    bool hit = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    out.t[i] = rh.ray.tfar;
    out.prim[i] = hit ? rh.hit.primID : TIDE_NO_HIT;
}

// Rays [begin, end) in streams of up to kStreamSize rays per call.
void trace_stream(RTCScene scene, const RayBatch& b, size_t begin, size_t end, Hits& out) {
    constexpr size_t M = EmbreeTracer::kStreamSize;
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    if (b.camera) ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    if (b.any_hit) {
        RTCRay rays[M];
        for (size_t s = begin; s < end; s += M) {
            unsigned m = static_cast<unsigned>(std::min(M, end - s));
            for (unsigned k = 0; k < m; ++k) set_ray(rays[k], b, s + k);
            rtcOccluded1M(scene, &ctx, rays, m, sizeof(RTCRay));
            for (unsigned k = 0; k < m; ++k) {
                out.t[s + k] = rays[k].tfar;
                out.prim[s + k] = rays[k].tfar < 0.0f ? 0u : TIDE_NO_HIT;
            }
        }
        return;
    }
    RTCRayHit rh[M];
    for (size_t s = begin; s < end; s += M) {
        unsigned m = static_cast<unsigned>(std::min(M, end - s));
        for (unsigned k = 0; k < m; ++k) {
            set_ray(rh[k].ray, b, s + k);
            rh[k].hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rh[k].hit.primID = RTC_INVALID_GEOMETRY_ID;
            rh[k].hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect1M(scene, &ctx, rh, m, sizeof(RTCRayHit));
        for (unsigned k = 0; k < m; ++k) {
            bool hit = rh[k].hit.geomID != RTC_INVALID_GEOMETRY_ID;
            out.t[s + k] = rh[k].ray.tfar;
            out.prim[s + k] = hit ? rh[k].hit.primID : TIDE_NO_HIT;
        }
    }
}
}  // namespace

const char* embree_call_name(EmbreeCall c) {
    return c == EmbreeCall::One ? "embree1" : "embree1M";
}

EmbreeTracer::EmbreeTracer(const std::vector<Triangle>& tris, int threads) : threads_(threads) {
    std::string config = "threads=" + std::to_string(threads);
    device_ = rtcNewDevice(config.c_str());
    if (!device_) throw Error("Embree: rtcNewDevice failed");
    rtcSetDeviceErrorFunction(device_, keep_error, &error_);
    auto t0 = std::chrono::steady_clock::now();
    scene_ = rtcNewScene(device_);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
    RTCGeometry geom = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
    rtcSetGeometryBuildQuality(geom, RTC_BUILD_QUALITY_HIGH);
    // Three vertices per triangle, unshared: the records are Tide's leaf-order triangles.
    float* v = static_cast<float*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), 3 * tris.size()));
    unsigned* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(unsigned), tris.size()));
    std::memcpy(v, tris.data(), tris.size() * sizeof(Triangle));
    for (size_t i = 0; i < 3 * tris.size(); ++i) idx[i] = static_cast<unsigned>(i);
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene_, geom);
    rtcReleaseGeometry(geom);
    rtcCommitScene(scene_);
    if (!error_.empty()) throw Error(error_);
    build_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

EmbreeTracer::~EmbreeTracer() {
    if (scene_) rtcReleaseScene(scene_);
    if (device_) rtcReleaseDevice(device_);
}

std::string EmbreeTracer::version() const {
    ssize_t v = rtcGetDeviceProperty(device_, RTC_DEVICE_PROPERTY_VERSION);
    return std::to_string(v / 10000) + "." + std::to_string(v / 100 % 100) + "." +
           std::to_string(v % 100);
}

void EmbreeTracer::trace(const RayBatch& b, EmbreeCall call, Hits& out) const {
    out.t.resize(b.size());
    out.prim.resize(b.size());
    parallel_chunks(b.size(), threads_, chunk_for(b.size(), threads_),
                    [&](size_t begin, size_t end) {
                        if (call == EmbreeCall::Stream) {
                            trace_stream(scene_, b, begin, end, out);
                            return;
                        }
                        for (size_t i = begin; i < end; ++i) trace_one(scene_, b, i, out);
                    });
}

void EmbreeTracer::trace_sample(const RayBatch& b, const std::vector<size_t>& index,
                                Hits& out) const {
    out.t.resize(b.size());
    out.prim.resize(b.size());
    for (size_t i : index) trace_one(scene_, b, i, out);
}
}  // namespace tide::bench
