// Mitsuba's principled and principledthin BSDFs (kernels/shared/brdf_principled.h) compiled as C++,
// against values Mitsuba 3.9.1 computed for the same inputs (scalar_rgb, its eval and pdf of a
// principled loaded by mi.load_dict, the shading frame z up; tests/principled_test.cpp's cases),
// and the loader's reading of Mitsuba's rules. The sampler's agreement with the pdf, reciprocity
// and stability are brdf_test.cpp's (BrdfChiSquare, BrdfConsistency, BrdfStability).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

#include "error.h"
#include "kernels/shared/brdf.h"
#include "scene/device_scene.h"
#include "scene/materials.h"
#include "scene/mitsuba_loader.h"

namespace tide {
namespace {
// Mitsuba's si.wi is Tide's wo (towards the viewer), its wo Tide's wi; eval includes the cosine
// in both.
struct Value {
    Vec3 wo, wi, f;
    float pdf;
};

void expect_values(const SceneMaterial& mat, const std::vector<Value>& values) {
    const char* name = mat.name.c_str();
    BrdfParams m = brdf_params(mat);
    for (const Value& v : values) {
        Vec3 f = brdf_eval(m, v.wo, v.wi);
        float pdf = brdf_pdf(m, v.wo, v.wi);
        const float fs[3] = {f.x, f.y, f.z}, ms[3] = {v.f.x, v.f.y, v.f.z};
        for (int c = 0; c < 3; ++c)
            EXPECT_NEAR(fs[c], ms[c], 1e-6f + 2e-3f * ms[c])
                << name << " channel " << c << " at wo " << v.wo.z << " wi " << v.wi.z;
        EXPECT_NEAR(pdf, v.pdf, 1e-6f + 2e-3f * v.pdf) << name << " pdf at wi.z " << v.wi.z;
    }
}
void expect_mitsuba(const Principled& p, const std::vector<Value>& values, const char* name) {
    expect_values(principled(name, p), values);
}

TEST(PrincipledValues, MetallicAnisotropicTintedMatchesMitsuba) {
    Principled p;
    p.base_color = glm::vec3(0.9f, 0.6f, 0.3f);
    p.roughness = 0.3f;
    p.metallic = 0.8f;
    p.spec_tint = 0.4f;
    p.anisotropic = 0.6f;
    expect_mitsuba(p,
                   {
                       {{0.321111f, -0.8427294f, 0.4320821f},
                        {-0.3128801f, 0.7908289f, 0.5260187f},
                        {5.265428f, 3.616302f, 1.967176f},
                        5.930519f},
                       {{-0.4280375f, 0.2774363f, 0.8601238f},
                        {0.06399163f, 0.02024131f, 0.9977451f},
                        {0.1500558f, 0.1002416f, 0.05042745f},
                        0.1590735f},
                       {{-0.5668167f, -0.8050903f, 0.1747809f},
                        {0.43936f, 0.7610208f, 0.4772947f},
                        {2.291233f, 1.663288f, 1.035343f},
                        2.507171f},
                       {{0.5302043f, -0.7883384f, 0.3120993f},
                        {-0.5492879f, 0.02409493f, 0.8352857f},
                        {0.04953483f, 0.03303628f, 0.01653773f},
                        0.04803772f},
                       {{0.7519778f, 0.3021251f, 0.5858753f},
                        {-0.8123436f, -0.207223f, 0.5451207f},
                        {1.358474f, 0.9187089f, 0.4789433f},
                        1.548179f},
                       {{-0.0385405f, -0.08082126f, 0.9959832f},
                        {0.1364989f, 0.9513142f, 0.2763499f},
                        {0.01634636f, 0.01090019f, 0.005454024f},
                        0.01576873f},
                       {{0.659167f, -0.6828171f, 0.3150551f},
                        {-0.7611924f, 0.5437293f, 0.353475f},
                        {0.1513001f, 0.1082075f, 0.06511492f},
                        0.1674467f},
                       {{-0.5958732f, 0.2504803f, 0.7630168f},
                        {-0.1347321f, 0.2646625f, 0.9548827f},
                        {0.06677528f, 0.04454336f, 0.02231145f},
                        0.06444302f},
                   },
                   "metal");
}

TEST(PrincipledValues, SheenAndFlatnessMatchMitsuba) {
    Principled p;
    p.base_color = glm::vec3(0.7f, 0.2f, 0.3f);
    p.roughness = 0.7f;
    p.sheen = 1.0f;
    p.sheen_tint = 0.5f;
    p.flatness = 0.4f;
    p.eta = principled_eta(0.3f);  // specular 0.3
    expect_mitsuba(p,
                   {
                       {{-0.365994f, 0.8250278f, 0.4305548f},
                        {0.3252745f, -0.8067985f, 0.4932267f},
                        {0.1994716f, 0.09488796f, 0.1158047f},
                        0.3902117f},
                       {{0.08162083f, 0.8944275f, 0.4397016f},
                        {0.1408343f, -0.4345624f, 0.8895624f},
                        {0.2066951f, 0.06674121f, 0.09473199f},
                        0.2991905f},
                       {{-0.649793f, -0.02608249f, 0.7596636f},
                        {0.4380716f, -0.0111296f, 0.8988712f},
                        {0.1904106f, 0.06133156f, 0.08714738f},
                        0.3320858f},
                       {{0.06715091f, -0.09890738f, 0.9928283f},
                        {0.4946853f, -0.157225f, 0.854732f},
                        {0.170333f, 0.05189305f, 0.07558102f},
                        0.2320401f},
                       {{0.4875956f, -0.2057765f, 0.8484731f},
                        {-0.2117254f, 0.2279582f, 0.9503723f},
                        {0.1939964f, 0.06119078f, 0.08775192f},
                        0.3170531f},
                       {{-0.3248018f, -0.7404064f, 0.5884744f},
                        {0.1115894f, 0.6251879f, 0.7724558f},
                        {0.1837337f, 0.06303637f, 0.08717585f},
                        0.3350338f},
                       {{0.6101166f, 0.4862172f, 0.6255802f},
                        {-0.6548947f, -0.4478417f, 0.6087288f},
                        {0.162438f, 0.0612562f, 0.08149256f},
                        0.3373355f},
                       {{0.3093159f, 0.8429277f, 0.4402233f},
                        {0.1623842f, -0.5227629f, 0.8368693f},
                        {0.1969712f, 0.06313887f, 0.08990535f},
                        0.2671528f},
                   },
                   "sheen");
}

TEST(PrincipledValues, ClearcoatMatchesMitsuba) {
    Principled p;
    p.base_color = glm::vec3(0.1f, 0.3f, 0.8f);
    p.roughness = 0.5f;
    p.clearcoat = 1.0f;
    p.clearcoat_gloss = 0.7f;
    p.rate_clearcoat = 2.0f;
    expect_mitsuba(p,
                   {
                       {{-0.1159178f, -0.4931661f, 0.8621776f},
                        {0.318681f, 0.3799364f, 0.868384f},
                        {0.0864723f, 0.1417566f, 0.2799675f},
                        0.6167083f},
                       {{0.3060966f, -0.7898276f, 0.5314858f},
                        {-0.05195183f, -0.2187566f, 0.9743955f},
                        {0.03531194f, 0.09781632f, 0.2540773f},
                        0.1574233f},
                       {{-0.7532675f, 0.5384663f, 0.37768f},
                        {0.5656519f, -0.6932586f, 0.4465763f},
                        {0.08967778f, 0.1168191f, 0.1846724f},
                        0.3758622f},
                       {{-0.3500593f, 0.2473935f, 0.9034683f},
                        {-0.001196512f, 0.0006559825f, 0.9999991f},
                        {0.05985267f, 0.1235148f, 0.2826702f},
                        0.3615092f},
                       {{0.7082388f, -0.3066878f, 0.6358777f},
                        {-0.9006459f, 0.1350119f, 0.4130481f},
                        {0.05861597f, 0.08449528f, 0.1491935f},
                        0.3511605f},
                       {{0.1150664f, -0.2320974f, 0.9658626f},
                        {-0.1912921f, 0.1298287f, 0.972909f},
                        {0.161913f, 0.2238503f, 0.3786936f},
                        1.035247f},
                       {{0.06430027f, -0.07970523f, 0.9947425f},
                        {-0.1491119f, 0.1087326f, 0.9828239f},
                        {0.2293302f, 0.2918987f, 0.44832f},
                        1.377079f},
                       {{-0.3522092f, 0.01821656f, 0.935744f},
                        {0.5745205f, 0.452986f, 0.681711f},
                        {0.03457981f, 0.07801034f, 0.1865867f},
                        0.207245f},
                   },
                   "coat");
}

// Reflection and refraction from both sides (the last two pairs near the refracted direction).
TEST(PrincipledValues, TransmissionMatchesMitsuba) {
    Principled p;
    p.base_color = glm::vec3(0.9f, 0.8f, 0.6f);
    p.roughness = 0.25f;
    p.spec_trans = 0.7f;
    p.eta = 1.45f;
    p.metallic = 0.1f;
    p.clearcoat = 0.4f;
    p.rate_diffuse = 0.5f;
    expect_mitsuba(p,
                   {
                       {{-0.1675857f, 0.9193664f, 0.3559219f},
                        {0.03060013f, -0.9088352f, 0.4160315f},
                        {0.1863112f, 0.1763446f, 0.1564115f},
                        0.3665842f},
                       {{-0.1465931f, 0.2257072f, 0.9631026f},
                        {0.7550032f, -0.6267672f, 0.1926994f},
                        {0.01419129f, 0.01264853f, 0.009563011f},
                        0.01385004f},
                       {{-0.5967482f, 0.1743484f, 0.7832587f},
                        {0.7340229f, 0.1190222f, 0.6686136f},
                        {0.07403062f, 0.06677646f, 0.05226816f},
                        0.1037733f},
                       {{-0.7206073f, 0.5305904f, 0.4463171f},
                        {-0.06069581f, -0.7691734f, 0.6361512f},
                        {0.04958496f, 0.04415206f, 0.03328625f},
                        0.02823039f},
                       {{-0.2342374f, -0.6001463f, -0.764825f},
                        {0.1436775f, 0.5656982f, 0.811999f},
                        {0.02295198f, 0.02163934f, 0.01874022f},
                        0.01827433f},
                       {{0.04679535f, 0.2012286f, 0.9784259f},
                        {0.2829866f, 0.08991875f, -0.9548996f},
                        {0.001130786f, 0.001066115f, 0.000923283f},
                        0.002029408f},
                       {{-0.2405688f, -0.1769809f, -0.9543608f},
                        {0.2880585f, 0.3140767f, -0.9046425f},
                        {0.07379024f, 0.07379024f, 0.07379024f},
                        0.1171527f},
                       {{-0.2329384f, -0.4977912f, 0.8354302f},
                        {0.85628f, -0.3330767f, -0.3947713f},
                        {0.0f, 0.0f, 0.0f},
                        0.0f},
                       {{0.5f, 0.0f, 0.8660254f},
                        {-0.3508014f, 0.01994753f, -0.9362374f},
                        {47.95382f, 45.2113f, 39.15413f},
                        86.06585f},
                       {{0.3830222f, 0.3213938f, -0.8660254f},
                        {-0.5265408f, -0.3686878f, 0.7660444f},
                        {2.734097f, 2.577732f, 2.232381f},
                        2.177281f},
                   },
                   "glass");
}
// principledthin from both sides: reflection, transmission straight through (near -wo), diffuse
// transmission.
TEST(PrincipledValues, ThinMatchesMitsuba) {
    Principled p;
    p.base_color = glm::vec3(0.8f, 0.5f, 0.3f);
    p.roughness = 0.35f;
    p.spec_trans = 0.6f;
    p.spec_tint = 0.4f;
    p.anisotropic = 0.5f;
    p.eta = 1.3f;
    p.sheen = 0.7f;
    p.sheen_tint = 0.5f;
    p.flatness = 0.3f;
    p.diff_trans = 0.8f;
    p.rate_transmit = 2.0f;
    SceneMaterial mat = principled_thin("thin", p);
    ASSERT_EQ(mat.type, TIDE_BRDF_PRINCIPLED_THIN);
    expect_values(mat, {
                           {{-0.21492f, 0.9124331f, 0.3482459f},
                            {-0.03469814f, -0.842331f, 0.5378425f},
                            {0.07197828f, 0.05608411f, 0.04548801f},
                            0.218669f},
                           {{0.612139f, -0.7362337f, 0.2885237f},
                            {-0.5853967f, 0.6899243f, -0.4258112f},
                            {1.245849f, 0.7786553f, 0.4671932f},
                            1.350285f},
                           {{0.5747716f, 0.2493873f, 0.7793867f},
                            {0.1404792f, 0.03772492f, 0.9893647f},
                            {0.05626619f, 0.03537941f, 0.0214549f},
                            0.07948266f},
                           {{-0.2533858f, 0.7937146f, 0.5530034f},
                            {0.4279767f, -0.7471488f, 0.5085319f},
                            {0.08875686f, 0.07177188f, 0.06044856f},
                            0.5006799f},
                           {{0.9780238f, -0.08477694f, 0.190479f},
                            {-0.9972329f, 0.02714888f, -0.06920616f},
                            {0.01483935f, 0.009274596f, 0.005564758f},
                            0.02460605f},
                           {{0.6194055f, -0.3242889f, 0.714964f},
                            {-0.2599313f, -0.1878251f, 0.947184f},
                            {0.05417077f, 0.03397058f, 0.02050379f},
                            0.06664057f},
                           {{-0.248716f, -0.1025705f, -0.9631301f},
                            {0.2436298f, 0.02595798f, -0.9695209f},
                            {0.1000241f, 0.07147935f, 0.0524495f},
                            0.9556541f},
                           {{0.2223572f, -0.2166843f, -0.9505815f},
                            {-0.3286932f, 0.2110607f, 0.920551f},
                            {4.972574f, 3.107859f, 1.864716f},
                            4.864604f},
                           {{-0.07736592f, 0.960515f, -0.2672553f},
                            {0.007089491f, -0.2980922f, -0.9545108f},
                            {0.05701208f, 0.03579652f, 0.02165281f},
                            0.06165363f},
                           {{-0.02420091f, 0.2330649f, -0.97216f},
                            {0.1783318f, -0.1189995f, -0.9767481f},
                            {0.0781033f, 0.05354175f, 0.03716739f},
                            0.5319917f},
                           {{-0.7553854f, -0.3825279f, -0.5320389f},
                            {0.7504599f, 0.4629955f, 0.4716409f},
                            {0.40939f, 0.2558687f, 0.1535213f},
                            0.4148926f},
                           {{0.5086598f, 0.4582213f, -0.7289022f},
                            {0.5298116f, 0.6499815f, -0.5448153f},
                            {0.03319055f, 0.02075115f, 0.01245822f},
                            0.03273135f},
                       });
}
// With spec_trans 1, metallic 0, a white base and no clearcoat, principled is exactly the GGX
// rough dielectric of its index and roughness (the same lobes, Fresnel split and masking), so
// that model's energy and reciprocity tests cover it; eval and pdf on random pairs over the
// whole sphere, within 1e-4 relative (float rounding: 5e-5 seen at grazing angles).
TEST(PrincipledValues, FullTransmissionIsTheRoughDielectric) {
    Principled p;
    p.base_color = glm::vec3(1.0f);
    p.roughness = 0.4f;
    p.anisotropic = 0.3f;
    p.spec_trans = 1.0f;
    p.eta = 1.45f;
    SceneMaterial pm = principled("p", p);
    BrdfParams a = brdf_params(pm);
    BrdfParams b = brdf_params(rough_dielectric("r", p.eta, pm.alpha_x, pm.alpha_y));
    std::mt19937 rng(4);
    std::normal_distribution<float> g;
    int nonzero = 0;
    for (int i = 0; i < 20000; ++i) {
        Vec3 wo = v_normalize(vec3(g(rng), g(rng), g(rng)));
        Vec3 wi = v_normalize(vec3(g(rng), g(rng), g(rng)));
        Vec3 fa = brdf_eval(a, wo, wi), fb = brdf_eval(b, wo, wi);
        float pa = brdf_pdf(a, wo, wi), pb = brdf_pdf(b, wo, wi);
        EXPECT_NEAR(fa.x, fb.x, 1e-4f * fb.x + 1e-9f) << wo.z << " " << wi.z;
        EXPECT_NEAR(fa.z, fb.z, 1e-4f * fb.z + 1e-9f) << wo.z << " " << wi.z;
        EXPECT_NEAR(pa, pb, 1e-4f * pb + 1e-9f) << wo.z << " " << wi.z;
        nonzero += fb.x > 0.0f;
    }
    EXPECT_GT(nonzero, 5000);
}
}  // namespace
}  // namespace tide
