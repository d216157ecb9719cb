//! The binding ABI, the compiler's side. Its data is the interface crate's
//! ([`weft_interface`]: group numbers, entry points, the texture binding rule, vertex
//! attributes), one definition for the compiler and every engine. This module adds what the
//! compiler derives from it: every resource's slot in each target ([`TextureSlot`],
//! [`texture_unit_of`], [`hlsl_register`]), the naga types of DSL types, and the byte layouts
//! of the material block and the engine structs, as pure functions of the material or the
//! program. Lowering declares with it, emit binds with it, reflection publishes it.

use crate::check::typed::{Program, Scalar, StructDef, Ty};
use crate::ir::{IrError, ModuleBuilder, StructLayout};
use crate::material::{FeatureMode, Material, ParamType};
use naga::{Binding, Handle, ResourceBinding};

pub use weft_interface::{
    feature_member, texture_binding, texture_unit, ENVIRONMENT_BINDING, ENVIRONMENT_SAMPLER_BINDING, FS_ENTRY,
    GROUP_DRAW, GROUP_FRAME, GROUP_MATERIAL, UNIFORM_BINDING, VERTEX_ATTRIBUTES, VS_ENTRY,
};
/// HLSL register, in each group's space, of the index buffer naga's sampler heap reads.
pub const HLSL_SAMPLER_INDEX_REGISTER: u32 = 64;

/// Where material texture `index` is bound in every target.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TextureSlot {
    pub index: usize,
    /// WebGPU/Vulkan binding of the texture in [`GROUP_MATERIAL`].
    pub binding: u32,
    /// Binding of its sampler in [`GROUP_MATERIAL`] (the next one).
    pub sampler_binding: u32,
    /// GL texture unit, also the MSL texture and sampler slot (unit 0 is the environment).
    pub unit: u32,
    /// HLSL `t` register (space 1).
    pub hlsl_texture: u32,
    /// HLSL sampler register: the index into group 1's sampler index buffer.
    pub hlsl_sampler: u32,
}

impl TextureSlot {
    pub fn of(index: usize) -> TextureSlot {
        let binding = texture_binding(index);
        let sampler_binding = binding + 1;
        TextureSlot {
            index,
            binding,
            sampler_binding,
            unit: texture_unit(index),
            hlsl_texture: binding,
            hlsl_sampler: sampler_binding / 2,
        }
    }

    /// The material texture a texture or sampler binding of [`GROUP_MATERIAL`] belongs to
    /// (`None` for the uniform block).
    pub fn owning(binding: u32) -> Option<usize> {
        binding.checked_sub(1).map(|b| b as usize / 2)
    }
}

/// The GL texture unit (and MSL slot) of a texture or sampler binding: material texture `i`
/// has unit `1 + i`, the environment map unit 0, the same in every variant.
pub fn texture_unit_of(rb: ResourceBinding) -> u32 {
    match (rb.group, TextureSlot::owning(rb.binding)) {
        (GROUP_MATERIAL, Some(i)) => TextureSlot::of(i).unit,
        _ => 0,
    }
}

/// The HLSL register of a binding in its group's space: a texture's `t` register is its
/// binding; a sampler's register is its index into the group's sampler index buffer
/// (naga's DX12 sampler heap); uniform blocks are `b0`.
pub fn hlsl_register(rb: ResourceBinding, kind: ResourceKind) -> u32 {
    match kind {
        ResourceKind::Sampler => rb.binding / 2,
        ResourceKind::Texture => rb.binding,
        ResourceKind::Uniform => 0,
    }
}

/// What a binding holds, as far as slot numbering cares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ResourceKind {
    Uniform,
    Texture,
    Sampler,
}

/// One member of the material's uniform block.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BlockMember {
    Param(ParamType),
    /// A dynamic feature's value index, u32.
    Feature,
}

/// The member list of the material's uniform block: every param, then one u32 per dynamic
/// feature (`feature_NAME`, holding the value index). The same in every variant.
pub fn material_block_members(m: &Material) -> Vec<(String, BlockMember)> {
    let mut out: Vec<(String, BlockMember)> =
        m.params.iter().map(|p| (p.name.clone(), BlockMember::Param(p.ty))).collect();
    for f in &m.features {
        if f.mode == FeatureMode::Dynamic {
            out.push((feature_member(&f.name), BlockMember::Feature));
        }
    }
    out
}

/// Declares the material block struct `MaterialParams` in `mb` (`None`: the material has no
/// params and no dynamic features). WGSL's natural layout, the same in every variant.
pub fn declare_material_block(
    mb: &mut ModuleBuilder,
    m: &Material,
) -> Result<Option<(Handle<naga::Type>, StructLayout)>, IrError> {
    let members = material_block_members(m);
    if members.is_empty() {
        return Ok(None);
    }
    let mut fields = Vec::new();
    for (name, kind) in members {
        let ty = match kind {
            BlockMember::Param(ParamType::F32) => mb.scalar(naga::Scalar::F32),
            BlockMember::Param(ParamType::Vec2) => mb.vector(2, naga::Scalar::F32),
            BlockMember::Param(ParamType::Vec3) => mb.vector(3, naga::Scalar::F32),
            BlockMember::Param(ParamType::Vec4 | ParamType::Color) => mb.vector(4, naga::Scalar::F32),
            BlockMember::Param(ParamType::I32) => mb.scalar(naga::Scalar::I32),
            BlockMember::Param(ParamType::U32 | ParamType::Bool) | BlockMember::Feature => mb.scalar(naga::Scalar::U32),
        };
        fields.push((name, ty, None));
    }
    mb.struct_type("MaterialParams", &fields).map(Some)
}

/// The byte layout of the material block (`None` when it has no members).
pub fn material_block_layout(m: &Material) -> Option<StructLayout> {
    declare_material_block(&mut ModuleBuilder::new(), m).ok().flatten().map(|(_, l)| l)
}

/// The byte layout of program struct `name` as a uniform buffer holds it (the engine
/// structs `FrameUniforms` and `DrawUniforms`).
pub fn struct_layout(program: &Program, name: &str) -> Option<StructLayout> {
    let id = program.struct_id(name)?;
    let mut mb = ModuleBuilder::new();
    let h = declare_type(&mut mb, program, &Ty::Struct(id), &|_, _| Ok(None)).ok()?;
    mb.struct_layout(h)
}

/// How the fields of a struct are bound when it is an entry point's input or output:
/// `(struct, field index) -> binding`.
pub type FieldBinding<'a> = dyn Fn(&StructDef, usize) -> Result<Option<Binding>, IrError> + 'a;

/// Declares DSL type `ty` in `mb` (WGSL's layout; struct fields bound by `binding`).
pub fn declare_type(
    mb: &mut ModuleBuilder,
    program: &Program,
    ty: &Ty,
    binding: &FieldBinding,
) -> Result<Handle<naga::Type>, IrError> {
    Ok(match ty {
        Ty::Scalar(s) => mb.scalar(naga_scalar(*s)),
        Ty::Vector(n, s) => mb.vector(*n, naga_scalar(*s)),
        Ty::Matrix(c, r) => mb.matrix(*c, *r),
        Ty::Array(inner, n) => {
            let base = declare_type(mb, program, inner, binding)?;
            mb.array(base, *n)?
        }
        Ty::Struct(id) => {
            let def = &program.structs[*id];
            let mut members = Vec::new();
            for (i, (name, fty)) in def.fields.iter().enumerate() {
                let h = declare_type(mb, program, fty, binding)?;
                members.push((name.clone(), h, binding(def, i)?));
            }
            mb.struct_type(&def.name, &members)?.0
        }
        Ty::Texture2d => mb.texture(false),
        Ty::TextureCube => mb.texture(true),
        other => return Err(IrError::NoNagaForm(format!("{other:?}"))),
    })
}

/// The naga scalar of a DSL scalar.
pub fn naga_scalar(s: Scalar) -> naga::Scalar {
    match s {
        Scalar::F32 => naga::Scalar::F32,
        Scalar::I32 => naga::Scalar::I32,
        Scalar::U32 => naga::Scalar::U32,
        Scalar::Bool => naga::Scalar::BOOL,
    }
}

/// The bindings of the entry points' IO structs: `VertexInput` fields are the engine's vertex
/// attributes (or the instance and vertex index), `Varyings` fields are locations in order
/// (`clip_position` is the position; integers are flat), every other struct is unbound.
pub fn io_binding(def: &StructDef, field: usize) -> Result<Option<Binding>, IrError> {
    let (name, fty) = &def.fields[field];
    let location = |location: u32, flat: bool| Binding::Location {
        location,
        interpolation: Some(if flat { naga::Interpolation::Flat } else { naga::Interpolation::Perspective }),
        sampling: Some(if flat { naga::Sampling::Either } else { naga::Sampling::Center }),
        blend_src: None,
        per_primitive: false,
    };
    Ok(match def.name.as_str() {
        "VertexInput" => Some(match name.as_str() {
            "instance" => Binding::BuiltIn(naga::BuiltIn::InstanceIndex),
            "vertex_index" => Binding::BuiltIn(naga::BuiltIn::VertexIndex),
            other => {
                let loc = VERTEX_ATTRIBUTES
                    .iter()
                    .find(|(n, ..)| *n == other)
                    .map(|(_, l, ..)| *l)
                    .ok_or_else(|| IrError::UnknownAttribute(other.to_string()))?;
                Binding::Location {
                    location: loc,
                    interpolation: None,
                    sampling: None,
                    blend_src: None,
                    per_primitive: false,
                }
            }
        }),
        "Varyings" if name == "clip_position" => Some(Binding::BuiltIn(naga::BuiltIn::Position { invariant: false })),
        "Varyings" => {
            let before = def.fields[..field].iter().filter(|(n, _)| n != "clip_position").count() as u32;
            Some(location(before, fty.scalar().is_some_and(|s| s.is_integer())))
        }
        _ => None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn texture_slots_follow_the_interface_rule_in_every_target() {
        let t = TextureSlot::of(2);
        assert_eq!((t.binding, t.sampler_binding, t.unit), (5, 6, 3));
        assert_eq!((t.hlsl_texture, t.hlsl_sampler), (5, 3));
        assert_eq!(TextureSlot::owning(t.binding), Some(2));
        assert_eq!(TextureSlot::owning(t.sampler_binding), Some(2));
        assert_eq!(TextureSlot::owning(UNIFORM_BINDING), None);
        let rb = |group, binding| ResourceBinding { group, binding };
        assert_eq!(texture_unit_of(rb(GROUP_MATERIAL, 6)), 3);
        assert_eq!(texture_unit_of(rb(GROUP_FRAME, ENVIRONMENT_SAMPLER_BINDING)), 0);
        assert_eq!(hlsl_register(rb(GROUP_MATERIAL, 6), ResourceKind::Sampler), t.hlsl_sampler);
        assert_eq!(hlsl_register(rb(GROUP_FRAME, ENVIRONMENT_SAMPLER_BINDING), ResourceKind::Sampler), 1);
    }
}
