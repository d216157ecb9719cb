#version 450 core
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
layout(std140, binding = 0) uniform FrameUniforms_block_0Fragment { FrameUniforms _group_0_binding_0_fs; };

layout(std140, binding = 1) uniform MaterialParams_block_1Fragment { MaterialParams _group_1_binding_0_fs; };

layout(binding = 1) uniform sampler2D _group_1_binding_1_fs;

layout(binding = 4) uniform sampler2D _group_1_binding_7_fs;

layout(binding = 0) uniform sampler2D _group_0_binding_1_fs;

layout(location = 0) smooth in vec3 _vs2fs_location0;
layout(location = 1) smooth in vec3 _vs2fs_location1;
layout(location = 2) smooth in vec4 _vs2fs_location2;
layout(location = 3) smooth in vec2 _vs2fs_location3;
layout(location = 4) smooth in vec2 _vs2fs_location4;
layout(location = 5) smooth in float _vs2fs_location5;
layout(location = 0) out vec4 _fs2p_location0;

void vertex(inout Vertex v) {
    return;
}

vec3 view_vector(vec3 position) {
    uint _e2 = _group_0_binding_0_fs.orthographic;
    if ((_e2 == 1u)) {
        vec3 _e7 = _group_0_binding_0_fs.camera_direction;
        return -(_e7);
    }
    vec3 _e11 = _group_0_binding_0_fs.camera_position;
    return normalize((_e11 - position));
}

Surface standard_surface(Varyings input_3) {
    Surface s = Surface(vec3(0.0), 0.0, 0.0, 0.0, 0.0, vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec2(0.0), vec2(0.0), vec2(0.0), vec2(0.0), 0.0, vec4(0.0));
    vec3 n = vec3(0.0);
    s = Surface(vec3(0.0), 0.0, 0.0, 0.0, 0.0, vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec2(0.0), vec2(0.0), vec2(0.0), vec2(0.0), 0.0, vec4(0.0));
    s.geometric_normal = normalize(input_3.world_normal);
    s.tangent = normalize(input_3.world_tangent.xyz);
    vec3 _e13 = s.geometric_normal;
    vec3 _e15 = s.tangent;
    s.bitangent = (cross(_e13, _e15) * input_3.world_tangent.w);
    s.position = input_3.world_position;
    vec3 _e27 = view_vector(input_3.world_position);
    s.view = _e27;
    s.uv0_ = input_3.uv0_;
    s.uv1_ = input_3.uv1_;
    s.layer = input_3.layer;
    s.custom = vec4(0.0);
    vec4 _e45 = _group_1_binding_0_fs.main_tiling;
    vec4 _e50 = _group_1_binding_0_fs.main_tiling;
    s.uv = ((input_3.uv0_ * _e45.xy) + _e50.zw);
    uint _e59 = _group_1_binding_0_fs.detail_uv;
    vec2 detail_src = ((_e59 == 1u) ? input_3.uv1_ : input_3.uv0_);
    vec4 _e66 = _group_1_binding_0_fs.detail_tiling;
    vec4 _e71 = _group_1_binding_0_fs.detail_tiling;
    s.detail_uv = ((detail_src * _e66.xy) + _e71.zw);
    vec2 _e77 = s.uv;
    vec4 base = texture(_group_1_binding_1_fs, vec2(_e77));
    vec4 _e82 = _group_1_binding_0_fs.color;
    s.albedo = (_e82.xyz * base.xyz);
    float _e90 = _group_1_binding_0_fs.color.w;
    s.alpha = (_e90 * base.w);
    float _e96 = _group_1_binding_0_fs.metallic;
    s.metallic = _e96;
    float _e100 = _group_1_binding_0_fs.smoothness;
    s.smoothness = _e100;
    n = vec3(0.0, 0.0, 1.0);
    vec3 _e108 = s.tangent;
    float _e110 = n.x;
    vec3 _e113 = s.bitangent;
    float _e115 = n.y;
    vec3 _e119 = s.geometric_normal;
    float _e121 = n.z;
    s.normal = normalize((((_e108 * _e110) + (_e113 * _e115)) + (_e119 * _e121)));
    vec2 _e130 = s.uv;
    vec4 _e131 = texture(_group_1_binding_7_fs, vec2(_e130));
    float _e135 = _group_1_binding_0_fs.occlusion_strength;
    s.occlusion = mix(1.0, _e131.y, _e135);
    s.emission = vec3(0.0);
    Surface _e140 = s;
    return _e140;
}

float specular_aa_kernel(vec3 n_1) {
    vec3 du = dFdx(n_1);
    vec3 dv = dFdy(n_1);
    float _e7 = _group_1_binding_0_fs.specular_aa;
    float _e15 = _group_1_binding_0_fs.specular_aa_threshold;
    return min(((2.0 * _e7) * (dot(du, du) + dot(dv, dv))), _e15);
}

void surface(inout Surface s_1) {
    float mask = 0.0;
    mask = 1.0;
    float _e7 = mask;
    s_1.custom = vec4(0.0, 0.0, 0.0, _e7);
    return;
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

vec3 lighting(Surface s_9, Brdf b_4, Light l_1) {
    float d_1 = 0.0;
    vec3 color = vec3(0.0);
    float nl_3 = clamp(dot(s_9.normal, l_1.direction), 0.0, 1.0);
    vec3 _e11 = safe_normalize((l_1.direction + s_9.view));
    float lh_3 = clamp(dot(l_1.direction, _e11), 0.0, 1.0);
    vec3 _e20 = surface_tangent(s_9, vec2(1.0, 0.0));
    vec3 bt = cross(s_9.normal, _e20);
    float _e26 = _group_1_binding_0_fs.flake_f0_;
    float _e30 = _group_1_binding_0_fs.flake_f0_;
    float _e34 = pow5_((1.0 - lh_3));
    float f_1 = (_e26 + ((1.0 - _e30) * _e34));
    float _e41 = _group_1_binding_0_fs.flake_roughness;
    float _e42 = smith_joint_ggx_visibility(nl_3, b_4.nv, _e41);
    vec2 duv_dx = dFdx(s_9.uv);
    vec2 duv_dy = dFdy(s_9.uv);
    d_1 = 0.0;
    vec4 _e54 = _group_1_binding_0_fs.flake_color;
    color = _e54.xyz;
    vec3 ht = vec3(dot(_e11, _e20), dot(_e11, bt), dot(_e11, s_9.normal));
    float _e67 = _group_1_binding_0_fs.flake_spread;
    float _e70 = _group_1_binding_0_fs.glint_density;
    float _e73 = _group_1_binding_0_fs.filter_size;
    float _e76 = _group_1_binding_0_fs.flake_roughness;
    float _e77 = glinty_ndf(ht, s_9.uv, vec4(duv_dx, duv_dy), _e67, _e70, _e73, _e76);
    d_1 = _e77;
    float _e83 = _group_1_binding_0_fs.flake_intensity;
    vec3 _e85 = color;
    float _e87 = d_1;
    return ((((((((s_9.custom.w * _e83) * _e85) * _e87) * _e42) * f_1) * 3.1415927) * nl_3) * l_1.color);
}

vec3 direct(Surface s_10, Brdf b_5, Light l_2) {
    vec3 _e5 = safe_normalize((l_2.direction + s_10.view));
    float nl_4 = clamp(dot(s_10.normal, l_2.direction), 0.0, 1.0);
    float lh_4 = clamp(dot(l_2.direction, _e5), 0.0, 1.0);
    float _e20 = disney_diffuse(b_5.nv, nl_4, lh_4, b_5.perceptual_roughness);
    float diffuse_term = (_e20 * nl_4);
    vec3 _e31 = specular(s_10, b_5, l_2);
    vec3 _e36 = lighting(s_10, b_5, l_2);
    return ((((b_5.diffuse_color * l_2.color) * diffuse_term) + _e31) + _e36);
}

float point_attenuation(float dist, float range) {
    float x_2 = (dist / max(range, 0.0001));
    float w_1 = clamp((1.0 - (((x_2 * x_2) * x_2) * x_2)), 0.0, 1.0);
    return ((w_1 * w_1) / ((dist * dist) + 1.0));
}

vec3 shade_sh9_(vec3 n_2) {
    vec4 n1_ = vec4(n_2, 1.0);
    vec4 _e6 = _group_0_binding_0_fs.ambient_sh[0];
    vec4 _e11 = _group_0_binding_0_fs.ambient_sh[1];
    vec4 _e16 = _group_0_binding_0_fs.ambient_sh[2];
    vec3 linear = vec3(dot(_e6, n1_), dot(_e11, n1_), dot(_e16, n1_));
    vec4 vb = (n_2.xyzz * n_2.yzzx);
    vec4 _e27 = _group_0_binding_0_fs.ambient_sh[3];
    vec4 _e32 = _group_0_binding_0_fs.ambient_sh[4];
    vec4 _e37 = _group_0_binding_0_fs.ambient_sh[5];
    vec3 quadratic = vec3(dot(_e27, vb), dot(_e32, vb), dot(_e37, vb));
    float vc = ((n_2.x * n_2.x) - (n_2.y * n_2.y));
    vec4 _e55 = _group_0_binding_0_fs.ambient_sh[6];
    return max(((linear + quadratic) + (_e55.xyz * vc)), vec3(0.0));
}

vec2 equirect_uv(vec3 d_2) {
    float u = ((atan(d_2.x, -(d_2.z)) / (2.0 * 3.1415927)) + 0.5);
    float v_4 = (acos(clamp(d_2.y, -(1.0), 1.0)) / 3.1415927);
    return vec2(u, v_4);
}

vec3 environment_radiance(vec3 dir_1, float perceptual_roughness_1) {
    float r = (perceptual_roughness_1 * (1.7 - (0.7 * perceptual_roughness_1)));
    float _e11 = _group_0_binding_0_fs.environment_mips;
    float mip = min((r * 6.0), max((_e11 - 1.0), 0.0));
    vec2 _e20 = equirect_uv(dir_1);
    vec4 _e21 = textureLod(_group_0_binding_1_fs, vec2(_e20), mip);
    float _e25 = _group_0_binding_0_fs.environment_intensity;
    return (_e21.xyz * _e25);
}

vec3 fresnel_lerp(vec3 f0_1, vec3 f90_, float cos_theta_1) {
    float _e5 = pow5_((1.0 - cos_theta_1));
    return mix(f0_1, f90_, vec3(_e5));
}

vec3 ambient_fresnel(Surface s_11, Brdf b_6, float grazing) {
    vec3 _e6 = fresnel_lerp(b_6.specular_color, vec3(grazing), b_6.nv);
    return _e6;
}

vec3 indirect(Surface s_12, Brdf b_7) {
    vec3 _e2 = _group_0_binding_0_fs.ambient;
    vec3 _e5 = shade_sh9_(s_12.normal);
    vec3 gi_diffuse = ((_e2 + _e5) * s_12.occlusion);
    vec3 r_1 = reflect(-(s_12.view), s_12.normal);
    vec3 _e18 = environment_radiance(r_1, b_7.perceptual_roughness);
    vec3 gi_specular = (_e18 * s_12.occlusion);
    float surface_reduction = (1.0 / ((b_7.roughness * b_7.roughness) + 1.0));
    float grazing_1 = clamp((s_12.smoothness + (1.0 - b_7.one_minus_reflectivity)), 0.0, 1.0);
    vec3 _e45 = ambient_fresnel(s_12, b_7, grazing_1);
    return ((b_7.diffuse_color * gi_diffuse) + ((surface_reduction * gi_specular) * _e45));
}

vec4 shade(Surface s_13) {
    vec3 color_1 = vec3(0.0);
    int i_2 = 0;
    float alpha = 0.0;
    Brdf _e1 = brdf_terms(s_13);
    vec3 _e6 = _group_0_binding_0_fs.main_light_direction;
    vec3 _e9 = _group_0_binding_0_fs.main_light_color;
    vec3 _e11 = direct(s_13, _e1, Light(_e6, _e9));
    color_1 = _e11;
    i_2 = 0;
    bool loop_init_5 = true;
    while(true) {
        if (!loop_init_5) {
            int _e56 = i_2;
            i_2 = (_e56 + 1);
        }
        loop_init_5 = false;
        int _e14 = i_2;
        if ((_e14 < 4)) {
        } else {
            break;
        }
        int _e17 = i_2;
        uint _e21 = _group_0_binding_0_fs.point_light_count;
        if ((uint(_e17) < _e21)) {
            int _e25 = i_2;
            vec3 _e28 = _group_0_binding_0_fs.point_lights[_e25].position;
            vec3 to_light = (_e28 - s_13.position);
            float dist_1 = length(to_light);
            int _e35 = i_2;
            float _e38 = _group_0_binding_0_fs.point_lights[_e35].range;
            float _e39 = point_attenuation(dist_1, _e38);
            int _e47 = i_2;
            vec3 _e50 = _group_0_binding_0_fs.point_lights[_e47].color;
            vec3 _e53 = direct(s_13, _e1, Light((to_light / vec3(max(dist_1, 0.0001))), (_e50 * _e39)));
            vec3 _e54 = color_1;
            color_1 = (_e54 + _e53);
        }
    }
    vec3 _e60 = indirect(s_13, _e1);
    vec3 _e61 = color_1;
    color_1 = (_e61 + _e60);
    vec3 _e65 = color_1;
    color_1 = (_e65 + s_13.emission);
    alpha = 1.0;
    vec3 _e69 = color_1;
    float _e70 = alpha;
    return vec4(_e69, _e70);
}

vec4 fragment_main(Varyings input_4) {
    Surface s_14 = Surface(vec3(0.0), 0.0, 0.0, 0.0, 0.0, vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec3(0.0), vec2(0.0), vec2(0.0), vec2(0.0), vec2(0.0), 0.0, vec4(0.0));
    float kernel_1 = 0.0;
    Surface _e2 = standard_surface(input_4);
    s_14 = _e2;
    kernel_1 = 0.0;
    float _e7 = _group_1_binding_0_fs.specular_aa;
    if ((_e7 > 0.0)) {
        vec3 _e11 = s_14.normal;
        float _e12 = specular_aa_kernel(_e11);
        kernel_1 = _e12;
    }
    surface(s_14);
    float _e13 = kernel_1;
    if ((_e13 > 0.0)) {
        float _e18 = s_14.smoothness;
        float _e19 = kernel_1;
        float _e20 = widened_smoothness(_e18, _e19);
        s_14.smoothness = _e20;
    }
    Surface _e21 = s_14;
    vec4 _e22 = shade(_e21);
    uint _e25 = _group_0_binding_0_fs.debug_output;
    if ((_e25 == 1u)) {
        return vec4(vec3(_e22.w), 1.0);
    }
    uint _e34 = _group_0_binding_0_fs.debug_output;
    if ((_e34 == 2u)) {
        vec3 _e38 = s_14.albedo;
        return vec4(_e38, 1.0);
    }
    uint _e43 = _group_0_binding_0_fs.debug_output;
    if ((_e43 == 3u)) {
        vec3 _e47 = s_14.normal;
        return vec4(((_e47 * 0.5) + vec3(0.5)), 1.0);
    }
    return _e22;
}

void main() {
    Varyings input_1 = Varyings(gl_FragCoord, _vs2fs_location0, _vs2fs_location1, _vs2fs_location2, _vs2fs_location3, _vs2fs_location4, _vs2fs_location5);
    vec4 _e1 = fragment_main(input_1);
    _fs2p_location0 = _e1;
    return;
}

