struct DrawUniforms {
    model: mat4x4<f32>,
    normal_matrix: mat4x4<f32>,
    shell_count: u32,
    _pad0_: u32,
    _pad1_: u32,
    _pad2_: u32,
}

struct Vertex {
    position: vec3<f32>,
    normal: vec3<f32>,
    tangent: vec4<f32>,
    uv0_: vec2<f32>,
    uv1_: vec2<f32>,
    layer: f32,
}

struct VertexInput {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) tangent: vec4<f32>,
    @location(3) uv0_: vec2<f32>,
    @location(4) uv1_: vec2<f32>,
    @builtin(instance_index) instance: u32,
}

struct Varyings {
    @builtin(position) clip_position: vec4<f32>,
    @location(0) world_position: vec3<f32>,
    @location(1) world_normal: vec3<f32>,
    @location(2) world_tangent: vec4<f32>,
    @location(3) uv0_: vec2<f32>,
    @location(4) uv1_: vec2<f32>,
    @location(5) layer: f32,
}

struct PointLight {
    position: vec3<f32>,
    range: f32,
    color: vec3<f32>,
    _pad: f32,
}

struct FrameUniforms {
    view_proj: mat4x4<f32>,
    camera_position: vec3<f32>,
    time: f32,
    camera_direction: vec3<f32>,
    orthographic: u32,
    main_light_direction: vec3<f32>,
    point_light_count: u32,
    main_light_color: vec3<f32>,
    environment_intensity: f32,
    ambient: vec3<f32>,
    environment_mips: f32,
    debug_output: u32,
    _pad0_: u32,
    _pad1_: u32,
    _pad2_: u32,
    point_lights: array<PointLight, 4>,
    ambient_sh: array<vec4<f32>, 7>,
}

struct Surface {
    albedo: vec3<f32>,
    alpha: f32,
    metallic: f32,
    smoothness: f32,
    occlusion: f32,
    emission: vec3<f32>,
    normal: vec3<f32>,
    geometric_normal: vec3<f32>,
    tangent: vec3<f32>,
    bitangent: vec3<f32>,
    view: vec3<f32>,
    position: vec3<f32>,
    uv: vec2<f32>,
    uv0_: vec2<f32>,
    uv1_: vec2<f32>,
    detail_uv: vec2<f32>,
    layer: f32,
    custom: vec4<f32>,
}

struct MaterialParams {
    color: vec4<f32>,
    main_tiling: vec4<f32>,
    metallic: f32,
    smoothness: f32,
    gloss_map_scale: f32,
    normal_scale: f32,
    occlusion_strength: f32,
    emission_color: vec4<f32>,
    cutoff: f32,
    specular_aa: f32,
    specular_aa_threshold: f32,
    detail_tiling: vec4<f32>,
    detail_normal_scale: f32,
    detail_uv: u32,
    flake_density: f32,
    flake_coverage: f32,
    flake_size: f32,
    glint_density: f32,
    flake_spread: f32,
    flake_roughness: f32,
    filter_size: f32,
    flake_filter: f32,
    flake_color: vec4<f32>,
    hue_jitter: f32,
    flake_intensity: f32,
    flake_f0_: f32,
}

struct Brdf {
    diffuse_color: vec3<f32>,
    specular_color: vec3<f32>,
    one_minus_reflectivity: f32,
    perceptual_roughness: f32,
    roughness: f32,
    nv: f32,
}

struct Light {
    direction: vec3<f32>,
    color: vec3<f32>,
}

@group(2) @binding(0) 
var<uniform> draw: DrawUniforms;
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
@group(1) @binding(0) 
var<uniform> material: MaterialParams;
@group(1) @binding(1) 
var albedo_map: texture_2d<f32>;
@group(1) @binding(2) 
var albedo_map_sampler: sampler;
@group(1) @binding(7) 
var occlusion_map: texture_2d<f32>;
@group(1) @binding(8) 
var occlusion_map_sampler: sampler;
@group(1) @binding(17) 
var glitter_mask: texture_2d<f32>;
@group(1) @binding(18) 
var glitter_mask_sampler: sampler;
@group(0) @binding(1) 
var environment: texture_2d<f32>;
@group(0) @binding(2) 
var environment_sampler: sampler;

fn shell_layer(instance: u32) -> f32 {
    let _e2 = draw.shell_count;
    if (_e2 == 0u) {
        return 0f;
    }
    let _e12 = draw.shell_count;
    return (f32((instance + 1u)) / f32(_e12));
}

fn vertex(v: ptr<function, Vertex>) {
    return;
}

fn vertex_main(input_2: VertexInput) -> Varyings {
    var v_1: Vertex;
    var out: Varyings;

    v_1 = Vertex();
    v_1.position = input_2.position;
    v_1.normal = input_2.normal;
    v_1.tangent = input_2.tangent;
    v_1.uv0_ = input_2.uv0_;
    v_1.uv1_ = input_2.uv1_;
    let _e20 = shell_layer(input_2.instance);
    v_1.layer = _e20;
    vertex((&v_1));
    let _e23 = draw.model;
    let _e25 = v_1.position;
    let world = (_e23 * vec4<f32>(_e25, 1f));
    let _e32 = draw.normal_matrix[0];
    let _e37 = draw.normal_matrix[1];
    let _e42 = draw.normal_matrix[2];
    let nm = mat3x3<f32>(_e32.xyz, _e37.xyz, _e42.xyz);
    out = Varyings();
    let _e50 = frame.view_proj;
    out.clip_position = (_e50 * world);
    out.world_position = world.xyz;
    let _e56 = v_1.normal;
    out.world_normal = normalize((nm * _e56));
    let _e62 = draw.model;
    let _e64 = v_1.tangent;
    let _e73 = v_1.tangent.w;
    out.world_tangent = vec4<f32>(normalize((_e62 * vec4<f32>(_e64.xyz, 0f)).xyz), _e73);
    let _e77 = v_1.uv0_;
    out.uv0_ = _e77;
    let _e80 = v_1.uv1_;
    out.uv1_ = _e80;
    let _e83 = v_1.layer;
    out.layer = _e83;
    let _e84 = out;
    return _e84;
}

fn view_vector(position: vec3<f32>) -> vec3<f32> {
    let _e2 = frame.orthographic;
    if (_e2 == 1u) {
        let _e7 = frame.camera_direction;
        return -(_e7);
    }
    let _e11 = frame.camera_position;
    return normalize((_e11 - position));
}

fn standard_surface(input_3: Varyings) -> Surface {
    var s: Surface;
    var n: vec3<f32>;

    s = Surface();
    s.geometric_normal = normalize(input_3.world_normal);
    s.tangent = normalize(input_3.world_tangent.xyz);
    let _e13 = s.geometric_normal;
    let _e15 = s.tangent;
    s.bitangent = (cross(_e13, _e15) * input_3.world_tangent.w);
    s.position = input_3.world_position;
    let _e27 = view_vector(input_3.world_position);
    s.view = _e27;
    s.uv0_ = input_3.uv0_;
    s.uv1_ = input_3.uv1_;
    s.layer = input_3.layer;
    s.custom = vec4(0f);
    let _e45 = material.main_tiling;
    let _e50 = material.main_tiling;
    s.uv = ((input_3.uv0_ * _e45.xy) + _e50.zw);
    let _e59 = material.detail_uv;
    let detail_src = select(input_3.uv0_, input_3.uv1_, (_e59 == 1u));
    let _e66 = material.detail_tiling;
    let _e71 = material.detail_tiling;
    s.detail_uv = ((detail_src * _e66.xy) + _e71.zw);
    let _e77 = s.uv;
    let base = textureSample(albedo_map, albedo_map_sampler, _e77);
    let _e82 = material.color;
    s.albedo = (_e82.xyz * base.xyz);
    let _e90 = material.color.w;
    s.alpha = (_e90 * base.w);
    let _e96 = material.metallic;
    s.metallic = _e96;
    let _e100 = material.smoothness;
    s.smoothness = _e100;
    n = vec3<f32>(0f, 0f, 1f);
    let _e108 = s.tangent;
    let _e110 = n.x;
    let _e113 = s.bitangent;
    let _e115 = n.y;
    let _e119 = s.geometric_normal;
    let _e121 = n.z;
    s.normal = normalize((((_e108 * _e110) + (_e113 * _e115)) + (_e119 * _e121)));
    let _e130 = s.uv;
    let _e131 = textureSample(occlusion_map, occlusion_map_sampler, _e130);
    let _e135 = material.occlusion_strength;
    s.occlusion = mix(1f, _e131.y, _e135);
    s.emission = vec3(0f);
    let _e140 = s;
    return _e140;
}

fn specular_aa_kernel(n_1: vec3<f32>) -> f32 {
    let du = dpdx(n_1);
    let dv = dpdy(n_1);
    let _e7 = material.specular_aa;
    let _e15 = material.specular_aa_threshold;
    return min(((2f * _e7) * (dot(du, du) + dot(dv, dv))), _e15);
}

fn surface(s_1: ptr<function, Surface>) {
    var mask: f32;

    mask = 1f;
    let _e6 = (*s_1).uv;
    let _e7 = textureSample(glitter_mask, glitter_mask_sampler, _e6);
    mask = _e7.x;
    let _e14 = mask;
    (*s_1).custom = vec4<f32>(0f, 0f, 0f, _e14);
    return;
}

fn widened_smoothness(smoothness: f32, kernel: f32) -> f32 {
    let perceptual = (1f - smoothness);
    let alpha_1 = (perceptual * perceptual);
    return (1f - sqrt(sqrt(saturate(((alpha_1 * alpha_1) + kernel)))));
}

fn brdf_terms(s_2: Surface) -> Brdf {
    var b: Brdf;

    b = Brdf();
    b.specular_color = mix(vec3(0.04f), s_2.albedo, vec3(s_2.metallic));
    b.one_minus_reflectivity = ((1f - 0.04f) * (1f - s_2.metallic));
    let _e24 = b.one_minus_reflectivity;
    b.diffuse_color = (s_2.albedo * _e24);
    b.perceptual_roughness = (1f - s_2.smoothness);
    let _e33 = b.perceptual_roughness;
    let _e35 = b.perceptual_roughness;
    b.roughness = max((_e33 * _e35), 0.002f);
    b.nv = abs(dot(s_2.normal, s_2.view));
    let _e46 = b;
    return _e46;
}

fn safe_normalize(v_2: vec3<f32>) -> vec3<f32> {
    return (v_2 * inverseSqrt(max(0.001f, dot(v_2, v_2))));
}

fn pow5_(x: f32) -> f32 {
    let x2_ = (x * x);
    return ((x2_ * x2_) * x);
}

fn disney_diffuse(nv: f32, nl: f32, lh: f32, perceptual_roughness: f32) -> f32 {
    let fd90_ = (0.5f + (((2f * lh) * lh) * perceptual_roughness));
    let _e15 = pow5_((1f - nl));
    let light_scatter = (1f + ((fd90_ - 1f) * _e15));
    let _e24 = pow5_((1f - nv));
    let view_scatter = (1f + ((fd90_ - 1f) * _e24));
    return (light_scatter * view_scatter);
}

fn smith_joint_ggx_visibility(nl_1: f32, nv_1: f32, roughness: f32) -> f32 {
    let lambda_v = (nl_1 * ((nv_1 * (1f - roughness)) + roughness));
    let lambda_l = (nv_1 * ((nl_1 * (1f - roughness)) + roughness));
    return (0.5f / ((lambda_v + lambda_l) + 0.00001f));
}

fn ggx_term(nh: f32, roughness_1: f32) -> f32 {
    let a2_ = (roughness_1 * roughness_1);
    let d_3 = ((((nh * a2_) - nh) * nh) + 1f);
    return (((1f / 3.1415927f) * a2_) / ((d_3 * d_3) + 0.0000001f));
}

fn fresnel_schlick(f0_: vec3<f32>, cos_theta: f32) -> vec3<f32> {
    let _e8 = pow5_((1f - cos_theta));
    return (f0_ + ((vec3(1f) - f0_) * _e8));
}

fn fresnel(s_3: Surface, b_1: Brdf, lh_1: f32) -> vec3<f32> {
    let _e3 = fresnel_schlick(b_1.specular_color, lh_1);
    return _e3;
}

fn specular(s_4: Surface, b_2: Brdf, l: Light) -> vec3<f32> {
    var specular_term: f32;

    let _e5 = safe_normalize((l.direction + s_4.view));
    let nl_2 = saturate(dot(s_4.normal, l.direction));
    let nh_1 = saturate(dot(s_4.normal, _e5));
    let lh_2 = saturate(dot(l.direction, _e5));
    let _e24 = smith_joint_ggx_visibility(nl_2, b_2.nv, b_2.roughness);
    let _e27 = ggx_term(nh_1, b_2.roughness);
    specular_term = max(0f, (((_e24 * _e27) * 3.1415927f) * nl_2));
    if !(any((b_2.specular_color != vec3(0f)))) {
        specular_term = 0f;
    }
    let _e43 = specular_term;
    let _e49 = fresnel(s_4, b_2, lh_2);
    return ((_e43 * l.color) * _e49);
}

fn surface_tangent(s_5: Surface, dir: vec2<f32>) -> vec3<f32> {
    let t = ((s_5.tangent * dir.x) + (s_5.bitangent * dir.y));
    let _e18 = safe_normalize((t - (s_5.normal * dot(s_5.normal, t))));
    return _e18;
}

fn erf_approx(x_1: f32) -> f32 {
    let t_1 = (1f / (1f + (0.3275911f * abs(x_1))));
    let y = (1f - ((((((((((1.0614054f * t_1) - 1.4531521f) * t_1) + 1.4214138f) * t_1) - 0.28449672f) * t_1) + 0.2548296f) * t_1) * exp((-(x_1) * x_1))));
    return select(-(y), y, (x_1 >= 0f));
}

fn gauss_mass(m: f32, s_6: f32, a: f32, b_3: f32) -> f32 {
    let k = (1f / (sqrt(2f) * s_6));
    let _e11 = erf_approx(((b_3 - m) * k));
    let _e16 = erf_approx(((a - m) * k));
    return (0.5f * (_e11 - _e16));
}

fn pcg3d(seed: vec3<u32>) -> vec3<u32> {
    var v_3: vec3<u32>;

    v_3 = ((seed * 1664525u) + vec3(1013904223u));
    let _e9 = v_3.y;
    let _e11 = v_3.z;
    let _e13 = v_3.x;
    v_3.x = (_e13 + (_e9 * _e11));
    let _e17 = v_3.z;
    let _e19 = v_3.x;
    let _e21 = v_3.y;
    v_3.y = (_e21 + (_e17 * _e19));
    let _e25 = v_3.x;
    let _e27 = v_3.y;
    let _e29 = v_3.z;
    v_3.z = (_e29 + (_e25 * _e27));
    let _e31 = v_3;
    let _e32 = v_3;
    v_3 = (_e31 ^ (_e32 >> vec3(16u)));
    let _e39 = v_3.y;
    let _e41 = v_3.z;
    let _e43 = v_3.x;
    v_3.x = (_e43 + (_e39 * _e41));
    let _e47 = v_3.z;
    let _e49 = v_3.x;
    let _e51 = v_3.y;
    v_3.y = (_e51 + (_e47 * _e49));
    let _e55 = v_3.x;
    let _e57 = v_3.y;
    let _e59 = v_3.z;
    v_3.z = (_e59 + (_e55 * _e57));
    let _e61 = v_3;
    return _e61;
}

fn glint_scramble(cell: vec2<i32>, level: i32) -> u32 {
    let _e11 = pcg3d(vec3<u32>(bitcast<u32>(cell.x), bitcast<u32>(cell.y), (bitcast<u32>(level) + 101u)));
    return (_e11.x >> 30u);
}

fn glint_offset(s_7: vec2<i32>, level_1: i32) -> vec2<f32> {
    var offset: vec2<f32>;
    var scale: f32;
    var i: i32;

    offset = vec2(0f);
    scale = 0.5f;
    i = 0i;
    loop {
        let _e7 = i;
        if (_e7 < 12i) {
        } else {
            break;
        }
        let _e13 = i;
        let j = ((level_1 + 1i) + _e13);
        if (j > 12i) {
            break;
        }
        let _e19 = i;
        let _e24 = i;
        let below = vec2<i32>((s_7.x >> u32(_e19)), (s_7.y >> u32(_e24)));
        let ancestor = vec2<i32>((below.x >> 1u), (below.y >> 1u));
        let q = (u32((below.x & 1i)) | (u32((below.y & 1i)) << 1u));
        let _e46 = glint_scramble(ancestor, j);
        let d_4 = (q ^ _e46);
        let _e55 = scale;
        let _e57 = offset;
        offset = (_e57 + (vec2<f32>(f32((d_4 & 1u)), f32((d_4 >> 1u))) * _e55));
        let _e60 = scale;
        scale = (_e60 * 0.5f);
        continuing {
            let _e62 = i;
            i = (_e62 + 1i);
        }
    }
    let _e65 = offset;
    let _e66 = scale;
    return (_e65 + vec2(_e66));
}

fn glint_facet_cell(s_8: vec2<i32>, c: vec2<i32>, level_2: i32) -> vec2<i32> {
    var cell_1: vec2<i32>;
    var i_1: i32;

    cell_1 = s_8;
    i_1 = 0i;
    loop {
        let _e4 = i_1;
        if (_e4 < 12i) {
        } else {
            break;
        }
        let _e8 = i_1;
        let j_1 = (level_2 - _e8);
        if (j_1 <= 0i) {
            break;
        }
        let _e12 = i_1;
        let bit = u32(_e12);
        let digit = (u32(((c.x >> bit) & 1i)) | (u32(((c.y >> bit) & 1i)) << 1u));
        let _e29 = cell_1;
        let _e30 = glint_scramble(_e29, j_1);
        let q_1 = (digit ^ _e30);
        let _e32 = cell_1;
        cell_1 = ((_e32 * 2i) + vec2<i32>(i32((q_1 & 1u)), i32((q_1 >> 1u))));
        continuing {
            let _e43 = i_1;
            i_1 = (_e43 + 1i);
        }
    }
    let _e46 = cell_1;
    return _e46;
}

fn cell_random(cell_2: vec2<f32>, stream: u32) -> vec3<f32> {
    let c_1 = vec2<i32>(i32(cell_2.x), i32(cell_2.y));
    let _e13 = pcg3d(vec3<u32>(bitcast<u32>(c_1.x), bitcast<u32>(c_1.y), stream));
    return (vec3<f32>((_e13 >> vec3(8u))) * (1f / 16777216f));
}

fn gauss2_(d: vec2<f32>, var_: f32) -> f32 {
    return (exp((-(dot(d, d)) / (2f * var_))) / ((2f * 3.1415927f) * var_));
}

fn glinty_ndf(h: vec3<f32>, uv: vec2<f32>, footprint: vec4<f32>, spread: f32, density: f32, filter_size: f32, roughness_2: f32) -> f32 {
    var sum: f32;
    var m_1: i32;
    var evaluated: f32;
    var is: i32;
    var ia: i32;

    let a_1 = max(spread, 0.05f);
    let hemi = vec3<f32>((h.x / a_1), (h.y / a_1), max(h.z, 0.0001f));
    let hn = normalize(hemi);
    let xa = (((0.5f * hn.xy) / vec2(sqrt((1f + hn.z)))) + vec2(0.5f));
    let hemi2_ = dot(hemi, hemi);
    let jac = (1f / (((a_1 * a_1) * hemi2_) * hemi2_));
    let res = sqrt(pow(10f, density));
    let j0_ = (footprint.xy * filter_size);
    let j1_ = (footprint.zw * filter_size);
    let lod = clamp(log2(max(max(length((res * j0_)), length((res * j1_))), 0.000001f)), 0f, f32((12i - 1i)));
    let var_s_uv = ((max(dot(j0_, j0_), dot(j1_, j1_)) * 0.25f) + 0.000000000001f);
    let var_a = max((((jac * roughness_2) * roughness_2) * 0.25f), 0.00000001f);
    let sd = sqrt(var_a);
    let _e78 = gauss_mass(xa.x, sd, 0f, 1f);
    let _e82 = gauss_mass(xa.y, sd, 0f, 1f);
    let inside = (_e78 * _e82);
    sum = 0f;
    m_1 = 0i;
    loop {
        let _e88 = m_1;
        if (_e88 < 2i) {
        } else {
            break;
        }
        let _e92 = m_1;
        let level_3 = (floor(lod) + f32(_e92));
        let w = (1f - abs((lod - level_3)));
        let li = i32(level_3);
        let res_s = (res * exp2(-(level_3)));
        let res_a = exp2(level_3);
        let ca = floor(((xa * res_a) - vec2(0.5f)));
        let cs = floor(((uv * res_s) - vec2(0.5f)));
        evaluated = 0f;
        is = 0i;
        loop {
            let _e119 = is;
            if (_e119 < 4i) {
            } else {
                break;
            }
            let _e122 = is;
            let _e128 = is;
            let cell_s = vec2<i32>((cs + vec2<f32>(f32((_e122 - ((_e122 / 2i) * 2i))), f32((_e128 / 2i)))));
            let _e135 = glint_offset(cell_s, li);
            ia = 0i;
            loop {
                let _e138 = ia;
                if (_e138 < 4i) {
                } else {
                    break;
                }
                let _e141 = ia;
                let _e147 = ia;
                let cell_a = (ca + vec2<f32>(f32((_e141 - ((_e141 / 2i) * 2i))), f32((_e147 / 2i))));
                if ((((cell_a.x >= 0f) && (cell_a.y >= 0f)) && (cell_a.x < res_a)) && (cell_a.y < res_a)) {
                    let _e167 = glint_facet_cell(cell_s, vec2<i32>(cell_a), li);
                    let f = vec2<f32>(_e167);
                    let _e170 = cell_random(f, 11u);
                    let gs = ((f + _e170.xy) / vec2(res));
                    let ga = ((cell_a + _e135) / vec2(res_a));
                    let _e179 = gauss2_((xa - ga), var_a);
                    let _e185 = gauss2_(((uv - gs) * res_s), ((var_s_uv * res_s) * res_s));
                    let _e189 = evaluated;
                    evaluated = (_e189 + ((_e179 * _e185) / (res_a * res_a)));
                }
                continuing {
                    let _e191 = ia;
                    ia = (_e191 + 1i);
                }
            }
            continuing {
                let _e194 = is;
                is = (_e194 + 1i);
            }
        }
        let lo = max((ca / vec2(res_a)), vec2(0f));
        let hi = max(min(((ca + vec2(2f)) / vec2(res_a)), vec2(1f)), lo);
        let _e214 = gauss_mass(xa.x, sd, lo.x, hi.x);
        let _e218 = gauss_mass(xa.y, sd, lo.y, hi.y);
        let window = (_e214 * _e218);
        let _e220 = evaluated;
        let _e226 = sum;
        sum = (_e226 + (w * (_e220 + max((inside - window), 0f))));
        continuing {
            let _e228 = m_1;
            m_1 = (_e228 + 1i);
        }
    }
    let _e231 = sum;
    return ((_e231 * jac) / 3.1415927f);
}

fn lighting(s_9: Surface, b_4: Brdf, l_1: Light) -> vec3<f32> {
    var d_1: f32;
    var color: vec3<f32>;

    let nl_3 = saturate(dot(s_9.normal, l_1.direction));
    let _e11 = safe_normalize((l_1.direction + s_9.view));
    let lh_3 = saturate(dot(l_1.direction, _e11));
    let _e20 = surface_tangent(s_9, vec2<f32>(1f, 0f));
    let bt = cross(s_9.normal, _e20);
    let _e26 = material.flake_f0_;
    let _e30 = material.flake_f0_;
    let _e34 = pow5_((1f - lh_3));
    let f_1 = (_e26 + ((1f - _e30) * _e34));
    let _e41 = material.flake_roughness;
    let _e42 = smith_joint_ggx_visibility(nl_3, b_4.nv, _e41);
    let duv_dx = dpdx(s_9.uv);
    let duv_dy = dpdy(s_9.uv);
    d_1 = 0f;
    let _e54 = material.flake_color;
    color = _e54.xyz;
    let ht = vec3<f32>(dot(_e11, _e20), dot(_e11, bt), dot(_e11, s_9.normal));
    let _e67 = material.flake_spread;
    let _e70 = material.glint_density;
    let _e73 = material.filter_size;
    let _e76 = material.flake_roughness;
    let _e77 = glinty_ndf(ht, s_9.uv, vec4<f32>(duv_dx, duv_dy), _e67, _e70, _e73, _e76);
    d_1 = _e77;
    let _e83 = material.flake_intensity;
    let _e85 = color;
    let _e87 = d_1;
    return ((((((((s_9.custom.w * _e83) * _e85) * _e87) * _e42) * f_1) * 3.1415927f) * nl_3) * l_1.color);
}

fn direct(s_10: Surface, b_5: Brdf, l_2: Light) -> vec3<f32> {
    let _e5 = safe_normalize((l_2.direction + s_10.view));
    let nl_4 = saturate(dot(s_10.normal, l_2.direction));
    let lh_4 = saturate(dot(l_2.direction, _e5));
    let _e20 = disney_diffuse(b_5.nv, nl_4, lh_4, b_5.perceptual_roughness);
    let diffuse_term = (_e20 * nl_4);
    let _e31 = specular(s_10, b_5, l_2);
    let _e36 = lighting(s_10, b_5, l_2);
    return ((((b_5.diffuse_color * l_2.color) * diffuse_term) + _e31) + _e36);
}

fn point_attenuation(dist: f32, range: f32) -> f32 {
    let x_2 = (dist / max(range, 0.0001f));
    let w_1 = saturate((1f - (((x_2 * x_2) * x_2) * x_2)));
    return ((w_1 * w_1) / ((dist * dist) + 1f));
}

fn shade_sh9_(n_2: vec3<f32>) -> vec3<f32> {
    let n1_ = vec4<f32>(n_2, 1f);
    let _e6 = frame.ambient_sh[0];
    let _e11 = frame.ambient_sh[1];
    let _e16 = frame.ambient_sh[2];
    let linear = vec3<f32>(dot(_e6, n1_), dot(_e11, n1_), dot(_e16, n1_));
    let vb = (n_2.xyzz * n_2.yzzx);
    let _e27 = frame.ambient_sh[3];
    let _e32 = frame.ambient_sh[4];
    let _e37 = frame.ambient_sh[5];
    let quadratic = vec3<f32>(dot(_e27, vb), dot(_e32, vb), dot(_e37, vb));
    let vc = ((n_2.x * n_2.x) - (n_2.y * n_2.y));
    let _e55 = frame.ambient_sh[6];
    return max(((linear + quadratic) + (_e55.xyz * vc)), vec3(0f));
}

fn equirect_uv(d_2: vec3<f32>) -> vec2<f32> {
    let u = ((atan2(d_2.x, -(d_2.z)) / (2f * 3.1415927f)) + 0.5f);
    let v_4 = (acos(clamp(d_2.y, -(1f), 1f)) / 3.1415927f);
    return vec2<f32>(u, v_4);
}

fn environment_radiance(dir_1: vec3<f32>, perceptual_roughness_1: f32) -> vec3<f32> {
    let r = (perceptual_roughness_1 * (1.7f - (0.7f * perceptual_roughness_1)));
    let _e11 = frame.environment_mips;
    let mip = min((r * 6f), max((_e11 - 1f), 0f));
    let _e20 = equirect_uv(dir_1);
    let _e21 = textureSampleLevel(environment, environment_sampler, _e20, mip);
    let _e25 = frame.environment_intensity;
    return (_e21.xyz * _e25);
}

fn fresnel_lerp(f0_1: vec3<f32>, f90_: vec3<f32>, cos_theta_1: f32) -> vec3<f32> {
    let _e5 = pow5_((1f - cos_theta_1));
    return mix(f0_1, f90_, vec3(_e5));
}

fn ambient_fresnel(s_11: Surface, b_6: Brdf, grazing: f32) -> vec3<f32> {
    let _e6 = fresnel_lerp(b_6.specular_color, vec3(grazing), b_6.nv);
    return _e6;
}

fn indirect(s_12: Surface, b_7: Brdf) -> vec3<f32> {
    let _e2 = frame.ambient;
    let _e5 = shade_sh9_(s_12.normal);
    let gi_diffuse = ((_e2 + _e5) * s_12.occlusion);
    let r_1 = reflect(-(s_12.view), s_12.normal);
    let _e18 = environment_radiance(r_1, b_7.perceptual_roughness);
    let gi_specular = (_e18 * s_12.occlusion);
    let surface_reduction = (1f / ((b_7.roughness * b_7.roughness) + 1f));
    let grazing_1 = saturate((s_12.smoothness + (1f - b_7.one_minus_reflectivity)));
    let _e45 = ambient_fresnel(s_12, b_7, grazing_1);
    return ((b_7.diffuse_color * gi_diffuse) + ((surface_reduction * gi_specular) * _e45));
}

fn shade(s_13: Surface) -> vec4<f32> {
    var color_1: vec3<f32>;
    var i_2: i32;
    var alpha: f32;

    let _e1 = brdf_terms(s_13);
    let _e6 = frame.main_light_direction;
    let _e9 = frame.main_light_color;
    let _e11 = direct(s_13, _e1, Light(_e6, _e9));
    color_1 = _e11;
    i_2 = 0i;
    loop {
        let _e14 = i_2;
        if (_e14 < 4i) {
        } else {
            break;
        }
        let _e17 = i_2;
        let _e21 = frame.point_light_count;
        if (u32(_e17) < _e21) {
            let _e25 = i_2;
            let _e28 = frame.point_lights[_e25].position;
            let to_light = (_e28 - s_13.position);
            let dist_1 = length(to_light);
            let _e35 = i_2;
            let _e38 = frame.point_lights[_e35].range;
            let _e39 = point_attenuation(dist_1, _e38);
            let _e47 = i_2;
            let _e50 = frame.point_lights[_e47].color;
            let _e53 = direct(s_13, _e1, Light((to_light / vec3(max(dist_1, 0.0001f))), (_e50 * _e39)));
            let _e54 = color_1;
            color_1 = (_e54 + _e53);
        }
        continuing {
            let _e56 = i_2;
            i_2 = (_e56 + 1i);
        }
    }
    let _e60 = indirect(s_13, _e1);
    let _e61 = color_1;
    color_1 = (_e61 + _e60);
    let _e65 = color_1;
    color_1 = (_e65 + s_13.emission);
    alpha = 1f;
    let _e69 = color_1;
    let _e70 = alpha;
    return vec4<f32>(_e69, _e70);
}

fn fragment_main(input_4: Varyings) -> vec4<f32> {
    var s_14: Surface;
    var kernel_1: f32;

    let _e2 = standard_surface(input_4);
    s_14 = _e2;
    kernel_1 = 0f;
    let _e7 = material.specular_aa;
    if (_e7 > 0f) {
        let _e11 = s_14.normal;
        let _e12 = specular_aa_kernel(_e11);
        kernel_1 = _e12;
    }
    surface((&s_14));
    let _e13 = kernel_1;
    if (_e13 > 0f) {
        let _e18 = s_14.smoothness;
        let _e19 = kernel_1;
        let _e20 = widened_smoothness(_e18, _e19);
        s_14.smoothness = _e20;
    }
    let _e21 = s_14;
    let _e22 = shade(_e21);
    let _e25 = frame.debug_output;
    if (_e25 == 1u) {
        return vec4<f32>(vec3(_e22.w), 1f);
    }
    let _e34 = frame.debug_output;
    if (_e34 == 2u) {
        let _e38 = s_14.albedo;
        return vec4<f32>(_e38, 1f);
    }
    let _e43 = frame.debug_output;
    if (_e43 == 3u) {
        let _e47 = s_14.normal;
        return vec4<f32>(((_e47 * 0.5f) + vec3(0.5f)), 1f);
    }
    return _e22;
}

@vertex 
fn vs_main(input: VertexInput) -> Varyings {
    let _e1 = vertex_main(input);
    return _e1;
}

@fragment 
fn fs_main(input_1: Varyings) -> @location(0) vec4<f32> {
    let _e1 = fragment_main(input_1);
    return _e1;
}
