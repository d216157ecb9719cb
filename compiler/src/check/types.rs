//! Type expressions: built-in types and declared structs.

use super::*;

impl<'m> Checker<'m> {
    /// Built-in type names: scalars, vectors, matrices, arrays, textures.
    pub(super) fn builtin_type(&self, name: &str, args: &[ast::TypeArg]) -> Option<Result<Ty, String>> {
        let scalar = |n: &str| match n {
            "f32" => Some(Scalar::F32),
            "i32" => Some(Scalar::I32),
            "u32" => Some(Scalar::U32),
            "bool" => Some(Scalar::Bool),
            _ => None,
        };
        if let Some(s) = scalar(name) {
            return Some(if args.is_empty() {
                Ok(Ty::Scalar(s))
            } else {
                Err(format!("`{name}` takes no type arguments"))
            });
        }
        let bytes = name.as_bytes();
        // vecN, vecN<T>, vecNf / vecNi / vecNu
        if name.len() >= 4 && name.starts_with("vec") && (b'2'..=b'4').contains(&bytes[3]) {
            let n = bytes[3] - b'0';
            let suffix = &name[4..];
            let s = match (suffix, args) {
                ("", []) | ("f", []) => Ok(Scalar::F32),
                ("i", []) => Ok(Scalar::I32),
                ("u", []) => Ok(Scalar::U32),
                ("", [ast::TypeArg::Type(t)]) if t.args.is_empty() => {
                    scalar(&t.name.name).ok_or(format!("`{}` is not a scalar type", t.name.name))
                }
                _ if !["", "f", "i", "u"].contains(&suffix) => return None,
                _ => Err("expected `vecN` or `vecN<f32|i32|u32|bool>`".into()),
            };
            return Some(s.map(|s| Ty::Vector(n, s)));
        }
        // matCxR, matCxRf, matCxR<f32>, matN
        if let Some(rest) = name.strip_prefix("mat") {
            let rest = rest.strip_suffix('f').unwrap_or(rest);
            let dims: Option<(u8, u8)> = match rest.as_bytes() {
                [c, b'x', r] => Some((c.wrapping_sub(b'0'), r.wrapping_sub(b'0'))),
                [n] => Some((n.wrapping_sub(b'0'), n.wrapping_sub(b'0'))),
                _ => None,
            };
            let (c, r) = dims?;
            if !(2..=4).contains(&c) || !(2..=4).contains(&r) {
                return None;
            }
            let ok = match args {
                [] => true,
                [ast::TypeArg::Type(t)] => t.name.name == "f32",
                _ => false,
            };
            return Some(if ok { Ok(Ty::Matrix(c, r)) } else { Err("matrices hold f32".into()) });
        }
        match name {
            "array" => Some(match args {
                [ast::TypeArg::Type(t), ast::TypeArg::Int(n, _)] if *n >= 1 && *n <= 1024 => {
                    match self.resolve_type_quiet(t) {
                        Ok(Ty::Array(..)) => Err("arrays of arrays are not supported: GLSL ES 3.00 (WebGL2), one of \
                                                  weft's targets, cannot declare them; use one array of N*M elements"
                            .into()),
                        inner => inner.map(|i| Ty::Array(Box::new(i), *n as u32)),
                    }
                }
                _ => Err("expected `array<T, N>` with 1 <= N <= 1024".into()),
            }),
            "texture_2d" => Some(Ok(Ty::Texture2d)),
            "texture_cube" => Some(Ok(Ty::TextureCube)),
            _ => None,
        }
    }

    pub(super) fn resolve_type_quiet(&self, t: &ast::TypeExpr) -> Result<Ty, String> {
        if let Some(r) = self.builtin_type(&t.name.name, &t.args) {
            return r;
        }
        match self.struct_index.get(&self.key(&t.name.name)).copied() {
            Some(id) if t.args.is_empty() => Ok(Ty::Struct(id)),
            Some(_) => Err(format!("struct `{}` takes no type arguments", t.name.name)),
            None => Err(format!("unknown type `{}`", t.name.name)),
        }
    }

    pub(super) fn resolve_type(&mut self, t: &ast::TypeExpr) -> Ty {
        match self.resolve_type_quiet(t) {
            Ok(ty) => ty,
            Err(msg) => {
                let known: Vec<String> = ["f32", "i32", "u32", "bool", "vec2", "vec3", "vec4", "mat3x3", "mat4x4"]
                    .iter()
                    .map(|s| s.to_string())
                    .chain(self.visible_names().into_iter().filter(|n| self.struct_index.contains_key(&self.key(n))))
                    .collect();
                if self.silenced(&t.name.name) {
                    return Ty::Error;
                }
                if let Some(d) = self.unknown_qualifier(&t.name.name, t.name.span) {
                    self.err(d);
                    return Ty::Error;
                }
                let d = Diagnostic::error(Code::UnknownType, msg).at(t.span, "not a type");
                let d = suggest(d, &t.name.name, known.iter().map(String::as_str), "type");
                self.err(d);
                Ty::Error
            }
        }
    }
}
