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
    fur_length: f32,
    layer_tiling: f32,
    strand_filter: f32,
    ambient_occlusion: f32,
    cutoff_end: f32,
    edge_fade: f32,
    force_direction: vec3<f32>,
    force_scale: f32,
    force_map_scale: f32,
    height_scale: f32,
    tip_color: vec4<f32>,
    primary_shift: f32,
    secondary_shift: f32,
    primary_exponent: f32,
    secondary_exponent: f32,
    primary_color: vec4<f32>,
    secondary_color: vec4<f32>,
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
@group(1) @binding(0) 
var<uniform> material: MaterialParams;
@group(1) @binding(23) 
var height_map: texture_2d<f32>;
@group(1) @binding(24) 
var height_map_sampler: sampler;
@group(0) @binding(0) 
var<uniform> frame: FrameUniforms;
@group(1) @binding(1) 
var albedo_map: texture_2d<f32>;
@group(1) @binding(2) 
var albedo_map_sampler: sampler;
@group(1) @binding(7) 
var occlusion_map: texture_2d<f32>;
@group(1) @binding(8) 
var occlusion_map_sampler: sampler;
@group(1) @binding(19) 
var tip_map: texture_2d<f32>;
@group(1) @binding(20) 
var tip_map_sampler: sampler;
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

fn shell_height(top: f32, count: f32, b: f32) -> f32 {
    let lowest = (top - (f32((5i - 1i)) / count));
    let peak = (0.5f / max((1f - b), 0.001f));
    return clamp(peak, lowest, top);
}

fn vertex(v: ptr<function, Vertex>) {
    var len: f32;
    var force: vec3<f32>;
    var h: f32;

    let _e3 = material.fur_length;
    len = _e3;
    let _e8 = (*v).uv0_;
    let _e10 = textureSampleLevel(height_map, height_map_sampler, _e8, 0f);
    let _e14 = material.height_scale;
    let _e16 = len;
    len = (_e16 * (_e10.x * _e14));
    let _e21 = material.force_direction;
    let _e24 = material.force_scale;
    force = (_e21 * _e24);
    let n_3 = (*v).normal;
    let _e29 = force;
    let _e31 = force;
    let target_ = (_e29 + (n_3 * (1f - min(length(_e31), 1f))));
    let _e41 = (*v).layer;
    h = _e41;
    let _e44 = draw.shell_count;
    if (_e44 > 0u) {
        let _e49 = (*v).layer;
        let _e52 = draw.shell_count;
        let _e58 = shell_height(_e49, f32((_e52 * u32(5i))), dot(target_, n_3));
        h = _e58;
    }
    let _e61 = h;
    let _e64 = len;
    let _e66 = h;
    let _e68 = (*v).position;
    (*v).position = (_e68 + ((mix(n_3, target_, vec3(_e61)) * _e64) * _e66));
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

fn pcg2d(seed: vec2<u32>) -> vec2<u32> {
    var v_2: vec2<u32>;

    v_2 = ((seed * 1664525u) + vec2(1013904223u));
    let _e9 = v_2.y;
    let _e12 = v_2.x;
    v_2.x = (_e12 + (_e9 * 1664525u));
    let _e16 = v_2.x;
    let _e19 = v_2.y;
    v_2.y = (_e19 + (_e16 * 1664525u));
    let _e21 = v_2;
    let _e22 = v_2;
    v_2 = (_e21 ^ (_e22 >> vec2(16u)));
    let _e29 = v_2.y;
    let _e32 = v_2.x;
    v_2.x = (_e32 + (_e29 * 1664525u));
    let _e36 = v_2.x;
    let _e39 = v_2.y;
    v_2.y = (_e39 + (_e36 * 1664525u));
    let _e41 = v_2;
    let _e42 = v_2;
    v_2 = (_e41 ^ (_e42 >> vec2(16u)));
    let _e47 = v_2;
    return _e47;
}

fn noise_tile_cell(x: i32, y: i32) -> f32 {
    let _e9 = pcg2d(vec2<u32>(bitcast<u32>((x & 127i)), bitcast<u32>((y & 127i))));
    return (f32((_e9.x >> 8u)) * (1f / 16777215f));
}

fn noise_tile(uv: vec2<f32>) -> f32 {
    let p = ((uv * 128f) - vec2(0.5f));
    let cell = floor(p);
    let f = (p - cell);
    let x_3 = i32(cell.x);
    let y_1 = i32(cell.y);
    let _e12 = noise_tile_cell(x_3, y_1);
    let _e15 = noise_tile_cell((x_3 + 1i), y_1);
    let bottom = mix(_e12, _e15, f.x);
    let _e20 = noise_tile_cell(x_3, (y_1 + 1i));
    let _e25 = noise_tile_cell((x_3 + 1i), (y_1 + 1i));
    let top_2 = mix(_e20, _e25, f.x);
    return mix(bottom, top_2, f.y);
}

fn normal_cdf(x_1: f32) -> f32 {
    return (1f / (1f + exp((-(1.702f) * x_1))));
}

fn strand_cover(hair: f32, threshold: f32, extent: f32, area: f32) -> f32 {
    if (extent <= 0f) {
        return select(0f, 1f, (hair >= threshold));
    }
    let _e20 = normal_cdf(((hair - threshold) / max((0.115f * min(extent, 1f)), 0.0001f)));
    let _e26 = normal_cdf(((0.5f - threshold) / 0.19f));
    return mix(_e20, _e26, (1f - inverseSqrt(max(area, 1f))));
}

fn shell_coverage(s_1: Surface, top_1: f32, len_1: f32, force_1: vec3<f32>) -> vec3<f32> {
    var area_1: f32;
    var alpha: f32;
    var occlusion: f32;
    var layer: f32;
    var k: i32;
    var hair_1: f32;

    let n_4 = s_1.geometric_normal;
    let _e5 = draw.model[0];
    let scale = length(_e5.xyz);
    let _e10 = draw.model;
    let world_force = ((_e10 * vec4<f32>(force_1, 0f)).xyz / vec3(max(scale, 0.000001f)));
    let bent = (world_force + (n_4 * (1f - min(length(force_1), 1f))));
    let world_len = (len_1 * scale);
    let _e33 = draw.shell_count;
    let spacing = (1f / f32((_e33 * u32(5i))));
    let _e43 = shell_height(top_1, (1f / spacing), dot(bent, n_4));
    let shell_top = (mix(n_4, bent, vec3(_e43)) * (world_len * _e43));
    let dp1_ = dpdx(s_1.position);
    let dp2_ = dpdy(s_1.position);
    let duv1_ = dpdx(s_1.uv0_);
    let duv2_ = dpdy(s_1.uv0_);
    let dp2perp = cross(dp2_, n_4);
    let dp1perp = cross(n_4, dp1_);
    let det = dot(dp1_, dp2perp);
    let inv_det = select(0f, (1f / det), (abs(det) > 0.000000000001f));
    let grad_u = (((dp2perp * duv1_.x) + (dp1perp * duv2_.x)) * inv_det);
    let grad_v = (((dp2perp * duv1_.y) + (dp1perp * duv2_.y)) * inv_det);
    let facing = dot(s_1.view, n_4);
    let _e85 = dpdx(n_4);
    let _e87 = dpdy(n_4);
    let curvature = ((length(_e85) + length(_e87)) / max((length(dp1_) + length(dp2_)), 0.000001f));
    let grazing_1 = sqrt(max((1f - (facing * facing)), 0f));
    let _e104 = material.strand_filter;
    let _e107 = material.layer_tiling;
    let cell_scale = ((_e104 * _e107) * 128f);
    let extent_1 = (cell_scale * max(length(duv1_), length(duv2_)));
    area_1 = ((cell_scale * cell_scale) * abs(((duv1_.x * duv2_.y) - (duv1_.y * duv2_.x))));
    alpha = 0f;
    occlusion = 0f;
    layer = 0f;
    k = 0i;
    loop {
        let _e134 = k;
        if (_e134 < 5i) {
        } else {
            break;
        }
        let _e141 = k;
        let h_1 = (top_1 - (f32(((5i - 1i) - _e141)) * spacing));
        let rise = (shell_top - (mix(n_4, bent, vec3(h_1)) * (world_len * h_1)));
        let depth = dot(rise, n_4);
        let offset = (rise - (s_1.view * (depth / max(facing, 0.1f))));
        let uv_1 = (s_1.uv0_ + vec2<f32>(dot(grad_u, offset), dot(grad_v, offset)));
        hair_1 = 0f;
        let _e169 = material.layer_tiling;
        let _e171 = noise_tile((uv_1 * _e169));
        hair_1 = _e171;
        let above_base = (dot(mix(n_4, bent, vec3(h_1)), n_4) >= 0f);
        let reached = (above_base && (grazing_1 < (1f - (depth * curvature))));
        let _e183 = hair_1;
        let _e186 = material.cutoff;
        let _e189 = material.cutoff_end;
        let _e191 = area_1;
        let _e192 = strand_cover(_e183, mix(_e186, _e189, h_1), extent_1, _e191);
        let mask = select(0f, _e192, reached);
        let _e200 = material.edge_fade;
        let a = (mask * saturate((((1f - (h_1 * h_1)) + facing) - _e200)));
        let _e204 = alpha;
        alpha = (a + (_e204 * (1f - a)));
        let _e212 = material.ambient_occlusion;
        let _e217 = occlusion;
        occlusion = ((mix((1f - _e212), 1f, h_1) * a) + (_e217 * (1f - a)));
        continuing {
            let _e222 = k;
            k = (_e222 + 1i);
        }
    }
    let _e226 = alpha;
    let weight = (1f / max(_e226, 0.000001f));
    let _e230 = alpha;
    let _e231 = occlusion;
    let _e233 = layer;
    return vec3<f32>(_e230, (_e231 * weight), (_e233 * weight));
}

fn surface(s_2: ptr<function, Surface>) {
    var len_2: f32;
    var force_2: vec3<f32>;
    var coverage: vec3<f32>;

    let top_3 = (*s_2).layer;
    let _e6 = material.fur_length;
    len_2 = _e6;
    let _e11 = (*s_2).uv0_;
    let _e13 = textureSampleLevel(height_map, height_map_sampler, _e11, 0f);
    let _e17 = material.height_scale;
    let _e19 = len_2;
    len_2 = (_e19 * (_e13.x * _e17));
    let _e24 = material.force_direction;
    let _e27 = material.force_scale;
    force_2 = (_e24 * _e27);
    let _e34 = material.ambient_occlusion;
    coverage = vec3<f32>(1f, (1f - _e34), 0f);
    let _e40 = draw.shell_count;
    if (_e40 > 0u) {
        let _e44 = (*s_2);
        let _e45 = len_2;
        let _e46 = force_2;
        let _e47 = shell_coverage(_e44, top_3, _e45, _e46);
        coverage = _e47;
    }
    let _e52 = (*s_2).albedo;
    let _e55 = material.tip_color;
    let _e61 = (*s_2).uv;
    let _e62 = textureSample(tip_map, tip_map_sampler, _e61);
    (*s_2).albedo = mix(_e52, _e55.xyz, vec3(_e62.x));
    let _e69 = coverage.y;
    let _e70 = (*s_2).albedo;
    (*s_2).albedo = (_e70 * _e69);
    let _e75 = coverage.y;
    let _e76 = (*s_2).occlusion;
    (*s_2).occlusion = (_e76 * _e75);
    let _e81 = coverage.x;
    (*s_2).alpha = _e81;
    let _e84 = (*s_2).alpha;
    if (_e84 <= 0.004f) {
        discard;
    } else {
        return;
    }
}

fn widened_smoothness(smoothness: f32, kernel: f32) -> f32 {
    let perceptual = (1f - smoothness);
    let alpha_2 = (perceptual * perceptual);
    return (1f - sqrt(sqrt(saturate(((alpha_2 * alpha_2) + kernel)))));
}

fn brdf_terms(s_3: Surface) -> Brdf {
    var b_1: Brdf;

    b_1 = Brdf();
    b_1.specular_color = mix(vec3(0.04f), s_3.albedo, vec3(s_3.metallic));
    b_1.one_minus_reflectivity = ((1f - 0.04f) * (1f - s_3.metallic));
    let _e24 = b_1.one_minus_reflectivity;
    b_1.diffuse_color = (s_3.albedo * _e24);
    b_1.perceptual_roughness = (1f - s_3.smoothness);
    let _e33 = b_1.perceptual_roughness;
    let _e35 = b_1.perceptual_roughness;
    b_1.roughness = max((_e33 * _e35), 0.002f);
    b_1.nv = abs(dot(s_3.normal, s_3.view));
    let _e46 = b_1;
    return _e46;
}

fn safe_normalize(v_3: vec3<f32>) -> vec3<f32> {
    return (v_3 * inverseSqrt(max(0.001f, dot(v_3, v_3))));
}

fn pow5_(x_2: f32) -> f32 {
    let x2_ = (x_2 * x_2);
    return ((x2_ * x2_) * x_2);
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
    let d_1 = ((((nh * a2_) - nh) * nh) + 1f);
    return (((1f / 3.1415927f) * a2_) / ((d_1 * d_1) + 0.0000001f));
}

fn fresnel_schlick(f0_: vec3<f32>, cos_theta: f32) -> vec3<f32> {
    let _e8 = pow5_((1f - cos_theta));
    return (f0_ + ((vec3(1f) - f0_) * _e8));
}

fn fresnel(s_4: Surface, b_2: Brdf, lh_1: f32) -> vec3<f32> {
    let _e3 = fresnel_schlick(b_2.specular_color, lh_1);
    return _e3;
}

fn specular(s_5: Surface, b_3: Brdf, l: Light) -> vec3<f32> {
    var specular_term: f32;

    let _e5 = safe_normalize((l.direction + s_5.view));
    let nl_2 = saturate(dot(s_5.normal, l.direction));
    let nh_1 = saturate(dot(s_5.normal, _e5));
    let lh_2 = saturate(dot(l.direction, _e5));
    let _e24 = smith_joint_ggx_visibility(nl_2, b_3.nv, b_3.roughness);
    let _e27 = ggx_term(nh_1, b_3.roughness);
    specular_term = max(0f, (((_e24 * _e27) * 3.1415927f) * nl_2));
    if !(any((b_3.specular_color != vec3(0f)))) {
        specular_term = 0f;
    }
    let _e43 = specular_term;
    let _e49 = fresnel(s_5, b_3, lh_2);
    return ((_e43 * l.color) * _e49);
}

fn lighting(s_6: Surface, b_4: Brdf, l_1: Light) -> vec3<f32> {
    var highlight: vec3<f32>;

    highlight = vec3(0f);
    let _e3 = highlight;
    return _e3;
}

fn direct(s_7: Surface, b_5: Brdf, l_2: Light) -> vec3<f32> {
    let _e5 = safe_normalize((l_2.direction + s_7.view));
    let nl_3 = saturate(dot(s_7.normal, l_2.direction));
    let lh_3 = saturate(dot(l_2.direction, _e5));
    let _e20 = disney_diffuse(b_5.nv, nl_3, lh_3, b_5.perceptual_roughness);
    let diffuse_term = (_e20 * nl_3);
    let _e31 = specular(s_7, b_5, l_2);
    let _e36 = lighting(s_7, b_5, l_2);
    return ((((b_5.diffuse_color * l_2.color) * diffuse_term) + _e31) + _e36);
}

fn point_attenuation(dist: f32, range: f32) -> f32 {
    let x_4 = (dist / max(range, 0.0001f));
    let w = saturate((1f - (((x_4 * x_4) * x_4) * x_4)));
    return ((w * w) / ((dist * dist) + 1f));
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

fn equirect_uv(d: vec3<f32>) -> vec2<f32> {
    let u = ((atan2(d.x, -(d.z)) / (2f * 3.1415927f)) + 0.5f);
    let v_4 = (acos(clamp(d.y, -(1f), 1f)) / 3.1415927f);
    return vec2<f32>(u, v_4);
}

fn environment_radiance(dir: vec3<f32>, perceptual_roughness_1: f32) -> vec3<f32> {
    let r = (perceptual_roughness_1 * (1.7f - (0.7f * perceptual_roughness_1)));
    let _e11 = frame.environment_mips;
    let mip = min((r * 6f), max((_e11 - 1f), 0f));
    let _e20 = equirect_uv(dir);
    let _e21 = textureSampleLevel(environment, environment_sampler, _e20, mip);
    let _e25 = frame.environment_intensity;
    return (_e21.xyz * _e25);
}

fn fresnel_lerp(f0_1: vec3<f32>, f90_: vec3<f32>, cos_theta_1: f32) -> vec3<f32> {
    let _e5 = pow5_((1f - cos_theta_1));
    return mix(f0_1, f90_, vec3(_e5));
}

fn ambient_fresnel(s_8: Surface, b_6: Brdf, grazing: f32) -> vec3<f32> {
    let _e6 = fresnel_lerp(b_6.specular_color, vec3(grazing), b_6.nv);
    return _e6;
}

fn indirect(s_9: Surface, b_7: Brdf) -> vec3<f32> {
    let _e2 = frame.ambient;
    let _e5 = shade_sh9_(s_9.normal);
    let gi_diffuse = ((_e2 + _e5) * s_9.occlusion);
    let r_1 = reflect(-(s_9.view), s_9.normal);
    let _e18 = environment_radiance(r_1, b_7.perceptual_roughness);
    let gi_specular = (_e18 * s_9.occlusion);
    let surface_reduction = (1f / ((b_7.roughness * b_7.roughness) + 1f));
    let grazing_2 = saturate((s_9.smoothness + (1f - b_7.one_minus_reflectivity)));
    let _e45 = ambient_fresnel(s_9, b_7, grazing_2);
    return ((b_7.diffuse_color * gi_diffuse) + ((surface_reduction * gi_specular) * _e45));
}

fn shade(s_10: Surface) -> vec4<f32> {
    var color: vec3<f32>;
    var i: i32;
    var alpha_1: f32;

    let _e1 = brdf_terms(s_10);
    let _e6 = frame.main_light_direction;
    let _e9 = frame.main_light_color;
    let _e11 = direct(s_10, _e1, Light(_e6, _e9));
    color = _e11;
    i = 0i;
    loop {
        let _e14 = i;
        if (_e14 < 4i) {
        } else {
            break;
        }
        let _e17 = i;
        let _e21 = frame.point_light_count;
        if (u32(_e17) < _e21) {
            let _e25 = i;
            let _e28 = frame.point_lights[_e25].position;
            let to_light = (_e28 - s_10.position);
            let dist_1 = length(to_light);
            let _e35 = i;
            let _e38 = frame.point_lights[_e35].range;
            let _e39 = point_attenuation(dist_1, _e38);
            let _e47 = i;
            let _e50 = frame.point_lights[_e47].color;
            let _e53 = direct(s_10, _e1, Light((to_light / vec3(max(dist_1, 0.0001f))), (_e50 * _e39)));
            let _e54 = color;
            color = (_e54 + _e53);
        }
        continuing {
            let _e56 = i;
            i = (_e56 + 1i);
        }
    }
    let _e60 = indirect(s_10, _e1);
    let _e61 = color;
    color = (_e61 + _e60);
    let _e65 = color;
    color = (_e65 + s_10.emission);
    alpha_1 = 1f;
    alpha_1 = s_10.alpha;
    let _e71 = color;
    let _e72 = alpha_1;
    return vec4<f32>(_e71, _e72);
}

fn fragment_main(input_4: Varyings) -> vec4<f32> {
    var s_11: Surface;
    var kernel_1: f32;

    let _e2 = standard_surface(input_4);
    s_11 = _e2;
    kernel_1 = 0f;
    let _e7 = material.specular_aa;
    if (_e7 > 0f) {
        let _e11 = s_11.normal;
        let _e12 = specular_aa_kernel(_e11);
        kernel_1 = _e12;
    }
    surface((&s_11));
    let _e13 = kernel_1;
    if (_e13 > 0f) {
        let _e18 = s_11.smoothness;
        let _e19 = kernel_1;
        let _e20 = widened_smoothness(_e18, _e19);
        s_11.smoothness = _e20;
    }
    let _e21 = s_11;
    let _e22 = shade(_e21);
    let _e25 = frame.debug_output;
    if (_e25 == 1u) {
        return vec4<f32>(vec3(_e22.w), 1f);
    }
    let _e34 = frame.debug_output;
    if (_e34 == 2u) {
        let _e38 = s_11.albedo;
        return vec4<f32>(_e38, 1f);
    }
    let _e43 = frame.debug_output;
    if (_e43 == 3u) {
        let _e47 = s_11.normal;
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
