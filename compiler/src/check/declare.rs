//! Declarations: structs, constants and functions (with overrides of inherited hooks),
//! the stage functions' signatures and the engine's vertex inputs.

use super::*;

impl<'m> Checker<'m> {
    /// Declares `items`, each in its namespace: structs and consts in order, then function
    /// signatures (a signature may name a struct declared after it).
    pub(super) fn declare(&mut self, items: &[(names::Ns, &'m ast::Item)]) {
        for &(ns, item) in items {
            self.ns = ns;
            match item {
                ast::Item::Struct(s) => self.declare_struct(s),
                ast::Item::Const(c) => self.declare_const(c),
                ast::Item::Fn(_) | ast::Item::Import(_) => {}
            }
        }
        for &(ns, item) in items {
            if let ast::Item::Fn(f) = item {
                self.ns = ns;
                self.declare_fn(f);
            }
        }
        self.ns = names::Ns::Material;
    }

    /// A `VertexInput` field must be one the engine provides: a vertex attribute of the
    /// engine interface with its type, or the `instance` / `vertex_index` built-in (u32).
    pub(super) fn check_vertex_input_field(&mut self, f: &ast::Ident, t: &ast::TypeExpr, ty: &Ty) {
        if ty.is_error() {
            return;
        }
        let attribute = weft_interface::VERTEX_ATTRIBUTES.iter().find(|(n, ..)| *n == f.name);
        let want = match (f.name.as_str(), attribute) {
            ("instance" | "vertex_index", _) => Ty::Scalar(Scalar::U32),
            (_, Some((_, _, format, ..))) => Ty::Vector(format.components() as _, Scalar::F32),
            (other, None) => {
                let known: Vec<&str> = weft_interface::VERTEX_ATTRIBUTES
                    .iter()
                    .map(|(n, ..)| *n)
                    .chain(["instance", "vertex_index"])
                    .collect();
                let d = Diagnostic::error(
                    Code::UnknownVertexInput,
                    format!("the engine provides no vertex input `{other}`"),
                )
                .at(f.span, "not a vertex attribute or built-in");
                self.err(suggest(d, other, known.iter().copied(), "field"));
                return;
            }
        };
        if *ty != want {
            self.err(
                Diagnostic::error(Code::VertexInputType, format!("vertex input `{}` has the wrong type", f.name))
                    .at(t.span, format!("the engine provides `{}` as `{}`", f.name, self.ty_name(&want))),
            );
        }
    }

    /// Levels of structs and arrays in `ty` (0 for a scalar or vector).
    pub(super) fn type_depth(&self, ty: &Ty) -> usize {
        match ty {
            Ty::Struct(id) => self.struct_depths.get(*id).copied().unwrap_or(0),
            Ty::Array(inner, _) => 1 + self.type_depth(inner),
            _ => 0,
        }
    }

    pub(super) fn declare_struct(&mut self, s: &ast::StructDecl) {
        let name = &s.name.name;
        match self.import_clash(&s.name, &s.origin.material) {
            names::Clash::DefinedTwice => return,
            names::Clash::Overrides(_) => self.drop_import(&s.name.name),
            names::Clash::None => {}
        }
        let key = self.key(name);
        if let Some(prev) = self.struct_spans.get(&key).copied() {
            self.err(
                Diagnostic::error(Code::DefinedTwice, format!("struct `{name}` is defined twice"))
                    .at(s.name.span, "redefined here")
                    .also(prev, "first defined here"),
            );
            return;
        }
        if self.builtin_type(name, &[]).is_some() {
            self.err(
                Diagnostic::error(Code::ReservedName, format!("`{name}` is a built-in type"))
                    .at(s.name.span, "choose another name"),
            );
            return;
        }
        let mut fields: Vec<(String, Ty)> = Vec::new();
        for (f, t) in &s.fields {
            if fields.iter().any(|(n, _)| *n == f.name) {
                self.err(
                    Diagnostic::error(Code::DefinedTwice, format!("field `{}` is declared twice", f.name))
                        .at(f.span, "duplicate field"),
                );
                continue;
            }
            let ty = self.resolve_type(t);
            if matches!(ty, Ty::Texture2d | Ty::TextureCube) {
                self.err(
                    Diagnostic::error(Code::InvalidStruct, "a struct cannot hold a texture")
                        .at(t.span, "not allowed here"),
                );
            }
            if name == "VertexInput" {
                self.check_vertex_input_field(f, t, &ty);
            }
            fields.push((f.name.clone(), ty));
        }
        if fields.is_empty() {
            self.err(
                Diagnostic::error(Code::InvalidStruct, format!("struct `{name}` has no fields"))
                    .at(s.name.span, "add at least one field"),
            );
        }
        let deepest_field = fields.iter().map(|(_, t)| self.type_depth(t)).max().unwrap_or(0);
        let depth = 1 + deepest_field;
        // Reported where the limit is crossed, not again by every struct that holds this one.
        if depth > MAX_STRUCT_NESTING && deepest_field <= MAX_STRUCT_NESTING {
            self.err(
                Diagnostic::error(Code::NestedTooDeep, format!("struct `{name}` nests too deeply"))
                    .at(s.name.span, format!("more than {MAX_STRUCT_NESTING} levels of structs and arrays")),
            );
        }
        self.struct_spans.insert(key.clone(), s.name.span);
        self.struct_index.insert(key, self.structs.len());
        self.struct_depths.push(depth);
        let module = self.in_module().is_some();
        self.structs.push(StructDef { name: name.clone(), fields, span: s.span, module });
    }

    pub(super) fn declare_const(&mut self, c: &ast::ConstDecl) {
        match self.import_clash(&c.name, &c.origin.material) {
            names::Clash::DefinedTwice => return,
            names::Clash::Overrides(_) => self.drop_import(&c.name.name),
            names::Clash::None => {}
        }
        let key = self.key(&c.name.name);
        if let Some((_, prev)) = self.consts.get(&key) {
            let prev = *prev;
            self.err(
                Diagnostic::error(Code::DefinedTwice, format!("constant `{}` is defined twice", c.name.name))
                    .at(c.name.span, "redefined here")
                    .also(prev, "first defined here"),
            );
            return;
        }
        let mut scope = Scope::default();
        let mut e = self.expr(&c.value, &mut scope);
        if let Some(t) = &c.ty {
            let want = self.resolve_type(t);
            e = self.coerce(e, &want, "the declared type");
        } else {
            e = self.concretize(e);
        }
        match const_eval(&e) {
            Some(v) => {
                self.consts.insert(key, (v, c.name.span));
            }
            None if e.ty.is_error() => {}
            None => self.err(
                Diagnostic::error(Code::NotConstant, format!("`{}` is not a constant scalar", c.name.name))
                    .at(c.value.span, "expected literals, other constants and arithmetic"),
            ),
        }
    }

    pub(super) fn declare_fn(&mut self, f: &'m ast::FnDecl) {
        let name = f.name.name.clone();
        if builtins::is_builtin(&name) || self.builtin_type(&name, &[]).is_some() {
            self.err(
                Diagnostic::error(Code::ReservedName, format!("`{name}` is a built-in name"))
                    .at(f.name.span, "choose another name"),
            );
            return;
        }
        if let Some(module) = self.in_module() {
            if names::MATERIAL_ONLY_FUNCTIONS.contains(&name.as_str()) {
                let d = Diagnostic::error(
                    Code::ModuleContent,
                    format!("module `{module}` defines `{name}`, a material's hook"),
                )
                .at(f.name.span, "hooks and stage functions belong to a material")
                .note(format!(
                    "help: rename it (a material's `{name}` can call it), or move it into the material's `[code]`"
                ));
                self.err(d);
                return;
            }
        }
        let overridden = match self.import_clash(&f.name, &f.origin.material) {
            names::Clash::DefinedTwice => return,
            names::Clash::Overrides(k) => Some(k),
            names::Clash::None => None,
        };
        let params: Vec<FnParam> = f
            .params
            .iter()
            .map(|p| {
                let ty = self.resolve_type(&p.ty);
                FnParam { name: p.name.name.clone(), ty, inout: p.inout }
            })
            .collect();
        for (i, p) in f.params.iter().enumerate() {
            if f.params[..i].iter().any(|q| q.name.name == p.name.name) {
                self.err(
                    Diagnostic::error(Code::DefinedTwice, format!("parameter `{}` is declared twice", p.name.name))
                        .at(p.name.span, "duplicate"),
                );
            }
            if matches!(params[i].ty, Ty::Texture2d | Ty::TextureCube) {
                self.err(
                    Diagnostic::error(Code::TextureArgument, "textures cannot be passed to functions")
                        .at(p.ty.span, "sample it where it is named"),
                );
            }
        }
        let ret = f.ret.as_ref().map(|t| self.resolve_type(t)).unwrap_or(Ty::Void);
        let func = Function {
            name: name.clone(),
            name_span: f.name.span,
            params,
            ret,
            locals: Vec::new(),
            body: Vec::new(),
            span: f.span,
            origin: f.origin.clone(),
        };
        let entry = FnEntry { func, decl_span: f.name.span, calls: Vec::new(), flow: Flow::default(), ns: self.ns };
        // A child's definition of a name its parent imported overrides the module's function
        // in the material's namespace: the signature must match as for any override.
        if let Some(k) = overridden {
            if let Some(i) = self.fn_index.get(&k).copied() {
                if !self.may_override(i, f, &entry.func) {
                    return;
                }
            }
            self.drop_import(&name);
        }
        let key = self.key(&name);
        let idx = match self.fn_index.get(&key).copied() {
            Some(i) => {
                if !self.may_override(i, f, &entry.func) {
                    return;
                }
                self.fns[i] = entry;
                i
            }
            None => {
                self.fns.push(entry);
                self.fn_index.insert(key, self.fns.len() - 1);
                self.fns.len() - 1
            }
        };
        self.pending.retain(|(i, _)| *i != idx);
        self.pending.push((idx, f));
    }

    /// Whether `func` (declared by `f`) may replace function `i`: an inherited hook of the
    /// same signature; a second definition in one material, or another signature, is an error.
    fn may_override(&mut self, i: usize, f: &ast::FnDecl, func: &Function) -> bool {
        let name = &func.name;
        let prev = &self.fns[i];
        let prev_span = prev.decl_span;
        if prev.func.origin.material == f.origin.material {
            self.err(
                Diagnostic::error(Code::DefinedTwice, format!("function `{name}` is defined twice"))
                    .at(f.name.span, "redefined here")
                    .also(prev_span, "first defined here"),
            );
            return false;
        }
        let same = prev.func.ret == func.ret
            && prev.func.params.len() == func.params.len()
            && prev.func.params.iter().zip(&func.params).all(|(a, b)| a.ty == b.ty && a.inout == b.inout);
        if !same {
            let want = self.signature(&prev.func);
            self.err(
                Diagnostic::error(
                    Code::HookSignature,
                    format!("`{name}` overrides an inherited function with a different signature"),
                )
                .at(f.name.span, format!("expected `{want}`"))
                .also(prev_span, "inherited definition"),
            );
            return false;
        }
        true
    }

    pub(super) fn signature(&self, f: &Function) -> String {
        let params: Vec<String> = f
            .params
            .iter()
            .map(|p| format!("{}: {}{}", p.name, if p.inout { "inout " } else { "" }, self.ty_name(&p.ty)))
            .collect();
        match &f.ret {
            Ty::Void => format!("fn {}({})", f.name, params.join(", ")),
            r => format!("fn {}({}) -> {}", f.name, params.join(", "), self.ty_name(r)),
        }
    }

    pub(super) fn check_entry(&mut self, name: &str, input: &str, output: &str, m: &Material) {
        match self.fn_index.get(name) {
            None => self.err(
                Diagnostic::error(
                    Code::MissingStageFunction,
                    format!("material `{}` has no `{name}` function", m.name),
                )
                .at(m.name_span, "declared here")
                .note(
                    "help: `extends = \"weft:standard\"` (or a material that extends it) provides the stage functions",
                ),
            ),
            Some(&i) => {
                let f = &self.fns[i].func;
                let ok = f.params.len() == 1
                    && !f.params[0].inout
                    && self.ty_name(&f.params[0].ty) == input
                    && self.ty_name(&f.ret) == output;
                if !ok {
                    let span = self.fns[i].decl_span;
                    self.err(
                        Diagnostic::error(Code::HookSignature, format!("`{name}` has the wrong signature"))
                            .at(span, format!("expected `fn {name}(input: {input}) -> {output}`")),
                    );
                }
            }
        }
    }
}
