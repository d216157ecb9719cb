#version 300 es

precision highp float;
precision highp int;

uniform uint naga_vs_first_instance;

struct DrawUniforms {
    mat4x4 model;
    mat4x4 normal_matrix;
    uint shell_count;
    uint _pad0_;
    uint _pad1_;
    uint _pad2_;
};
struct Vertex {
    vec3 position;
    vec3 normal;
    vec4 tangent;
    vec2 uv0_;
    vec2 uv1_;
    float layer;
};
struct VertexInput {
    vec3 position;
    vec3 normal;
    vec4 tangent;
    vec2 uv0_;
    vec2 uv1_;
    uint instance;
};
struct Varyings {
    vec4 clip_position;
    vec3 world_position;
    vec3 world_normal;
    vec4 world_tangent;
    vec2 uv0_;
    vec2 uv1_;
    float layer;
};
struct PointLight {
    vec3 position;
    float range;
    vec3 color;
    float _pad;
};
struct FrameUniforms {
    mat4x4 view_proj;
    vec3 camera_position;
    float time;
    vec3 camera_direction;
    uint orthographic;
    vec3 main_light_direction;
    uint point_light_count;
    vec3 main_light_color;
    float environment_intensity;
    vec3 ambient;
    float environment_mips;
    uint debug_output;
    uint _pad0_;
    uint _pad1_;
    uint _pad2_;
    PointLight point_lights[4];
    vec4 ambient_sh[7];
};
struct Surface {
    vec3 albedo;
    float alpha;
    float metallic;
    float smoothness;
    float occlusion;
    vec3 emission;
    vec3 normal;
    vec3 geometric_normal;
    vec3 tangent;
    vec3 bitangent;
    vec3 view;
    vec3 position;
    vec2 uv;
    vec2 uv0_;
    vec2 uv1_;
    vec2 detail_uv;
    float layer;
    vec4 custom;
};
struct MaterialParams {
    vec4 color;
    vec4 main_tiling;
    float metallic;
    float smoothness;
    float gloss_map_scale;
    float normal_scale;
    float occlusion_strength;
    vec4 emission_color;
    float cutoff;
    float specular_aa;
    float specular_aa_threshold;
    vec4 detail_tiling;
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
    vec4 flake_color;
    float hue_jitter;
    float flake_intensity;
    float flake_f0_;
};
struct Brdf {
    vec3 diffuse_color;
    vec3 specular_color;
    float one_minus_reflectivity;
    float perceptual_roughness;
    float roughness;
    float nv;
};
struct Light {
    vec3 direction;
    vec3 color;
};
layout(std140) uniform DrawUniforms_block_0Vertex { DrawUniforms _group_2_binding_0_vs; };

layout(std140) uniform FrameUniforms_block_1Vertex { FrameUniforms _group_0_binding_0_vs; };

layout(location = 0) in vec3 _p2vs_location0;
layout(location = 1) in vec3 _p2vs_location1;
layout(location = 2) in vec4 _p2vs_location2;
layout(location = 3) in vec2 _p2vs_location3;
layout(location = 4) in vec2 _p2vs_location4;
smooth out vec3 _vs2fs_location0;
smooth out vec3 _vs2fs_location1;
smooth out vec4 _vs2fs_location2;
smooth out vec2 _vs2fs_location3;
smooth out vec2 _vs2fs_location4;
smooth out float _vs2fs_location5;

float shell_layer(uint instance) {
    uint _e2 = _group_2_binding_0_vs.shell_count;
    if ((_e2 == 0u)) {
        return 0.0;
    }
    uint _e12 = _group_2_binding_0_vs.shell_count;
    return (float((instance + 1u)) / float(_e12));
}

void vertex(inout Vertex v) {
    return;
}

Varyings vertex_main(VertexInput input_2) {
    Vertex v_1 = Vertex(vec3(0.0), vec3(0.0), vec4(0.0), vec2(0.0), vec2(0.0), 0.0);
    Varyings out_ = Varyings(vec4(0.0), vec3(0.0), vec3(0.0), vec4(0.0), vec2(0.0), vec2(0.0), 0.0);
    v_1 = Vertex(vec3(0.0), vec3(0.0), vec4(0.0), vec2(0.0), vec2(0.0), 0.0);
    v_1.position = input_2.position;
    v_1.normal = input_2.normal;
    v_1.tangent = input_2.tangent;
    v_1.uv0_ = input_2.uv0_;
    v_1.uv1_ = input_2.uv1_;
    float _e20 = shell_layer(input_2.instance);
    v_1.layer = _e20;
    vertex(v_1);
    mat4x4 _e23 = _group_2_binding_0_vs.model;
    vec3 _e25 = v_1.position;
    vec4 world = (_e23 * vec4(_e25, 1.0));
    vec4 _e32 = _group_2_binding_0_vs.normal_matrix[0];
    vec4 _e37 = _group_2_binding_0_vs.normal_matrix[1];
    vec4 _e42 = _group_2_binding_0_vs.normal_matrix[2];
    mat3x3 nm = mat3x3(_e32.xyz, _e37.xyz, _e42.xyz);
    out_ = Varyings(vec4(0.0), vec3(0.0), vec3(0.0), vec4(0.0), vec2(0.0), vec2(0.0), 0.0);
    mat4x4 _e50 = _group_0_binding_0_vs.view_proj;
    out_.clip_position = (_e50 * world);
    out_.world_position = world.xyz;
    vec3 _e56 = v_1.normal;
    out_.world_normal = normalize((nm * _e56));
    mat4x4 _e62 = _group_2_binding_0_vs.model;
    vec4 _e64 = v_1.tangent;
    float _e73 = v_1.tangent.w;
    out_.world_tangent = vec4(normalize((_e62 * vec4(_e64.xyz, 0.0)).xyz), _e73);
    vec2 _e77 = v_1.uv0_;
    out_.uv0_ = _e77;
    vec2 _e80 = v_1.uv1_;
    out_.uv1_ = _e80;
    float _e83 = v_1.layer;
    out_.layer = _e83;
    Varyings _e84 = out_;
    return _e84;
}

vec3 view_vector(vec3 position) {
    uint _e2 = _group_0_binding_0_vs.orthographic;
    if ((_e2 == 1u)) {
        vec3 _e7 = _group_0_binding_0_vs.camera_direction;
        return -(_e7);
    }
    vec3 _e11 = _group_0_binding_0_vs.camera_position;
    return normalize((_e11 - position));
}

float widened_smoothness(float smoothness, float kernel) {
    float perceptual = (1.0 - smoothness);
    float alpha_1 = (perceptual * perceptual);
    return (1.0 - sqrt(sqrt(clamp(((alpha_1 * alpha_1) + kernel), 0.0, 1.0))));
}

Brdf brdf_terms(Surface s_2) {
    Brdf b = Brdf(vec3(0.0), vec3(0.0), 0.0, 0.0, 0.0, 0.0);
    b = Brdf(vec3(0.0), vec3(0.0), 0.0, 0.0, 0.0, 0.0);
    b.specular_color = mix(vec3(0.04), s_2.albedo, vec3(s_2.metallic));
    b.one_minus_reflectivity = ((1.0 - 0.04) * (1.0 - s_2.metallic));
    float _e24 = b.one_minus_reflectivity;
    b.diffuse_color = (s_2.albedo * _e24);
    b.perceptual_roughness = (1.0 - s_2.smoothness);
    float _e33 = b.perceptual_roughness;
    float _e35 = b.perceptual_roughness;
    b.roughness = max((_e33 * _e35), 0.002);
    b.nv = abs(dot(s_2.normal, s_2.view));
    Brdf _e46 = b;
    return _e46;
}

vec3 safe_normalize(vec3 v_2) {
    return (v_2 * inversesqrt(max(0.001, dot(v_2, v_2))));
}

float pow5_(float x) {
    float x2_ = (x * x);
    return ((x2_ * x2_) * x);
}

float disney_diffuse(float nv, float nl, float lh, float perceptual_roughness) {
    float fd90_ = (0.5 + (((2.0 * lh) * lh) * perceptual_roughness));
    float _e15 = pow5_((1.0 - nl));
    float light_scatter = (1.0 + ((fd90_ - 1.0) * _e15));
    float _e24 = pow5_((1.0 - nv));
    float view_scatter = (1.0 + ((fd90_ - 1.0) * _e24));
    return (light_scatter * view_scatter);
}

float smith_joint_ggx_visibility(float nl_1, float nv_1, float roughness) {
    float lambda_v = (nl_1 * ((nv_1 * (1.0 - roughness)) + roughness));
    float lambda_l = (nv_1 * ((nl_1 * (1.0 - roughness)) + roughness));
    return (0.5 / ((lambda_v + lambda_l) + 1e-5));
}

float ggx_term(float nh, float roughness_1) {
    float a2_ = (roughness_1 * roughness_1);
    float d_3 = ((((nh * a2_) - nh) * nh) + 1.0);
    return (((1.0 / 3.1415927) * a2_) / ((d_3 * d_3) + 1e-7));
}

vec3 fresnel_schlick(vec3 f0_, float cos_theta) {
    float _e8 = pow5_((1.0 - cos_theta));
    return (f0_ + ((vec3(1.0) - f0_) * _e8));
}

vec3 fresnel(Surface s_3, Brdf b_1, float lh_1) {
    vec3 _e3 = fresnel_schlick(b_1.specular_color, lh_1);
    return _e3;
}

vec3 specular(Surface s_4, Brdf b_2, Light l) {
    float specular_term = 0.0;
    vec3 _e5 = safe_normalize((l.direction + s_4.view));
    float nl_2 = clamp(dot(s_4.normal, l.direction), 0.0, 1.0);
    float nh_1 = clamp(dot(s_4.normal, _e5), 0.0, 1.0);
    float lh_2 = clamp(dot(l.direction, _e5), 0.0, 1.0);
    float _e24 = smith_joint_ggx_visibility(nl_2, b_2.nv, b_2.roughness);
    float _e27 = ggx_term(nh_1, b_2.roughness);
    specular_term = max(0.0, (((_e24 * _e27) * 3.1415927) * nl_2));
    if (!(any(notEqual(b_2.specular_color, vec3(0.0))))) {
        specular_term = 0.0;
    }
    float _e43 = specular_term;
    vec3 _e49 = fresnel(s_4, b_2, lh_2);
    return ((_e43 * l.color) * _e49);
}

vec3 surface_tangent(Surface s_5, vec2 dir) {
    vec3 t = ((s_5.tangent * dir.x) + (s_5.bitangent * dir.y));
    vec3 _e18 = safe_normalize((t - (s_5.normal * dot(s_5.normal, t))));
    return _e18;
}

float erf_approx(float x_1) {
    float t_1 = (1.0 / (1.0 + (0.3275911 * abs(x_1))));
    float y = (1.0 - ((((((((((1.0614054 * t_1) - 1.4531521) * t_1) + 1.4214138) * t_1) - 0.28449672) * t_1) + 0.2548296) * t_1) * exp((-(x_1) * x_1))));
    return ((x_1 >= 0.0) ? y : -(y));
}

float gauss_mass(float m, float s_6, float a, float b_3) {
    float k = (1.0 / (sqrt(2.0) * s_6));
    float _e11 = erf_approx(((b_3 - m) * k));
    float _e16 = erf_approx(((a - m) * k));
    return (0.5 * (_e11 - _e16));
}

uvec3 pcg3d(uvec3 seed) {
    uvec3 v_3 = uvec3(0u);
    v_3 = ((seed * 1664525u) + uvec3(1013904223u));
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
    uvec3 _e31 = v_3;
    uvec3 _e32 = v_3;
    v_3 = (_e31 ^ (_e32 >> uvec3(16u)));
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
    uvec3 _e61 = v_3;
    return _e61;
}

uint glint_scramble(ivec2 cell, int level) {
    uvec3 _e11 = pcg3d(uvec3(uint(cell.x), uint(cell.y), (uint(level) + 101u)));
    return (_e11.x >> 30u);
}

vec2 glint_offset(ivec2 s_7, int level_1) {
    vec2 offset = vec2(0.0);
    float scale = 0.0;
    int i = 0;
    offset = vec2(0.0);
    scale = 0.5;
    i = 0;
    bool loop_init = true;
    while(true) {
        if (!loop_init) {
            int _e62 = i;
            i = (_e62 + 1);
        }
        loop_init = false;
        int _e7 = i;
        if ((_e7 < 12)) {
        } else {
            break;
        }
        int _e13 = i;
        int j = ((level_1 + 1) + _e13);
        if ((j > 12)) {
            break;
        }
        int _e19 = i;
        int _e24 = i;
        ivec2 below = ivec2((s_7.x >> uint(_e19)), (s_7.y >> uint(_e24)));
        ivec2 ancestor = ivec2((below.x >> 1u), (below.y >> 1u));
        uint q = (uint((below.x & 1)) | (uint((below.y & 1)) << 1u));
        uint _e46 = glint_scramble(ancestor, j);
        uint d_4 = (q ^ _e46);
        float _e55 = scale;
        vec2 _e57 = offset;
        offset = (_e57 + (vec2(float((d_4 & 1u)), float((d_4 >> 1u))) * _e55));
        float _e60 = scale;
        scale = (_e60 * 0.5);
    }
    vec2 _e65 = offset;
    float _e66 = scale;
    return (_e65 + vec2(_e66));
}

ivec2 glint_facet_cell(ivec2 s_8, ivec2 c, int level_2) {
    ivec2 cell_1 = ivec2(0);
    int i_1 = 0;
    cell_1 = s_8;
    i_1 = 0;
    bool loop_init_1 = true;
    while(true) {
        if (!loop_init_1) {
            int _e43 = i_1;
            i_1 = (_e43 + 1);
        }
        loop_init_1 = false;
        int _e4 = i_1;
        if ((_e4 < 12)) {
        } else {
            break;
        }
        int _e8 = i_1;
        int j_1 = (level_2 - _e8);
        if ((j_1 <= 0)) {
            break;
        }
        int _e12 = i_1;
        uint bit = uint(_e12);
        uint digit = (uint(((c.x >> bit) & 1)) | (uint(((c.y >> bit) & 1)) << 1u));
        ivec2 _e29 = cell_1;
        uint _e30 = glint_scramble(_e29, j_1);
        uint q_1 = (digit ^ _e30);
        ivec2 _e32 = cell_1;
        cell_1 = ((_e32 * 2) + ivec2(int((q_1 & 1u)), int((q_1 >> 1u))));
    }
    ivec2 _e46 = cell_1;
    return _e46;
}

vec3 cell_random(vec2 cell_2, uint stream) {
    ivec2 c_1 = ivec2(int(cell_2.x), int(cell_2.y));
    uvec3 _e13 = pcg3d(uvec3(uint(c_1.x), uint(c_1.y), stream));
    return (vec3((_e13 >> uvec3(8u))) * (1.0 / 16777216.0));
}

float gauss2_(vec2 d, float var) {
    return (exp((-(dot(d, d)) / (2.0 * var))) / ((2.0 * 3.1415927) * var));
}

float glinty_ndf(vec3 h, vec2 uv, vec4 footprint, float spread, float density, float filter_size, float roughness_2) {
    float sum = 0.0;
    int m_1 = 0;
    float evaluated = 0.0;
    int is = 0;
    int ia = 0;
    float a_1 = max(spread, 0.05);
    vec3 hemi = vec3((h.x / a_1), (h.y / a_1), max(h.z, 0.0001));
    vec3 hn = normalize(hemi);
    vec2 xa = (((0.5 * hn.xy) / vec2(sqrt((1.0 + hn.z)))) + vec2(0.5));
    float hemi2_ = dot(hemi, hemi);
    float jac = (1.0 / (((a_1 * a_1) * hemi2_) * hemi2_));
    float res = sqrt(pow(10.0, density));
    vec2 j0_ = (footprint.xy * filter_size);
    vec2 j1_ = (footprint.zw * filter_size);
    float lod = clamp(log2(max(max(length((res * j0_)), length((res * j1_))), 1e-6)), 0.0, float((12 - 1)));
    float var_s_uv = ((max(dot(j0_, j0_), dot(j1_, j1_)) * 0.25) + 1e-12);
    float var_a = max((((jac * roughness_2) * roughness_2) * 0.25), 1e-8);
    float sd = sqrt(var_a);
    float _e78 = gauss_mass(xa.x, sd, 0.0, 1.0);
    float _e82 = gauss_mass(xa.y, sd, 0.0, 1.0);
    float inside = (_e78 * _e82);
    sum = 0.0;
    m_1 = 0;
    bool loop_init_2 = true;
    while(true) {
        if (!loop_init_2) {
            int _e228 = m_1;
            m_1 = (_e228 + 1);
        }
        loop_init_2 = false;
        int _e88 = m_1;
        if ((_e88 < 2)) {
        } else {
            break;
        }
        int _e92 = m_1;
        float level_3 = (floor(lod) + float(_e92));
        float w = (1.0 - abs((lod - level_3)));
        int li = int(level_3);
        float res_s = (res * exp2(-(level_3)));
        float res_a = exp2(level_3);
        vec2 ca = floor(((xa * res_a) - vec2(0.5)));
        vec2 cs = floor(((uv * res_s) - vec2(0.5)));
        evaluated = 0.0;
        is = 0;
        bool loop_init_3 = true;
        while(true) {
            if (!loop_init_3) {
                int _e194 = is;
                is = (_e194 + 1);
            }
            loop_init_3 = false;
            int _e119 = is;
            if ((_e119 < 4)) {
            } else {
                break;
            }
            int _e122 = is;
            int _e128 = is;
            ivec2 cell_s = ivec2((cs + vec2(float((_e122 - ((_e122 / 2) * 2))), float((_e128 / 2)))));
            vec2 _e135 = glint_offset(cell_s, li);
            ia = 0;
            bool loop_init_4 = true;
            while(true) {
                if (!loop_init_4) {
                    int _e191 = ia;
                    ia = (_e191 + 1);
                }
                loop_init_4 = false;
                int _e138 = ia;
                if ((_e138 < 4)) {
                } else {
                    break;
                }
                int _e141 = ia;
                int _e147 = ia;
                vec2 cell_a = (ca + vec2(float((_e141 - ((_e141 / 2) * 2))), float((_e147 / 2))));
                if (((((cell_a.x >= 0.0) && (cell_a.y >= 0.0)) && (cell_a.x < res_a)) && (cell_a.y < res_a))) {
                    ivec2 _e167 = glint_facet_cell(cell_s, ivec2(cell_a), li);
                    vec2 f = vec2(_e167);
                    vec3 _e170 = cell_random(f, 11u);
                    vec2 gs = ((f + _e170.xy) / vec2(res));
                    vec2 ga = ((cell_a + _e135) / vec2(res_a));
                    float _e179 = gauss2_((xa - ga), var_a);
                    float _e185 = gauss2_(((uv - gs) * res_s), ((var_s_uv * res_s) * res_s));
                    float _e189 = evaluated;
                    evaluated = (_e189 + ((_e179 * _e185) / (res_a * res_a)));
                }
            }
        }
        vec2 lo = max((ca / vec2(res_a)), vec2(0.0));
        vec2 hi = max(min(((ca + vec2(2.0)) / vec2(res_a)), vec2(1.0)), lo);
        float _e214 = gauss_mass(xa.x, sd, lo.x, hi.x);
        float _e218 = gauss_mass(xa.y, sd, lo.y, hi.y);
        float window = (_e214 * _e218);
        float _e220 = evaluated;
        float _e226 = sum;
        sum = (_e226 + (w * (_e220 + max((inside - window), 0.0))));
    }
    float _e231 = sum;
    return ((_e231 * jac) / 3.1415927);
}

float point_attenuation(float dist, float range) {
    float x_2 = (dist / max(range, 0.0001));
    float w_1 = clamp((1.0 - (((x_2 * x_2) * x_2) * x_2)), 0.0, 1.0);
    return ((w_1 * w_1) / ((dist * dist) + 1.0));
}

vec3 shade_sh9_(vec3 n_2) {
    vec4 n1_ = vec4(n_2, 1.0);
    vec4 _e6 = _group_0_binding_0_vs.ambient_sh[0];
    vec4 _e11 = _group_0_binding_0_vs.ambient_sh[1];
    vec4 _e16 = _group_0_binding_0_vs.ambient_sh[2];
    vec3 linear = vec3(dot(_e6, n1_), dot(_e11, n1_), dot(_e16, n1_));
    vec4 vb = (n_2.xyzz * n_2.yzzx);
    vec4 _e27 = _group_0_binding_0_vs.ambient_sh[3];
    vec4 _e32 = _group_0_binding_0_vs.ambient_sh[4];
    vec4 _e37 = _group_0_binding_0_vs.ambient_sh[5];
    vec3 quadratic = vec3(dot(_e27, vb), dot(_e32, vb), dot(_e37, vb));
    float vc = ((n_2.x * n_2.x) - (n_2.y * n_2.y));
    vec4 _e55 = _group_0_binding_0_vs.ambient_sh[6];
    return max(((linear + quadratic) + (_e55.xyz * vc)), vec3(0.0));
}

vec2 equirect_uv(vec3 d_2) {
    float u = ((atan(d_2.x, -(d_2.z)) / (2.0 * 3.1415927)) + 0.5);
    float v_4 = (acos(clamp(d_2.y, -(1.0), 1.0)) / 3.1415927);
    return vec2(u, v_4);
}

vec3 fresnel_lerp(vec3 f0_1, vec3 f90_, float cos_theta_1) {
    float _e5 = pow5_((1.0 - cos_theta_1));
    return mix(f0_1, f90_, vec3(_e5));
}

vec3 ambient_fresnel(Surface s_11, Brdf b_6, float grazing) {
    vec3 _e6 = fresnel_lerp(b_6.specular_color, vec3(grazing), b_6.nv);
    return _e6;
}

void main() {
    VertexInput input_ = VertexInput(_p2vs_location0, _p2vs_location1, _p2vs_location2, _p2vs_location3, _p2vs_location4, (uint(gl_InstanceID) + naga_vs_first_instance));
    Varyings _e1 = vertex_main(input_);
    gl_Position = _e1.clip_position;
    _vs2fs_location0 = _e1.world_position;
    _vs2fs_location1 = _e1.world_normal;
    _vs2fs_location2 = _e1.world_tangent;
    _vs2fs_location3 = _e1.uv0_;
    _vs2fs_location4 = _e1.uv1_;
    _vs2fs_location5 = _e1.layer;
    gl_Position.yz = vec2(-gl_Position.y, gl_Position.z * 2.0 - gl_Position.w);
    return;
}

