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
    float flake_density;
    float flake_coverage;
    float flake_size;
    float glint_density;
    float flake_spread;
    float flake_roughness;
    float filter_size;
    float flake_filter;
    int _pad22_0;
    int _pad22_1;
    float4 flake_color;
    float hue_jitter;
    float flake_intensity;
    float flake_f0_;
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

void surface(inout Surface s_1)
{
    float mask = (float)0;

    mask = 1.0;
    float _e7 = mask;
    s_1.custom = float4(0.0, 0.0, 0.0, _e7);
    return;
}

float widened_smoothness(float smoothness, float kernel)
{
    float perceptual = (1.0 - smoothness);
    float alpha_1 = (perceptual * perceptual);
    return (1.0 - sqrt(sqrt(saturate(((alpha_1 * alpha_1) + kernel)))));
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

float3 safe_normalize(float3 v_2)
{
    return (v_2 * rsqrt(max(0.001, dot(v_2, v_2))));
}

float pow5_(float x)
{
    float x2_ = (x * x);
    return ((x2_ * x2_) * x);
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
    float d_3 = ((((nh * a2_) - nh) * nh) + 1.0);
    return (((1.0 / 3.1415927) * a2_) / ((d_3 * d_3) + 1e-7));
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
    float nl_2 = saturate(dot(s_4.normal, l.direction));
    float nh_1 = saturate(dot(s_4.normal, _e5));
    float lh_2 = saturate(dot(l.direction, _e5));
    const float _e24 = smith_joint_ggx_visibility(nl_2, b_2.nv, b_2.roughness);
    const float _e27 = ggx_term(nh_1, b_2.roughness);
    specular_term = max(0.0, (((_e24 * _e27) * 3.1415927) * nl_2));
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

float erf_approx(float x_1)
{
    float t_1 = (1.0 / (1.0 + (0.3275911 * abs(x_1))));
    float y = (1.0 - ((((((((((1.0614054 * t_1) - 1.4531521) * t_1) + 1.4214138) * t_1) - 0.28449672) * t_1) + 0.2548296) * t_1) * exp((-(x_1) * x_1))));
    return ((x_1 >= 0.0) ? y : -(y));
}

float gauss_mass(float m, float s_6, float a, float b_3)
{
    float k = (1.0 / (sqrt(2.0) * s_6));
    const float _e11 = erf_approx(((b_3 - m) * k));
    const float _e16 = erf_approx(((a - m) * k));
    return (0.5 * (_e11 - _e16));
}

uint3 pcg3d(uint3 seed)
{
    uint3 v_3 = (uint3)0;

    v_3 = ((seed * 1664525u) + (1013904223u).xxx);
    uint _e9 = v_3.y;
    uint _e11 = v_3.z;
    uint _e13 = v_3.x;
    v_3.x = (_e13 + (_e9 * _e11));
    uint _e17 = v_3.z;
    uint _e19 = v_3.x;
    uint _e21 = v_3.y;
    v_3.y = (_e21 + (_e17 * _e19));
    uint _e25 = v_3.x;
    uint _e27 = v_3.y;
    uint _e29 = v_3.z;
    v_3.z = (_e29 + (_e25 * _e27));
    uint3 _e31 = v_3;
    uint3 _e32 = v_3;
    v_3 = (_e31 ^ (_e32 >> (16u).xxx));
    uint _e39 = v_3.y;
    uint _e41 = v_3.z;
    uint _e43 = v_3.x;
    v_3.x = (_e43 + (_e39 * _e41));
    uint _e47 = v_3.z;
    uint _e49 = v_3.x;
    uint _e51 = v_3.y;
    v_3.y = (_e51 + (_e47 * _e49));
    uint _e55 = v_3.x;
    uint _e57 = v_3.y;
    uint _e59 = v_3.z;
    v_3.z = (_e59 + (_e55 * _e57));
    uint3 _e61 = v_3;
    return _e61;
}

uint glint_scramble(int2 cell, int level)
{
    const uint3 _e11 = pcg3d(uint3(asuint(cell.x), asuint(cell.y), (asuint(level) + 101u)));
    return (_e11.x >> 30u);
}

float2 glint_offset(int2 s_7, int level_1)
{
    float2 offset = (float2)0;
    float scale = (float)0;
    int i = (int)0;

    offset = (0.0).xx;
    scale = 0.5;
    i = int(0);
    uint2 loop_bound = uint2(4294967295u, 4294967295u);
    bool loop_init = true;
    while(true) {
        if (all(loop_bound == uint2(0u, 0u))) { break; }
        loop_bound -= uint2(loop_bound.y == 0u, 1u);
        if (!loop_init) {
            int _e62 = i;
            i = asint(asuint(_e62) + asuint(int(1)));
        }
        loop_init = false;
        int _e7 = i;
        if ((_e7 < int(12))) {
        } else {
            break;
        }
        int _e13 = i;
        int j = asint(asuint(asint(asuint(level_1) + asuint(int(1)))) + asuint(_e13));
        if ((j > int(12))) {
            break;
        }
        int _e19 = i;
        int _e24 = i;
        int2 below = int2((s_7.x >> uint(_e19)), (s_7.y >> uint(_e24)));
        int2 ancestor = int2((below.x >> 1u), (below.y >> 1u));
        uint q = (uint((below.x & int(1))) | (uint((below.y & int(1))) << 1u));
        const uint _e46 = glint_scramble(ancestor, j);
        uint d_4 = (q ^ _e46);
        float _e55 = scale;
        float2 _e57 = offset;
        offset = (_e57 + (float2(float((d_4 & 1u)), float((d_4 >> 1u))) * _e55));
        float _e60 = scale;
        scale = (_e60 * 0.5);
    }
    float2 _e65 = offset;
    float _e66 = scale;
    return (_e65 + (_e66).xx);
}

int2 glint_facet_cell(int2 s_8, int2 c, int level_2)
{
    int2 cell_1 = (int2)0;
    int i_1 = (int)0;

    cell_1 = s_8;
    i_1 = int(0);
    uint2 loop_bound_1 = uint2(4294967295u, 4294967295u);
    bool loop_init_1 = true;
    while(true) {
        if (all(loop_bound_1 == uint2(0u, 0u))) { break; }
        loop_bound_1 -= uint2(loop_bound_1.y == 0u, 1u);
        if (!loop_init_1) {
            int _e43 = i_1;
            i_1 = asint(asuint(_e43) + asuint(int(1)));
        }
        loop_init_1 = false;
        int _e4 = i_1;
        if ((_e4 < int(12))) {
        } else {
            break;
        }
        int _e8 = i_1;
        int j_1 = asint(asuint(level_2) - asuint(_e8));
        if ((j_1 <= int(0))) {
            break;
        }
        int _e12 = i_1;
        uint bit = uint(_e12);
        uint digit = (uint(((c.x >> bit) & int(1))) | (uint(((c.y >> bit) & int(1))) << 1u));
        int2 _e29 = cell_1;
        const uint _e30 = glint_scramble(_e29, j_1);
        uint q_1 = (digit ^ _e30);
        int2 _e32 = cell_1;
        cell_1 = asint(asuint(asint(asuint(_e32) * asuint(int(2)))) + asuint(int2(int((q_1 & 1u)), int((q_1 >> 1u)))));
    }
    int2 _e46 = cell_1;
    return _e46;
}

int naga_f2i32(float value) {
    return int(clamp(value, -2147483600.0, 2147483500.0));
}

float3 cell_random(float2 cell_2, uint stream)
{
    int2 c_1 = int2(naga_f2i32(cell_2.x), naga_f2i32(cell_2.y));
    const uint3 _e13 = pcg3d(uint3(asuint(c_1.x), asuint(c_1.y), stream));
    return (float3((_e13 >> (8u).xxx)) * (1.0 / 16777216.0));
}

float gauss2_(float2 d, float var)
{
    return (exp((-(dot(d, d)) / (2.0 * var))) / ((2.0 * 3.1415927) * var));
}

int naga_div(int lhs, int rhs) {
    return lhs / (((lhs == int(-2147483647 - 1) & rhs == -1) | (rhs == 0)) ? 1 : rhs);
}

int2 naga_f2i32(float2 value) {
    return int2(clamp(value, -2147483600.0, 2147483500.0));
}

float glinty_ndf(float3 h, float2 uv, float4 footprint, float spread, float density, float filter_size, float roughness_2)
{
    float sum = (float)0;
    int m_1 = (int)0;
    float evaluated = (float)0;
    int is = (int)0;
    int ia = (int)0;

    float a_1 = max(spread, 0.05);
    float3 hemi = float3((h.x / a_1), (h.y / a_1), max(h.z, 0.0001));
    float3 hn = normalize(hemi);
    float2 xa = (((0.5 * hn.xy) / (sqrt((1.0 + hn.z))).xx) + (0.5).xx);
    float hemi2_ = dot(hemi, hemi);
    float jac = (1.0 / (((a_1 * a_1) * hemi2_) * hemi2_));
    float res = sqrt(pow(10.0, density));
    float2 j0_ = (footprint.xy * filter_size);
    float2 j1_ = (footprint.zw * filter_size);
    float lod = clamp(log2(max(max(length((res * j0_)), length((res * j1_))), 1e-6)), 0.0, float(asint(asuint(int(12)) - asuint(int(1)))));
    float var_s_uv = ((max(dot(j0_, j0_), dot(j1_, j1_)) * 0.25) + 1e-12);
    float var_a = max((((jac * roughness_2) * roughness_2) * 0.25), 1e-8);
    float sd = sqrt(var_a);
    const float _e78 = gauss_mass(xa.x, sd, 0.0, 1.0);
    const float _e82 = gauss_mass(xa.y, sd, 0.0, 1.0);
    float inside = (_e78 * _e82);
    sum = 0.0;
    m_1 = int(0);
    uint2 loop_bound_2 = uint2(4294967295u, 4294967295u);
    bool loop_init_2 = true;
    while(true) {
        if (all(loop_bound_2 == uint2(0u, 0u))) { break; }
        loop_bound_2 -= uint2(loop_bound_2.y == 0u, 1u);
        if (!loop_init_2) {
            int _e228 = m_1;
            m_1 = asint(asuint(_e228) + asuint(int(1)));
        }
        loop_init_2 = false;
        int _e88 = m_1;
        if ((_e88 < int(2))) {
        } else {
            break;
        }
        int _e92 = m_1;
        float level_3 = (floor(lod) + float(_e92));
        float w = (1.0 - abs((lod - level_3)));
        int li = naga_f2i32(level_3);
        float res_s = (res * exp2(-(level_3)));
        float res_a = exp2(level_3);
        float2 ca = floor(((xa * res_a) - (0.5).xx));
        float2 cs = floor(((uv * res_s) - (0.5).xx));
        evaluated = 0.0;
        is = int(0);
        uint2 loop_bound_3 = uint2(4294967295u, 4294967295u);
        bool loop_init_3 = true;
        while(true) {
            if (all(loop_bound_3 == uint2(0u, 0u))) { break; }
            loop_bound_3 -= uint2(loop_bound_3.y == 0u, 1u);
            if (!loop_init_3) {
                int _e194 = is;
                is = asint(asuint(_e194) + asuint(int(1)));
            }
            loop_init_3 = false;
            int _e119 = is;
            if ((_e119 < int(4))) {
            } else {
                break;
            }
            int _e122 = is;
            int _e128 = is;
            int2 cell_s = naga_f2i32((cs + float2(float(asint(asuint(_e122) - asuint(asint(asuint(naga_div(_e122, int(2))) * asuint(int(2)))))), float(naga_div(_e128, int(2))))));
            const float2 _e135 = glint_offset(cell_s, li);
            ia = int(0);
            uint2 loop_bound_4 = uint2(4294967295u, 4294967295u);
            bool loop_init_4 = true;
            while(true) {
                if (all(loop_bound_4 == uint2(0u, 0u))) { break; }
                loop_bound_4 -= uint2(loop_bound_4.y == 0u, 1u);
                if (!loop_init_4) {
                    int _e191 = ia;
                    ia = asint(asuint(_e191) + asuint(int(1)));
                }
                loop_init_4 = false;
                int _e138 = ia;
                if ((_e138 < int(4))) {
                } else {
                    break;
                }
                int _e141 = ia;
                int _e147 = ia;
                float2 cell_a = (ca + float2(float(asint(asuint(_e141) - asuint(asint(asuint(naga_div(_e141, int(2))) * asuint(int(2)))))), float(naga_div(_e147, int(2)))));
                if (((((cell_a.x >= 0.0) && (cell_a.y >= 0.0)) && (cell_a.x < res_a)) && (cell_a.y < res_a))) {
                    const int2 _e167 = glint_facet_cell(cell_s, naga_f2i32(cell_a), li);
                    float2 f = float2(_e167);
                    const float3 _e170 = cell_random(f, 11u);
                    float2 gs = ((f + _e170.xy) / (res).xx);
                    float2 ga = ((cell_a + _e135) / (res_a).xx);
                    const float _e179 = gauss2_((xa - ga), var_a);
                    const float _e185 = gauss2_(((uv - gs) * res_s), ((var_s_uv * res_s) * res_s));
                    float _e189 = evaluated;
                    evaluated = (_e189 + ((_e179 * _e185) / (res_a * res_a)));
                }
            }
        }
        float2 lo = max((ca / (res_a).xx), (0.0).xx);
        float2 hi = max(min(((ca + (2.0).xx) / (res_a).xx), (1.0).xx), lo);
        const float _e214 = gauss_mass(xa.x, sd, lo.x, hi.x);
        const float _e218 = gauss_mass(xa.y, sd, lo.y, hi.y);
        float window = (_e214 * _e218);
        float _e220 = evaluated;
        float _e226 = sum;
        sum = (_e226 + (w * (_e220 + max((inside - window), 0.0))));
    }
    float _e231 = sum;
    return ((_e231 * jac) / 3.1415927);
}

float3 lighting(Surface s_9, Brdf b_4, Light l_1)
{
    float d_1 = (float)0;
    float3 color = (float3)0;

    float nl_3 = saturate(dot(s_9.normal, l_1.direction));
    const float3 _e11 = safe_normalize((l_1.direction + s_9.view));
    float lh_3 = saturate(dot(l_1.direction, _e11));
    const float3 _e20 = surface_tangent(s_9, float2(1.0, 0.0));
    float3 bt = cross(s_9.normal, _e20);
    float _e26 = material.flake_f0_;
    float _e30 = material.flake_f0_;
    const float _e34 = pow5_((1.0 - lh_3));
    float f_1 = (_e26 + ((1.0 - _e30) * _e34));
    float _e41 = material.flake_roughness;
    const float _e42 = smith_joint_ggx_visibility(nl_3, b_4.nv, _e41);
    float2 duv_dx = ddx(s_9.uv);
    float2 duv_dy = ddy(s_9.uv);
    d_1 = 0.0;
    float4 _e54 = material.flake_color;
    color = _e54.xyz;
    float3 ht = float3(dot(_e11, _e20), dot(_e11, bt), dot(_e11, s_9.normal));
    float _e67 = material.flake_spread;
    float _e70 = material.glint_density;
    float _e73 = material.filter_size;
    float _e76 = material.flake_roughness;
    const float _e77 = glinty_ndf(ht, s_9.uv, float4(duv_dx, duv_dy), _e67, _e70, _e73, _e76);
    d_1 = _e77;
    float _e83 = material.flake_intensity;
    float3 _e85 = color;
    float _e87 = d_1;
    return ((((((((s_9.custom.w * _e83) * _e85) * _e87) * _e42) * f_1) * 3.1415927) * nl_3) * l_1.color);
}

float3 direct(Surface s_10, Brdf b_5, Light l_2)
{
    const float3 _e5 = safe_normalize((l_2.direction + s_10.view));
    float nl_4 = saturate(dot(s_10.normal, l_2.direction));
    float lh_4 = saturate(dot(l_2.direction, _e5));
    const float _e20 = disney_diffuse(b_5.nv, nl_4, lh_4, b_5.perceptual_roughness);
    float diffuse_term = (_e20 * nl_4);
    const float3 _e31 = specular(s_10, b_5, l_2);
    const float3 _e36 = lighting(s_10, b_5, l_2);
    return ((((b_5.diffuse_color * l_2.color) * diffuse_term) + _e31) + _e36);
}

float point_attenuation(float dist, float range)
{
    float x_2 = (dist / max(range, 0.0001));
    float w_1 = saturate((1.0 - (((x_2 * x_2) * x_2) * x_2)));
    return ((w_1 * w_1) / ((dist * dist) + 1.0));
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

float2 equirect_uv(float3 d_2)
{
    float u = ((atan2(d_2.x, -(d_2.z)) / (2.0 * 3.1415927)) + 0.5);
    float v_4 = (acos(clamp(d_2.y, -(1.0), 1.0)) / 3.1415927);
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

float3 ambient_fresnel(Surface s_11, Brdf b_6, float grazing)
{
    const float3 _e6 = fresnel_lerp(b_6.specular_color, (grazing).xxx, b_6.nv);
    return _e6;
}

float3 indirect(Surface s_12, Brdf b_7)
{
    float3 _e2 = frame.ambient;
    const float3 _e5 = shade_sh9_(s_12.normal);
    float3 gi_diffuse = ((_e2 + _e5) * s_12.occlusion);
    float3 r_1 = reflect(-(s_12.view), s_12.normal);
    const float3 _e18 = environment_radiance(r_1, b_7.perceptual_roughness);
    float3 gi_specular = (_e18 * s_12.occlusion);
    float surface_reduction = (1.0 / ((b_7.roughness * b_7.roughness) + 1.0));
    float grazing_1 = saturate((s_12.smoothness + (1.0 - b_7.one_minus_reflectivity)));
    const float3 _e45 = ambient_fresnel(s_12, b_7, grazing_1);
    return ((b_7.diffuse_color * gi_diffuse) + ((surface_reduction * gi_specular) * _e45));
}

Light ConstructLight(float3 arg0, float3 arg1) {
    Light ret = (Light)0;
    ret.direction = arg0;
    ret.color = arg1;
    return ret;
}

float4 shade(Surface s_13)
{
    float3 color_1 = (float3)0;
    int i_2 = (int)0;
    float alpha = (float)0;

    const Brdf _e1 = brdf_terms(s_13);
    float3 _e6 = frame.main_light_direction;
    float3 _e9 = frame.main_light_color;
    const float3 _e11 = direct(s_13, _e1, ConstructLight(_e6, _e9));
    color_1 = _e11;
    i_2 = int(0);
    uint2 loop_bound_5 = uint2(4294967295u, 4294967295u);
    bool loop_init_5 = true;
    while(true) {
        if (all(loop_bound_5 == uint2(0u, 0u))) { break; }
        loop_bound_5 -= uint2(loop_bound_5.y == 0u, 1u);
        if (!loop_init_5) {
            int _e56 = i_2;
            i_2 = asint(asuint(_e56) + asuint(int(1)));
        }
        loop_init_5 = false;
        int _e14 = i_2;
        if ((_e14 < int(4))) {
        } else {
            break;
        }
        int _e17 = i_2;
        uint _e21 = frame.point_light_count;
        if ((uint(_e17) < _e21)) {
            int _e25 = i_2;
            float3 _e28 = frame.point_lights[_e25].position;
            float3 to_light = (_e28 - s_13.position);
            float dist_1 = length(to_light);
            int _e35 = i_2;
            float _e38 = frame.point_lights[_e35].range;
            const float _e39 = point_attenuation(dist_1, _e38);
            int _e47 = i_2;
            float3 _e50 = frame.point_lights[_e47].color;
            const float3 _e53 = direct(s_13, _e1, ConstructLight((to_light / (max(dist_1, 0.0001)).xxx), (_e50 * _e39)));
            float3 _e54 = color_1;
            color_1 = (_e54 + _e53);
        }
    }
    const float3 _e60 = indirect(s_13, _e1);
    float3 _e61 = color_1;
    color_1 = (_e61 + _e60);
    float3 _e65 = color_1;
    color_1 = (_e65 + s_13.emission);
    alpha = 1.0;
    float3 _e69 = color_1;
    float _e70 = alpha;
    return float4(_e69, _e70);
}

float4 fragment_main(Varyings input_4)
{
    Surface s_14 = (Surface)0;
    float kernel_1 = (float)0;

    const Surface _e2 = standard_surface(input_4);
    s_14 = _e2;
    kernel_1 = 0.0;
    float _e7 = material.specular_aa;
    if ((_e7 > 0.0)) {
        float3 _e11 = s_14.normal;
        const float _e12 = specular_aa_kernel(_e11);
        kernel_1 = _e12;
    }
    surface(s_14);
    float _e13 = kernel_1;
    if ((_e13 > 0.0)) {
        float _e18 = s_14.smoothness;
        float _e19 = kernel_1;
        const float _e20 = widened_smoothness(_e18, _e19);
        s_14.smoothness = _e20;
    }
    Surface _e21 = s_14;
    const float4 _e22 = shade(_e21);
    uint _e25 = frame.debug_output;
    if ((_e25 == 1u)) {
        return float4((_e22.w).xxx, 1.0);
    }
    uint _e34 = frame.debug_output;
    if ((_e34 == 2u)) {
        float3 _e38 = s_14.albedo;
        return float4(_e38, 1.0);
    }
    uint _e43 = frame.debug_output;
    if ((_e43 == 3u)) {
        float3 _e47 = s_14.normal;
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
