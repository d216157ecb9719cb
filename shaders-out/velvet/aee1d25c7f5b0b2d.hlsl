struct DrawUniforms {
    row_major float4x4 model;
    row_major float4x4 normal_matrix;
    uint shell_count;
    uint _pad0_;
    uint _pad1_;
    uint _pad2_;
};

struct Vertex {
    float3 position;
    int _pad1_0;
    float3 normal;
    int _pad2_0;
    float4 tangent;
    float2 uv0_;
    float2 uv1_;
    float layer;
    int _end_pad_0;
    int _end_pad_1;
    int _end_pad_2;
};

struct VertexInput {
    float3 position : LOC0;
    float3 normal : LOC1;
    float4 tangent : LOC2;
    float2 uv0_ : LOC3;
    float2 uv1_ : LOC4;
    uint instance : SV_InstanceID;
};

struct Varyings {
    float4 clip_position : SV_Position;
    float3 world_position : LOC0;
    float3 world_normal : LOC1;
    float4 world_tangent : LOC2;
    float2 uv0_ : LOC3;
    float2 uv1_ : LOC4;
    float layer : LOC5;
};

struct PointLight {
    float3 position;
    float range;
    float3 color;
    float _pad;
};

struct FrameUniforms {
    row_major float4x4 view_proj;
    float3 camera_position;
    float time;
    float3 camera_direction;
    uint orthographic;
    float3 main_light_direction;
    uint point_light_count;
    float3 main_light_color;
    float environment_intensity;
    float3 ambient;
    float environment_mips;
    uint debug_output;
    uint _pad0_;
    uint _pad1_;
    uint _pad2_;
    PointLight point_lights[4];
    float4 ambient_sh[7];
};

struct Surface {
    float3 albedo;
    float alpha;
    float metallic;
    float smoothness;
    float occlusion;
    int _pad5_0;
    float3 emission;
    int _pad6_0;
    float3 normal;
    int _pad7_0;
    float3 geometric_normal;
    int _pad8_0;
    float3 tangent;
    int _pad9_0;
    float3 bitangent;
    int _pad10_0;
    float3 view;
    int _pad11_0;
    float3 position;
    int _pad12_0;
    float2 uv;
    float2 uv0_;
    float2 uv1_;
    float2 detail_uv;
    float layer;
    int _pad17_0;
    int _pad17_1;
    int _pad17_2;
    float4 custom;
};

struct MaterialParams {
    float4 color;
    float4 main_tiling;
    float metallic;
    float smoothness;
    float gloss_map_scale;
    float normal_scale;
    float occlusion_strength;
    int _pad7_0;
    int _pad7_1;
    int _pad7_2;
    float4 emission_color;
    float cutoff;
    float specular_aa;
    float specular_aa_threshold;
    int _pad11_0;
    float4 detail_tiling;
    float detail_normal_scale;
    uint detail_uv;
    int _pad14_0;
    int _pad14_1;
    float4 sheen_color;
    float sheen_roughness;
    float crush_scale;
    float crush_amount;
    int _end_pad_0;
};

struct Brdf {
    float3 diffuse_color;
    int _pad1_0;
    float3 specular_color;
    float one_minus_reflectivity;
    float perceptual_roughness;
    float roughness;
    float nv;
    int _end_pad_0;
};

struct Light {
    float3 direction;
    int _pad1_0;
    float3 color;
    int _end_pad_0;
};

cbuffer draw : register(b0, space2) { DrawUniforms draw; }
cbuffer frame : register(b0) { FrameUniforms frame; }
cbuffer material : register(b0, space1) { MaterialParams material; }
Texture2D<float4> albedo_map : register(t1, space1);
SamplerState nagaSamplerHeap[2048]: register(s0, space0);
SamplerComparisonState nagaComparisonSamplerHeap[2048]: register(s0, space1);
StructuredBuffer<uint> nagaGroup1SamplerIndexArray : register(t64, space1);
static const SamplerState albedo_map_sampler = nagaSamplerHeap[nagaGroup1SamplerIndexArray[1]];
Texture2D<float4> occlusion_map : register(t7, space1);
static const SamplerState occlusion_map_sampler = nagaSamplerHeap[nagaGroup1SamplerIndexArray[4]];
Texture2D<float4> environment : register(t1);
StructuredBuffer<uint> nagaGroup0SamplerIndexArray : register(t64, space0);
static const SamplerState environment_sampler = nagaSamplerHeap[nagaGroup0SamplerIndexArray[1]];

struct VertexOutput_vs_main {
    float3 world_position : LOC0;
    float3 world_normal : LOC1;
    float4 world_tangent : LOC2;
    float2 uv0_ : LOC3;
    float2 uv1_ : LOC4;
    float layer : LOC5;
    float4 clip_position : SV_Position;
};

struct FragmentInput_fs_main {
    float3 world_position_1 : LOC0;
    float3 world_normal_1 : LOC1;
    float4 world_tangent_1 : LOC2;
    float2 uv0_1 : LOC3;
    float2 uv1_1 : LOC4;
    float layer_1 : LOC5;
    float4 clip_position_1 : SV_Position;
};

float shell_layer(uint instance)
{
    uint _e2 = draw.shell_count;
    if ((_e2 == 0u)) {
        return 0.0;
    }
    uint _e12 = draw.shell_count;
    return (float((instance + 1u)) / float(_e12));
}

void vertex(inout Vertex v)
{
    return;
}

Vertex ZeroValueVertex() {
    return (Vertex)0;
}

Varyings ZeroValueVaryings() {
    return (Varyings)0;
}

Varyings vertex_main(VertexInput input_2)
{
    Vertex v_1 = (Vertex)0;
    Varyings out_ = (Varyings)0;

    v_1 = ZeroValueVertex();
    v_1.position = input_2.position;
    v_1.normal = input_2.normal;
    v_1.tangent = input_2.tangent;
    v_1.uv0_ = input_2.uv0_;
    v_1.uv1_ = input_2.uv1_;
    const float _e20 = shell_layer(input_2.instance);
    v_1.layer = _e20;
    vertex(v_1);
    float4x4 _e23 = draw.model;
    float3 _e25 = v_1.position;
    float4 world = mul(float4(_e25, 1.0), _e23);
    float4 _e32 = draw.normal_matrix[0];
    float4 _e37 = draw.normal_matrix[1];
    float4 _e42 = draw.normal_matrix[2];
    float3x3 nm = float3x3(_e32.xyz, _e37.xyz, _e42.xyz);
    out_ = ZeroValueVaryings();
    float4x4 _e50 = frame.view_proj;
    out_.clip_position = mul(world, _e50);
    out_.world_position = world.xyz;
    float3 _e56 = v_1.normal;
    out_.world_normal = normalize(mul(_e56, nm));
    float4x4 _e62 = draw.model;
    float4 _e64 = v_1.tangent;
    float _e73 = v_1.tangent.w;
    out_.world_tangent = float4(normalize(mul(float4(_e64.xyz, 0.0), _e62).xyz), _e73);
    float2 _e77 = v_1.uv0_;
    out_.uv0_ = _e77;
    float2 _e80 = v_1.uv1_;
    out_.uv1_ = _e80;
    float _e83 = v_1.layer;
    out_.layer = _e83;
    Varyings _e84 = out_;
    const Varyings varyings = _e84;
    return varyings;
}

float3 view_vector(float3 position)
{
    uint _e2 = frame.orthographic;
    if ((_e2 == 1u)) {
        float3 _e7 = frame.camera_direction;
        return -(_e7);
    }
    float3 _e11 = frame.camera_position;
    return normalize((_e11 - position));
}

Surface ZeroValueSurface() {
    return (Surface)0;
}

Surface standard_surface(Varyings input_3)
{
    Surface s = (Surface)0;
    float3 n = (float3)0;

    s = ZeroValueSurface();
    s.geometric_normal = normalize(input_3.world_normal);
    s.tangent = normalize(input_3.world_tangent.xyz);
    float3 _e13 = s.geometric_normal;
    float3 _e15 = s.tangent;
    s.bitangent = (cross(_e13, _e15) * input_3.world_tangent.w);
    s.position = input_3.world_position;
    const float3 _e27 = view_vector(input_3.world_position);
    s.view = _e27;
    s.uv0_ = input_3.uv0_;
    s.uv1_ = input_3.uv1_;
    s.layer = input_3.layer;
    s.custom = (0.0).xxxx;
    float4 _e45 = material.main_tiling;
    float4 _e50 = material.main_tiling;
    s.uv = ((input_3.uv0_ * _e45.xy) + _e50.zw);
    uint _e59 = material.detail_uv;
    float2 detail_src = ((_e59 == 1u) ? input_3.uv1_ : input_3.uv0_);
    float4 _e66 = material.detail_tiling;
    float4 _e71 = material.detail_tiling;
    s.detail_uv = ((detail_src * _e66.xy) + _e71.zw);
    float2 _e77 = s.uv;
    float4 base = albedo_map.Sample(albedo_map_sampler, _e77);
    float4 _e82 = material.color;
    s.albedo = (_e82.xyz * base.xyz);
    float _e90 = material.color.w;
    s.alpha = (_e90 * base.w);
    float _e96 = material.metallic;
    s.metallic = _e96;
    float _e100 = material.smoothness;
    s.smoothness = _e100;
    n = float3(0.0, 0.0, 1.0);
    float3 _e108 = s.tangent;
    float _e110 = n.x;
    float3 _e113 = s.bitangent;
    float _e115 = n.y;
    float3 _e119 = s.geometric_normal;
    float _e121 = n.z;
    s.normal = normalize((((_e108 * _e110) + (_e113 * _e115)) + (_e119 * _e121)));
    float2 _e130 = s.uv;
    float4 _e131 = occlusion_map.Sample(occlusion_map_sampler, _e130);
    float _e135 = material.occlusion_strength;
    s.occlusion = lerp(1.0, _e131.y, _e135);
    s.emission = (0.0).xxx;
    Surface _e140 = s;
    const Surface surface_1 = _e140;
    return surface_1;
}

float specular_aa_kernel(float3 n_1)
{
    float3 du = ddx(n_1);
    float3 dv = ddy(n_1);
    float _e7 = material.specular_aa;
    float _e15 = material.specular_aa_threshold;
    return min(((2.0 * _e7) * (dot(du, du) + dot(dv, dv))), _e15);
}

uint2 pcg2d(uint2 seed)
{
    uint2 v_2 = (uint2)0;

    v_2 = ((seed * 1664525u) + (1013904223u).xx);
    uint _e9 = v_2.y;
    uint _e12 = v_2.x;
    v_2.x = (_e12 + (_e9 * 1664525u));
    uint _e16 = v_2.x;
    uint _e19 = v_2.y;
    v_2.y = (_e19 + (_e16 * 1664525u));
    uint2 _e21 = v_2;
    uint2 _e22 = v_2;
    v_2 = (_e21 ^ (_e22 >> (16u).xx));
    uint _e29 = v_2.y;
    uint _e32 = v_2.x;
    v_2.x = (_e32 + (_e29 * 1664525u));
    uint _e36 = v_2.x;
    uint _e39 = v_2.y;
    v_2.y = (_e39 + (_e36 * 1664525u));
    uint2 _e41 = v_2;
    uint2 _e42 = v_2;
    v_2 = (_e41 ^ (_e42 >> (16u).xx));
    uint2 _e47 = v_2;
    return _e47;
}

float noise_tile_cell(int x, int y)
{
    const uint2 _e9 = pcg2d(uint2(asuint((x & int(127))), asuint((y & int(127)))));
    return (float((_e9.x >> 8u)) * (1.0 / 16777215.0));
}

int naga_f2i32(float value) {
    return int(clamp(value, -2147483600.0, 2147483500.0));
}

float noise_tile(float2 uv)
{
    float2 p = ((uv * 128.0) - (0.5).xx);
    float2 cell = floor(p);
    float2 f = (p - cell);
    int x_2 = naga_f2i32(cell.x);
    int y_1 = naga_f2i32(cell.y);
    const float _e12 = noise_tile_cell(x_2, y_1);
    const float _e15 = noise_tile_cell(asint(asuint(x_2) + asuint(int(1))), y_1);
    float bottom = lerp(_e12, _e15, f.x);
    const float _e20 = noise_tile_cell(x_2, asint(asuint(y_1) + asuint(int(1))));
    const float _e25 = noise_tile_cell(asint(asuint(x_2) + asuint(int(1))), asint(asuint(y_1) + asuint(int(1))));
    float top = lerp(_e20, _e25, f.x);
    return lerp(bottom, top, f.y);
}

void surface(inout Surface s_1)
{
    s_1.custom = float4(0.0, 0.0, 1.0, 0.0);
    float2 _e9 = s_1.uv;
    float _e12 = material.crush_scale;
    float2 at = (_e9 * (_e12 / 128.0));
    const float _e16 = noise_tile(at);
    const float _e22 = noise_tile((at + float2(0.37, 0.61)));
    float turn = (6.2832 * _e22);
    float _e28 = material.crush_amount;
    s_1.custom = float4((_e28 * smoothstep(0.35, 0.65, _e16)), 0.0, cos(turn), sin(turn));
    return;
}

float widened_smoothness(float smoothness, float kernel)
{
    float perceptual = (1.0 - smoothness);
    float alpha_2 = (perceptual * perceptual);
    return (1.0 - sqrt(sqrt(saturate(((alpha_2 * alpha_2) + kernel)))));
}

Brdf ZeroValueBrdf() {
    return (Brdf)0;
}

Brdf brdf_terms(Surface s_2)
{
    Brdf b = (Brdf)0;

    b = ZeroValueBrdf();
    b.specular_color = lerp((0.04).xxx, s_2.albedo, (s_2.metallic).xxx);
    b.one_minus_reflectivity = ((1.0 - 0.04) * (1.0 - s_2.metallic));
    float _e24 = b.one_minus_reflectivity;
    b.diffuse_color = (s_2.albedo * _e24);
    b.perceptual_roughness = (1.0 - s_2.smoothness);
    float _e33 = b.perceptual_roughness;
    float _e35 = b.perceptual_roughness;
    b.roughness = max((_e33 * _e35), 0.002);
    b.nv = abs(dot(s_2.normal, s_2.view));
    Brdf _e46 = b;
    const Brdf brdf = _e46;
    return brdf;
}

float3 safe_normalize(float3 v_3)
{
    return (v_3 * rsqrt(max(0.001, dot(v_3, v_3))));
}

float pow5_(float x_1)
{
    float x2_ = (x_1 * x_1);
    return ((x2_ * x2_) * x_1);
}

float disney_diffuse(float nv, float nl, float lh, float perceptual_roughness)
{
    float fd90_ = (0.5 + (((2.0 * lh) * lh) * perceptual_roughness));
    const float _e15 = pow5_((1.0 - nl));
    float light_scatter = (1.0 + ((fd90_ - 1.0) * _e15));
    const float _e24 = pow5_((1.0 - nv));
    float view_scatter = (1.0 + ((fd90_ - 1.0) * _e24));
    return (light_scatter * view_scatter);
}

float smith_joint_ggx_visibility(float nl_1, float nv_1, float roughness)
{
    float lambda_v = (nl_1 * ((nv_1 * (1.0 - roughness)) + roughness));
    float lambda_l = (nv_1 * ((nl_1 * (1.0 - roughness)) + roughness));
    return (0.5 / ((lambda_v + lambda_l) + 1e-5));
}

float ggx_term(float nh, float roughness_1)
{
    float a2_ = (roughness_1 * roughness_1);
    float d_1 = ((((nh * a2_) - nh) * nh) + 1.0);
    return (((1.0 / 3.1415927) * a2_) / ((d_1 * d_1) + 1e-7));
}

float3 fresnel_schlick(float3 f0_, float cos_theta)
{
    const float _e8 = pow5_((1.0 - cos_theta));
    return (f0_ + (((1.0).xxx - f0_) * _e8));
}

float3 fresnel(Surface s_3, Brdf b_1, float lh_1)
{
    const float3 _e3 = fresnel_schlick(b_1.specular_color, lh_1);
    return _e3;
}

float3 specular(Surface s_4, Brdf b_2, Light l)
{
    float specular_term = (float)0;

    const float3 _e5 = safe_normalize((l.direction + s_4.view));
    float nl_4 = saturate(dot(s_4.normal, l.direction));
    float nh_3 = saturate(dot(s_4.normal, _e5));
    float lh_2 = saturate(dot(l.direction, _e5));
    const float _e24 = smith_joint_ggx_visibility(nl_4, b_2.nv, b_2.roughness);
    const float _e27 = ggx_term(nh_3, b_2.roughness);
    specular_term = max(0.0, (((_e24 * _e27) * 3.1415927) * nl_4));
    if (!(any((b_2.specular_color != (0.0).xxx)))) {
        specular_term = 0.0;
    }
    float _e43 = specular_term;
    const float3 _e49 = fresnel(s_4, b_2, lh_2);
    return ((_e43 * l.color) * _e49);
}

float3 surface_tangent(Surface s_5, float2 dir)
{
    float3 t = ((s_5.tangent * dir.x) + (s_5.bitangent * dir.y));
    const float3 _e18 = safe_normalize((t - (s_5.normal * dot(s_5.normal, t))));
    return _e18;
}

float charlie_d(float nh_1, float alpha)
{
    float sin2h = max((1.0 - (nh_1 * nh_1)), 0.0078125);
    return (((2.0 + (1.0 / alpha)) * pow(sin2h, (0.5 / alpha))) / (2.0 * 3.1415927));
}

float neubelt_visibility(float nl_2, float nv_2)
{
    return (1.0 / ((4.0 * ((nl_2 + nv_2) - (nl_2 * nv_2))) + 1e-5));
}

float charlie_sheen(float nl_3, float nh_2, float nv_3, float roughness_2)
{
    float alpha_3 = max((roughness_2 * roughness_2), 0.01);
    const float _e6 = charlie_d(nh_2, alpha_3);
    const float _e9 = neubelt_visibility(nl_3, nv_3);
    return (_e6 * _e9);
}

float3 lighting(Surface s_6, Brdf b_3, Light l_1)
{
    const float3 _e11 = surface_tangent(s_6, s_6.custom.zw);
    const float3 _e14 = safe_normalize((s_6.normal + ((1.5 * s_6.custom.x) * _e11)));
    float nl_5 = saturate(dot(s_6.normal, l_1.direction));
    float pl = saturate(dot(_e14, l_1.direction));
    const float3 _e30 = safe_normalize((l_1.direction + s_6.view));
    float ph = saturate(dot(_e14, _e30));
    float pv = abs(dot(_e14, s_6.view));
    float4 _e39 = material.sheen_color;
    float _e43 = material.sheen_roughness;
    const float _e44 = charlie_sheen(pl, ph, pv, _e43);
    return ((((_e39.xyz * _e44) * 3.1415927) * nl_5) * l_1.color);
}

float3 direct(Surface s_7, Brdf b_4, Light l_2)
{
    const float3 _e5 = safe_normalize((l_2.direction + s_7.view));
    float nl_6 = saturate(dot(s_7.normal, l_2.direction));
    float lh_3 = saturate(dot(l_2.direction, _e5));
    const float _e20 = disney_diffuse(b_4.nv, nl_6, lh_3, b_4.perceptual_roughness);
    float diffuse_term = (_e20 * nl_6);
    const float3 _e31 = specular(s_7, b_4, l_2);
    const float3 _e36 = lighting(s_7, b_4, l_2);
    return ((((b_4.diffuse_color * l_2.color) * diffuse_term) + _e31) + _e36);
}

float point_attenuation(float dist, float range)
{
    float x_3 = (dist / max(range, 0.0001));
    float w = saturate((1.0 - (((x_3 * x_3) * x_3) * x_3)));
    return ((w * w) / ((dist * dist) + 1.0));
}

float3 shade_sh9_(float3 n_2)
{
    float4 n1_ = float4(n_2, 1.0);
    float4 _e6 = frame.ambient_sh[0];
    float4 _e11 = frame.ambient_sh[1];
    float4 _e16 = frame.ambient_sh[2];
    float3 linear_ = float3(dot(_e6, n1_), dot(_e11, n1_), dot(_e16, n1_));
    float4 vb = (n_2.xyzz * n_2.yzzx);
    float4 _e27 = frame.ambient_sh[3];
    float4 _e32 = frame.ambient_sh[4];
    float4 _e37 = frame.ambient_sh[5];
    float3 quadratic = float3(dot(_e27, vb), dot(_e32, vb), dot(_e37, vb));
    float vc = ((n_2.x * n_2.x) - (n_2.y * n_2.y));
    float4 _e55 = frame.ambient_sh[6];
    return max(((linear_ + quadratic) + (_e55.xyz * vc)), (0.0).xxx);
}

float2 equirect_uv(float3 d)
{
    float u = ((atan2(d.x, -(d.z)) / (2.0 * 3.1415927)) + 0.5);
    float v_4 = (acos(clamp(d.y, -(1.0), 1.0)) / 3.1415927);
    return float2(u, v_4);
}

float3 environment_radiance(float3 dir_1, float perceptual_roughness_1)
{
    float r = (perceptual_roughness_1 * (1.7 - (0.7 * perceptual_roughness_1)));
    float _e11 = frame.environment_mips;
    float mip = min((r * 6.0), max((_e11 - 1.0), 0.0));
    const float2 _e20 = equirect_uv(dir_1);
    float4 _e21 = environment.SampleLevel(environment_sampler, _e20, mip);
    float _e25 = frame.environment_intensity;
    return (_e21.xyz * _e25);
}

float3 fresnel_lerp(float3 f0_1, float3 f90_, float cos_theta_1)
{
    const float _e5 = pow5_((1.0 - cos_theta_1));
    return lerp(f0_1, f90_, (_e5).xxx);
}

float3 ambient_fresnel(Surface s_8, Brdf b_5, float grazing)
{
    const float3 _e6 = fresnel_lerp(b_5.specular_color, (grazing).xxx, b_5.nv);
    return _e6;
}

float3 indirect(Surface s_9, Brdf b_6)
{
    float3 _e2 = frame.ambient;
    const float3 _e5 = shade_sh9_(s_9.normal);
    float3 gi_diffuse = ((_e2 + _e5) * s_9.occlusion);
    float3 r_1 = reflect(-(s_9.view), s_9.normal);
    const float3 _e18 = environment_radiance(r_1, b_6.perceptual_roughness);
    float3 gi_specular = (_e18 * s_9.occlusion);
    float surface_reduction = (1.0 / ((b_6.roughness * b_6.roughness) + 1.0));
    float grazing_1 = saturate((s_9.smoothness + (1.0 - b_6.one_minus_reflectivity)));
    const float3 _e45 = ambient_fresnel(s_9, b_6, grazing_1);
    return ((b_6.diffuse_color * gi_diffuse) + ((surface_reduction * gi_specular) * _e45));
}

Light ConstructLight(float3 arg0, float3 arg1) {
    Light ret = (Light)0;
    ret.direction = arg0;
    ret.color = arg1;
    return ret;
}

float4 shade(Surface s_10)
{
    float3 color = (float3)0;
    int i = (int)0;
    float alpha_1 = (float)0;

    const Brdf _e1 = brdf_terms(s_10);
    float3 _e6 = frame.main_light_direction;
    float3 _e9 = frame.main_light_color;
    const float3 _e11 = direct(s_10, _e1, ConstructLight(_e6, _e9));
    color = _e11;
    i = int(0);
    uint2 loop_bound = uint2(4294967295u, 4294967295u);
    bool loop_init = true;
    while(true) {
        if (all(loop_bound == uint2(0u, 0u))) { break; }
        loop_bound -= uint2(loop_bound.y == 0u, 1u);
        if (!loop_init) {
            int _e56 = i;
            i = asint(asuint(_e56) + asuint(int(1)));
        }
        loop_init = false;
        int _e14 = i;
        if ((_e14 < int(4))) {
        } else {
            break;
        }
        int _e17 = i;
        uint _e21 = frame.point_light_count;
        if ((uint(_e17) < _e21)) {
            int _e25 = i;
            float3 _e28 = frame.point_lights[_e25].position;
            float3 to_light = (_e28 - s_10.position);
            float dist_1 = length(to_light);
            int _e35 = i;
            float _e38 = frame.point_lights[_e35].range;
            const float _e39 = point_attenuation(dist_1, _e38);
            int _e47 = i;
            float3 _e50 = frame.point_lights[_e47].color;
            const float3 _e53 = direct(s_10, _e1, ConstructLight((to_light / (max(dist_1, 0.0001)).xxx), (_e50 * _e39)));
            float3 _e54 = color;
            color = (_e54 + _e53);
        }
    }
    const float3 _e60 = indirect(s_10, _e1);
    float3 _e61 = color;
    color = (_e61 + _e60);
    float3 _e65 = color;
    color = (_e65 + s_10.emission);
    alpha_1 = 1.0;
    float3 _e69 = color;
    float _e70 = alpha_1;
    return float4(_e69, _e70);
}

float4 fragment_main(Varyings input_4)
{
    Surface s_11 = (Surface)0;
    float kernel_1 = (float)0;

    const Surface _e2 = standard_surface(input_4);
    s_11 = _e2;
    kernel_1 = 0.0;
    float _e7 = material.specular_aa;
    if ((_e7 > 0.0)) {
        float3 _e11 = s_11.normal;
        const float _e12 = specular_aa_kernel(_e11);
        kernel_1 = _e12;
    }
    surface(s_11);
    float _e13 = kernel_1;
    if ((_e13 > 0.0)) {
        float _e18 = s_11.smoothness;
        float _e19 = kernel_1;
        const float _e20 = widened_smoothness(_e18, _e19);
        s_11.smoothness = _e20;
    }
    Surface _e21 = s_11;
    const float4 _e22 = shade(_e21);
    uint _e25 = frame.debug_output;
    if ((_e25 == 1u)) {
        return float4((_e22.w).xxx, 1.0);
    }
    uint _e34 = frame.debug_output;
    if ((_e34 == 2u)) {
        float3 _e38 = s_11.albedo;
        return float4(_e38, 1.0);
    }
    uint _e43 = frame.debug_output;
    if ((_e43 == 3u)) {
        float3 _e47 = s_11.normal;
        return float4(((_e47 * 0.5) + (0.5).xxx), 1.0);
    }
    return _e22;
}

VertexOutput_vs_main vs_main(VertexInput input)
{
    const Varyings _e1 = vertex_main(input);
    const Varyings varyings_1 = _e1;
    const VertexOutput_vs_main varyings_1_ = { varyings_1.world_position, varyings_1.world_normal, varyings_1.world_tangent, varyings_1.uv0_, varyings_1.uv1_, varyings_1.layer, varyings_1.clip_position };
    return varyings_1_;
}

float4 fs_main(FragmentInput_fs_main fragmentinput_fs_main) : SV_Target0
{
    Varyings input_1 = { fragmentinput_fs_main.clip_position_1, fragmentinput_fs_main.world_position_1, fragmentinput_fs_main.world_normal_1, fragmentinput_fs_main.world_tangent_1, fragmentinput_fs_main.uv0_1, fragmentinput_fs_main.uv1_1, fragmentinput_fs_main.layer_1 };
    const float4 _e1 = fragment_main(input_1);
    return _e1;
}
