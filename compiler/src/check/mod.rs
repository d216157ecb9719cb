//! The checker: parses every `[code]` chunk of a material, resolves names (locals,
//! parameters, textures, features, functions, structs, builtins), types every expression
//! and reports all errors it finds, not only the first. Child materials override parent
//! functions by name; the signature must match.

pub(crate) mod builtins;
mod consts;
pub mod typed;

use crate::diag::{suggest, Code, Diagnostic, Span};
use crate::dsl::{self, ast};
use crate::material::{Material, ParamType, TextureDim};
use rustc_hash::FxHashMap as HashMap;
use typed::*;

/// DSL source of the engine interface: the structs of the `frame` and `draw` uniforms.
/// The runtime fills them using the offsets the manifest gives.
pub const PRELUDE: &str = include_str!("../../stdlib/prelude.weft");

/// Names of the vertex and fragment stage functions every complete material defines.
pub const VERTEX_MAIN: &str = "vertex_main";
pub const FRAGMENT_MAIN: &str = "fragment_main";

/// A checked material: its program plus the material it came from.
pub struct Checked {
    pub program: Program,
}

/// Checks the code of `material`, whose files are in `sources` (the prelude is added there
/// once; chunks already parsed for another material are reused).
pub fn check(material: &Material, sources: &mut crate::diag::SourceMap) -> Result<Checked, Vec<Diagnostic>> {
    let (program, diags) = check_partial(material, sources);
    if diags.iter().any(Diagnostic::is_error) {
        return Err(diags);
    }
    Ok(Checked { program })
}

/// [`check`] for tools that want what was understood despite errors (an editor's hover and
/// completion): the program as far as it checked (erroneous parts typed [`Ty::Error`], a
/// chunk that did not parse left out), and every diagnostic.
pub fn check_partial(material: &Material, sources: &mut crate::diag::SourceMap) -> (Program, Vec<Diagnostic>) {
    let prelude_file = sources.find("weft:prelude").unwrap_or_else(|| sources.add("weft:prelude", PRELUDE));
    let prelude_base = sources.base(prelude_file);
    // Parse: the prelude, then every chunk in chain order (parents first). A chunk parsed
    // for another material of this compilation is shared, not parsed or copied again.
    let mut parse_diags = Vec::new();
    let mut chunks: Vec<std::sync::Arc<Vec<ast::Item>>> = Vec::new();
    let prelude_origin = ast::Origin { material: "weft".into(), hook: "prelude".into() };
    let mut parse = |text: &str, base: u32, origin: &ast::Origin| {
        if let Some(cached) = sources.parsed.get(&base) {
            chunks.push(cached.clone());
            return;
        }
        match dsl::parse(text, base, origin) {
            Ok(i) => {
                let shared = std::sync::Arc::new(i);
                sources.parsed.insert(base, shared.clone());
                chunks.push(shared);
            }
            Err(d) => parse_diags.push(d),
        }
    };
    parse(PRELUDE, prelude_base, &prelude_origin);
    for chunk in &material.code {
        let origin = ast::Origin { material: chunk.material.clone(), hook: chunk.hook.clone() };
        parse(&chunk.text, chunk.base, &origin);
    }
    let items: Vec<&ast::Item> = chunks.iter().flat_map(|c| c.iter()).collect();
    let mut cx = Checker {
        m: material,
        diags: parse_diags,
        structs: Vec::new(),
        struct_spans: HashMap::default(),
        struct_depths: Vec::new(),
        consts: HashMap::default(),
        fns: Vec::new(),
        fn_index: HashMap::default(),
        pending: Vec::new(),
    };
    let parse_failed = !cx.diags.is_empty();
    cx.declare(&items);
    let bodies = std::mem::take(&mut cx.pending);
    for (idx, decl) in bodies {
        cx.check_fn(idx, decl);
    }
    cx.check_recursion();
    cx.check_uniformity();
    // A chunk that failed to parse may hold the stage functions: do not pile on.
    if !parse_failed {
        cx.check_entry(VERTEX_MAIN, "VertexInput", "Varyings", material);
        cx.check_entry(FRAGMENT_MAIN, "Varyings", "vec4<f32>", material);
    }
    (Program { structs: cx.structs, functions: cx.fns.into_iter().map(|f| f.func).collect() }, cx.diags)
}

/// Struct-in-struct (and array) levels allowed: the type walks of the checker, lowering and
/// naga's back ends recurse once per level, on threads with small stacks.
pub const MAX_STRUCT_NESTING: usize = 16;

struct FnEntry {
    func: Function,
    decl_span: Span,
    /// Functions this one calls (for recursion detection).
    calls: Vec<(usize, Span)>,
    /// Uniformity facts of the body (see [`Checker::check_uniformity`]).
    flow: Flow,
}

/// What the uniformity and stage analysis needs from one function body.
#[derive(Default)]
struct Flow {
    /// Implicit-derivative operations: (span, name, the non-uniform condition around it).
    derivatives: Vec<(Span, &'static str, Option<Span>)>,
    /// Calls: (callee, span, the non-uniform condition around it).
    calls: Vec<(usize, Span, Option<Span>)>,
    /// Fragment-only statements (`discard`).
    fragment_only: Vec<(Span, &'static str)>,
}

struct Checker<'m> {
    m: &'m Material,
    diags: Vec<Diagnostic>,
    structs: Vec<StructDef>,
    struct_spans: HashMap<String, Span>,
    /// How deeply each struct nests (a struct of scalars is 1), by struct id: every walk
    /// over types recurses that deep, so it is limited ([`MAX_STRUCT_NESTING`]).
    struct_depths: Vec<usize>,
    consts: HashMap<String, (Literal, Span)>,
    fns: Vec<FnEntry>,
    fn_index: HashMap<String, usize>,
    /// Bodies waiting to be checked once every signature is known.
    pending: Vec<(usize, &'m ast::FnDecl)>,
}

impl<'m> Checker<'m> {
    fn err(&mut self, d: Diagnostic) {
        self.diags.push(d);
    }

    pub(crate) fn ty_name(&self, ty: &Ty) -> String {
        typed::type_name(&self.structs, ty)
    }

    fn declare(&mut self, items: &[&'m ast::Item]) {
        // Structs and consts in order; then function signatures.
        for item in items.iter().copied() {
            match item {
                ast::Item::Struct(s) => self.declare_struct(s),
                ast::Item::Const(c) => self.declare_const(c),
                ast::Item::Fn(_) => {}
            }
        }
        for item in items.iter().copied() {
            if let ast::Item::Fn(f) = item {
                self.declare_fn(f);
            }
        }
    }

    /// A `VertexInput` field must be one the engine provides: a vertex attribute of the
    /// engine interface with its type, or the `instance` / `vertex_index` built-in (u32).
    fn check_vertex_input_field(&mut self, f: &ast::Ident, t: &ast::TypeExpr, ty: &Ty) {
        if ty.is_error() {
            return;
        }
        let attribute = crate::abi::VERTEX_ATTRIBUTES.iter().find(|(n, _, _)| *n == f.name);
        let want = match (f.name.as_str(), attribute) {
            ("instance" | "vertex_index", _) => Ty::Scalar(Scalar::U32),
            (_, Some((_, _, format))) => Ty::Vector(format.components() as _, Scalar::F32),
            (other, None) => {
                let known: Vec<&str> = crate::abi::VERTEX_ATTRIBUTES
                    .iter()
                    .map(|(n, _, _)| *n)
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
    fn type_depth(&self, ty: &Ty) -> usize {
        match ty {
            Ty::Struct(id) => self.struct_depths.get(*id).copied().unwrap_or(0),
            Ty::Array(inner, _) => 1 + self.type_depth(inner),
            _ => 0,
        }
    }

    fn declare_struct(&mut self, s: &ast::StructDecl) {
        let name = &s.name.name;
        if let Some(prev) = self.struct_spans.get(name).copied() {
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
        self.struct_spans.insert(name.clone(), s.name.span);
        self.struct_depths.push(depth);
        self.structs.push(StructDef { name: name.clone(), fields, span: s.span });
    }

    fn declare_const(&mut self, c: &ast::ConstDecl) {
        if let Some((_, prev)) = self.consts.get(&c.name.name) {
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
                self.consts.insert(c.name.name.clone(), (v, c.name.span));
            }
            None if e.ty.is_error() => {}
            None => self.err(
                Diagnostic::error(Code::NotConstant, format!("`{}` is not a constant scalar", c.name.name))
                    .at(c.value.span, "expected literals, other constants and arithmetic"),
            ),
        }
    }

    fn declare_fn(&mut self, f: &'m ast::FnDecl) {
        let name = f.name.name.clone();
        if builtins::is_builtin(&name) || self.builtin_type(&name, &[]).is_some() {
            self.err(
                Diagnostic::error(Code::ReservedName, format!("`{name}` is a built-in name"))
                    .at(f.name.span, "choose another name"),
            );
            return;
        }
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
            params,
            ret,
            locals: Vec::new(),
            body: Vec::new(),
            span: f.span,
            origin: f.origin.clone(),
        };
        let idx = match self.fn_index.get(&name).copied() {
            Some(i) => {
                let prev = &self.fns[i];
                if prev.func.origin.material == f.origin.material {
                    let prev_span = prev.decl_span;
                    self.err(
                        Diagnostic::error(Code::DefinedTwice, format!("function `{name}` is defined twice"))
                            .at(f.name.span, "redefined here")
                            .also(prev_span, "first defined here"),
                    );
                    return;
                }
                // An override of an inherited hook: same signature.
                let same = prev.func.ret == func.ret
                    && prev.func.params.len() == func.params.len()
                    && prev.func.params.iter().zip(&func.params).all(|(a, b)| a.ty == b.ty && a.inout == b.inout);
                if !same {
                    let want = self.signature(&prev.func);
                    let prev_span = prev.decl_span;
                    self.err(
                        Diagnostic::error(
                            Code::HookSignature,
                            format!("`{name}` overrides an inherited function with a different signature"),
                        )
                        .at(f.name.span, format!("expected `{want}`"))
                        .also(prev_span, "inherited definition"),
                    );
                    return;
                }
                self.fns[i] = FnEntry { func, decl_span: f.name.span, calls: Vec::new(), flow: Flow::default() };
                i
            }
            None => {
                self.fns.push(FnEntry { func, decl_span: f.name.span, calls: Vec::new(), flow: Flow::default() });
                self.fn_index.insert(name, self.fns.len() - 1);
                self.fns.len() - 1
            }
        };
        self.pending.retain(|(i, _)| *i != idx);
        self.pending.push((idx, f));
    }

    fn signature(&self, f: &Function) -> String {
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

    fn check_entry(&mut self, name: &str, input: &str, output: &str, m: &Material) {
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

    fn check_recursion(&mut self) {
        // Depth-first search for a cycle in the call graph.
        let n = self.fns.len();
        let mut state = vec![0u8; n];
        let mut found: Option<Vec<(usize, Span)>> = None;
        fn dfs(
            fns: &[FnEntry],
            v: usize,
            state: &mut [u8],
            stack: &mut Vec<(usize, Span)>,
            found: &mut Option<Vec<(usize, Span)>>,
        ) {
            state[v] = 1;
            for &(w, sp) in &fns[v].calls {
                if found.is_some() {
                    return;
                }
                stack.push((w, sp));
                if state[w] == 1 {
                    let start = stack.iter().position(|(x, _)| *x == w).unwrap_or(0);
                    *found = Some(stack[start..].to_vec());
                } else if state[w] == 0 {
                    dfs(fns, w, state, stack, found);
                }
                stack.pop();
            }
            state[v] = 2;
        }
        for v in 0..n {
            if state[v] == 0 && found.is_none() {
                let mut stack = vec![(v, Span::NONE)];
                dfs(&self.fns, v, &mut state, &mut stack, &mut found);
            }
        }
        if let Some(cycle) = found {
            // cycle = [f, g, ..., f]: the last entry is the call that returns to the start.
            let names: Vec<&str> = cycle.iter().map(|(f, _)| self.fns[*f].func.name.as_str()).collect();
            let closing = cycle.last().map(|(_, s)| *s).unwrap_or(Span::NONE);
            let msg = format!("recursion is not allowed: {}", names.join(" -> "));
            let mut d = Diagnostic::error(Code::Recursion, msg).at(closing, "this call closes the cycle");
            d = d.note("shaders cannot recurse; rewrite it as a bounded `for` loop");
            self.err(d);
        }
    }

    /// Built-in type names: scalars, vectors, matrices, arrays, textures.
    fn builtin_type(&self, name: &str, args: &[ast::TypeArg]) -> Option<Result<Ty, String>> {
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

    fn resolve_type_quiet(&self, t: &ast::TypeExpr) -> Result<Ty, String> {
        if let Some(r) = self.builtin_type(&t.name.name, &t.args) {
            return r;
        }
        match self.structs.iter().position(|s| s.name == t.name.name) {
            Some(id) if t.args.is_empty() => Ok(Ty::Struct(id)),
            Some(_) => Err(format!("struct `{}` takes no type arguments", t.name.name)),
            None => Err(format!("unknown type `{}`", t.name.name)),
        }
    }

    fn resolve_type(&mut self, t: &ast::TypeExpr) -> Ty {
        match self.resolve_type_quiet(t) {
            Ok(ty) => ty,
            Err(msg) => {
                let known: Vec<String> = ["f32", "i32", "u32", "bool", "vec2", "vec3", "vec4", "mat3x3", "mat4x4"]
                    .iter()
                    .map(|s| s.to_string())
                    .chain(self.structs.iter().map(|s| s.name.clone()))
                    .collect();
                let d = Diagnostic::error(Code::UnknownType, msg).at(t.span, "not a type");
                let d = suggest(d, &t.name.name, known.iter().map(String::as_str), "type");
                self.err(d);
                Ty::Error
            }
        }
    }

    fn check_fn(&mut self, idx: usize, decl: &ast::FnDecl) {
        let mut scope =
            Scope { ret: self.fns[idx].func.ret.clone(), fn_name: decl.name.name.clone(), ..Scope::default() };
        for (i, p) in self.fns[idx].func.params.iter().enumerate() {
            scope.push_arg(&p.name, i as u32, p.ty.clone(), p.inout);
        }
        let body = self.block(&decl.body, &mut scope);
        if scope.ret != Ty::Void && !block_returns(&body) {
            self.err(
                Diagnostic::error(
                    Code::MissingReturn,
                    format!("function `{}` does not return a value on every path", decl.name.name),
                )
                .at(decl.body.span, format!("expected a `return` of {}", self.ty_name(&scope.ret))),
            );
        }
        let entry = &mut self.fns[idx];
        entry.func.body = body;
        entry.func.locals = scope.locals;
        entry.calls = scope.calls;
        entry.flow = scope.flow;
    }

    fn block(&mut self, b: &ast::Block, scope: &mut Scope) -> Vec<Stmt> {
        scope.enter();
        let mut out = Vec::new();
        for s in &b.stmts {
            if let Some(st) = self.stmt(s, scope) {
                out.push(st);
            }
        }
        scope.exit();
        out
    }

    fn stmt(&mut self, s: &ast::Stmt, scope: &mut Scope) -> Option<Stmt> {
        let kind = match &s.kind {
            ast::StmtKind::Let { name, ty, init } => {
                let mut e = self.expr(init, scope);
                e = match ty {
                    Some(t) => {
                        let want = self.resolve_type(t);
                        self.coerce(e, &want, "the declared type")
                    }
                    None => self.concretize(e),
                };
                if e.ty == Ty::Void {
                    self.err(
                        Diagnostic::error(Code::NoValue, "this call returns nothing")
                            .at(init.span, "cannot bind it to a name"),
                    );
                }
                let id = self.bind(scope, name, e.ty.clone(), false);
                scope.local_uniform[id] = is_uniform(&e, scope);
                StmtKind::Let(id, e)
            }
            ast::StmtKind::Var { name, ty, init } => {
                let (ty, init) = match (ty, init) {
                    (Some(t), Some(i)) => {
                        let want = self.resolve_type(t);
                        let e = self.expr(i, scope);
                        (want.clone(), Some(self.coerce(e, &want, "the declared type")))
                    }
                    (Some(t), None) => (self.resolve_type(t), None),
                    (None, Some(i)) => {
                        let e = self.expr(i, scope);
                        let e = self.concretize(e);
                        (e.ty.clone(), Some(e))
                    }
                    (None, None) => {
                        self.err(
                            Diagnostic::error(
                                Code::VarNeedsType,
                                format!("`var {}` needs a type or a value", name.name),
                            )
                            .at(name.span, "write `var x: f32;` or `var x = 0.0;`"),
                        );
                        (Ty::Error, None)
                    }
                };
                let id = self.bind(scope, name, ty, true);
                StmtKind::Var(id, init)
            }
            ast::StmtKind::If { cond, then, otherwise } => {
                let c = self.expr(cond, scope);
                let c = self.coerce(c, &Ty::BOOL, "an `if` condition");
                let uniform = is_uniform(&c, scope);
                if !uniform {
                    scope.conditions.push(cond.span);
                }
                let then = self.block(then, scope);
                let otherwise = match otherwise {
                    None => Vec::new(),
                    Some(o) => match &o.kind {
                        ast::StmtKind::Block(b) => self.block(b, scope),
                        _ => self.stmt(o, scope).into_iter().collect(),
                    },
                };
                if !uniform {
                    scope.conditions.pop();
                }
                StmtKind::If { cond: c, then, otherwise }
            }
            ast::StmtKind::For { var, from, to, body } => {
                let f = self.expr(from, scope);
                let t = self.expr(to, scope);
                let (f, t) = self.unify_pair(f, t);
                let (f, t) = (self.concretize(f), self.concretize(t));
                let ty = f.ty.clone();
                let bounds = (const_eval(&f), const_eval(&t));
                let (lo, hi) = match bounds {
                    (Some(a @ (Literal::I32(_) | Literal::U32(_))), Some(b @ (Literal::I32(_) | Literal::U32(_)))) => {
                        (a, b)
                    }
                    _ => {
                        if !f.ty.is_error() && !t.ty.is_error() {
                            self.err(
                                Diagnostic::error(Code::NotConstant, "`for` bounds must be integer constants")
                                    .at(from.span.join(to.span), "expected e.g. `0..8`")
                                    .note("loops are bounded at compile time so every shader terminates"),
                            );
                        }
                        (Literal::I32(0), Literal::I32(0))
                    }
                };
                let count = lit_i64(hi) - lit_i64(lo);
                if count > 4096 {
                    self.err(
                        Diagnostic::error(Code::LoopTooLong, "`for` loop is too long")
                            .at(from.span.join(to.span), format!("{count} iterations; the limit is 4096")),
                    );
                }
                scope.enter();
                let id = self.bind(scope, var, ty, false);
                scope.local_uniform[id] = true;
                scope.loop_depth += 1;
                let body = self.block(body, scope);
                scope.loop_depth -= 1;
                scope.exit();
                StmtKind::For { var: id, from: lo, to: hi, body }
            }
            ast::StmtKind::Return(v) => {
                // Returning under a per-pixel condition leaves the rest of the function non-uniform.
                if let Some(c) = scope.conditions.last().copied() {
                    scope.tail_nonuniform.get_or_insert(c);
                }
                let want = scope.ret.clone();
                match (v, &want) {
                    (None, Ty::Void) => StmtKind::Return(None),
                    (None, _) => {
                        let w = self.ty_name(&want);
                        self.err(
                            Diagnostic::error(Code::MissingReturn, "missing return value")
                                .at(s.span, format!("expected a value of {w}")),
                        );
                        StmtKind::Return(None)
                    }
                    (Some(e), Ty::Void) => {
                        self.err(
                            Diagnostic::error(
                                Code::UnexpectedReturnValue,
                                format!("`{}` returns nothing", scope.fn_name),
                            )
                            .at(e.span, "remove this value or declare `-> TYPE`"),
                        );
                        StmtKind::Return(None)
                    }
                    (Some(e), _) => {
                        let te = self.expr(e, scope);
                        StmtKind::Return(Some(self.coerce(te, &want, "the return type")))
                    }
                }
            }
            ast::StmtKind::Break | ast::StmtKind::Continue => {
                if scope.loop_depth == 0 {
                    self.err(
                        Diagnostic::error(Code::BreakOutsideLoop, "`break` and `continue` belong inside a `for` loop")
                            .at(s.span, "not in a loop"),
                    );
                }
                if matches!(s.kind, ast::StmtKind::Break) {
                    StmtKind::Break
                } else {
                    StmtKind::Continue
                }
            }
            ast::StmtKind::Discard => {
                scope.flow.fragment_only.push((s.span, "`discard`"));
                StmtKind::Discard
            }
            ast::StmtKind::Assign { target, op, value } => {
                let place = self.expr(target, scope);
                if !place.ty.is_error() && !self.is_place(&place, scope) {
                    self.err(
                        Diagnostic::error(Code::InvalidAssignment, "cannot assign to this expression")
                            .at(target.span, "not a `var`, an `inout` parameter or a field of one")
                            .note("`let` bindings, parameters, material params and uniforms are read-only"),
                    );
                }
                let v = self.expr(value, scope);
                let v = match op {
                    None => self.coerce(v, &place.ty, "the assigned variable"),
                    Some(o) => {
                        let r = self.binary(*o, place.clone(), v, s.span);
                        if !r.ty.is_error() && r.ty != place.ty {
                            let (a, b) = (self.ty_name(&place.ty), self.ty_name(&r.ty));
                            self.err(
                                Diagnostic::error(
                                    Code::TypeMismatch,
                                    format!("`{}=` would change the type from {a} to {b}", o.symbol()),
                                )
                                .at(s.span, "here"),
                            );
                        }
                        match r.kind {
                            ExprKind::Binary(_, _, rhs) => *rhs,
                            _ => r,
                        }
                    }
                };
                StmtKind::Assign { place, op: *op, value: v }
            }
            ast::StmtKind::Expr(e) => {
                let te = self.expr(e, scope);
                if !matches!(te.kind, ExprKind::Call(..)) && !te.ty.is_error() {
                    self.err(
                        Diagnostic::error(Code::UselessExpression, "this expression does nothing")
                            .at(e.span, "only calls can stand alone as statements"),
                    );
                }
                StmtKind::Expr(te)
            }
            ast::StmtKind::Block(b) => StmtKind::Block(self.block(b, scope)),
        };
        Some(Stmt { kind, span: s.span })
    }

    fn bind(&mut self, scope: &mut Scope, name: &ast::Ident, ty: Ty, mutable: bool) -> LocalId {
        if let Some(prev) = scope.declared_here(&name.name) {
            self.err(
                Diagnostic::error(Code::DefinedTwice, format!("`{}` is already declared in this block", name.name))
                    .at(name.span, "redeclared here")
                    .also(prev, "first declared here"),
            );
        }
        scope.push_local(Local { name: name.name.clone(), ty, mutable, span: name.span })
    }

    fn is_place(&self, e: &Expr, scope: &Scope) -> bool {
        match &e.kind {
            ExprKind::Local(id) => scope.locals[*id].mutable,
            ExprKind::Arg(i) => scope.arg_inout(*i),
            ExprKind::Field(b, _) | ExprKind::Index(b, _) => self.is_place(b, scope),
            ExprKind::Swizzle(b, c) => c.len() == 1 && self.is_place(b, scope),
            _ => false,
        }
    }

    /// Checks an expression; an expression of constants whose value WGSL would refuse at
    /// shader creation (NaN, infinite, overflowing) is an error here (see [`consts`]).
    pub(crate) fn expr(&mut self, e: &ast::Expr, scope: &mut Scope) -> Expr {
        let r = self.expr_node(e, scope);
        if let Some(why) = consts::problem(&r) {
            self.err(
                Diagnostic::error(Code::ConstantEvaluation, format!("this constant expression {why}"))
                    .at(r.span, "evaluated at compile time")
                    .note("WGSL evaluates expressions of constants when a shader is created and refuses NaN, infinities and overflow"),
            );
        }
        r
    }

    fn expr_node(&mut self, e: &ast::Expr, scope: &mut Scope) -> Expr {
        let span = e.span;
        let mk = |kind, ty| Expr { kind, ty, span };
        match &e.kind {
            ast::ExprKind::Float(v) => mk(ExprKind::Literal(Literal::F32(*v as f32)), Ty::AbstractFloat),
            ast::ExprKind::Int(v, suffix) => match suffix {
                ast::IntSuffix::U => mk(ExprKind::Literal(Literal::U32(*v as u32)), Ty::U32),
                ast::IntSuffix::I => {
                    if *v > i32::MAX as u64 {
                        self.err(
                            Diagnostic::error(Code::LiteralOutOfRange, "integer literal does not fit in i32")
                                .at(span, format!("{v} > {}", i32::MAX)),
                        );
                    }
                    mk(ExprKind::Literal(Literal::I32(*v as i32)), Ty::I32)
                }
                ast::IntSuffix::None => mk(ExprKind::Literal(Literal::U32(*v as u32)), Ty::AbstractInt),
            },
            ast::ExprKind::Bool(b) => mk(ExprKind::Literal(Literal::Bool(*b)), Ty::BOOL),
            ast::ExprKind::Name(n) => self.name(n, span, scope),
            ast::ExprKind::Feature(id) => match self.m.feature(&id.name) {
                Some(fi) if self.m.features[fi].toggle => {
                    mk(ExprKind::FeatureIs { feature: fi, values: 1 << 1 }, Ty::BOOL)
                }
                Some(_) => {
                    self.err(
                        Diagnostic::error(Code::InvalidFeatureTest, format!("feature `{}` is not a toggle", id.name))
                            .at(span, "compare it with a value: `feature.NAME == VALUE`"),
                    );
                    mk(ExprKind::Literal(Literal::Bool(false)), Ty::Error)
                }
                None => {
                    let d = Diagnostic::error(Code::UnknownFeature, format!("unknown feature `{}`", id.name))
                        .at(id.span, "not declared under [features]");
                    let d = suggest(d, &id.name, self.m.features.iter().map(|f| f.name.as_str()), "feature");
                    self.err(d);
                    mk(ExprKind::Literal(Literal::Bool(false)), Ty::Error)
                }
            },
            ast::ExprKind::Unary(op, inner) => {
                if let (ast::UnOp::Neg, ast::ExprKind::Int(v, suffix)) = (op, &inner.kind) {
                    // Negative integer literals: fold so that -2147483648 fits.
                    if *v <= 1 << 31 {
                        let val = -(*v as i64) as i32;
                        let ty = if *suffix == ast::IntSuffix::None { Ty::AbstractInt } else { Ty::I32 };
                        if *suffix == ast::IntSuffix::U {
                            self.err(
                                Diagnostic::error(Code::InvalidOperands, "cannot negate an unsigned literal")
                                    .at(span, "u32 has no negative values"),
                            );
                        }
                        return mk(ExprKind::Literal(Literal::I32(val)), ty);
                    }
                }
                let x = self.expr(inner, scope);
                self.unary(*op, x, span)
            }
            ast::ExprKind::Binary(op, a, b) => {
                if let (ast::BinOp::Eq | ast::BinOp::Ne, ast::ExprKind::Feature(f)) = (op, &a.kind) {
                    return self.feature_test(f, *op == ast::BinOp::Ne, b, span);
                }
                let a = self.expr(a, scope);
                let b = self.expr(b, scope);
                self.binary(*op, a, b, span)
            }
            ast::ExprKind::Member(base, field) => {
                let b = self.expr(base, scope);
                self.member(b, field, span)
            }
            ast::ExprKind::Index(base, index) => {
                let b = self.expr(base, scope);
                let i = self.expr(index, scope);
                let i = if i.ty.is_abstract() { self.coerce(i, &Ty::I32, "an index") } else { i };
                if !matches!(i.ty, Ty::Scalar(Scalar::I32 | Scalar::U32) | Ty::Error) {
                    let t = self.ty_name(&i.ty);
                    self.err(
                        Diagnostic::error(Code::InvalidIndex, "index must be an integer")
                            .at(index.span, format!("found {t}")),
                    );
                }
                // naga refuses a constant index outside a vector's, matrix's or array's size.
                let (elem, len) = match &b.ty {
                    Ty::Array(t, n) => ((**t).clone(), Some(*n as i64)),
                    Ty::Vector(n, s) => (Ty::Scalar(*s), Some(*n as i64)),
                    Ty::Matrix(c, r) => (Ty::vec(*r), Some(*c as i64)),
                    Ty::Error => (Ty::Error, None),
                    other => {
                        let t = self.ty_name(other);
                        self.err(
                            Diagnostic::error(Code::InvalidIndex, format!("cannot index into {t}"))
                                .at(base.span, "not an array, vector or matrix"),
                        );
                        (Ty::Error, None)
                    }
                };
                if let (Some(n), Some(v)) = (len, const_eval(&i).map(lit_i64)) {
                    if v < 0 || v >= n {
                        self.err(
                            Diagnostic::error(Code::InvalidIndex, "index out of bounds")
                                .at(index.span, format!("{v} is outside 0..{n}")),
                        );
                    }
                }
                mk(ExprKind::Index(Box::new(b), Box::new(i)), elem)
            }
            ast::ExprKind::Call { callee, generics, args } => self.call(callee, generics, args, span, scope),
            ast::ExprKind::If(c, a, b) => {
                let c = self.expr(c, scope);
                let c = self.coerce(c, &Ty::BOOL, "an `if` condition");
                let a = self.expr(a, scope);
                let b = self.expr(b, scope);
                let (a, b) = self.unify_pair(a, b);
                let (a, b) = (self.concretize(a), self.concretize(b));
                if a.ty != b.ty && !a.ty.is_error() && !b.ty.is_error() {
                    let (x, y) = (self.ty_name(&a.ty), self.ty_name(&b.ty));
                    self.err(
                        Diagnostic::error(Code::TypeMismatch, "the branches of `if` have different types")
                            .at(span, format!("{x} and {y}")),
                    );
                }
                if !matches!(a.ty, Ty::Scalar(_) | Ty::Vector(..) | Ty::Error) {
                    self.err(
                        Diagnostic::error(Code::InvalidIfExpression, "an `if` expression must give a scalar or vector")
                            .at(span, "use an `if` statement"),
                    );
                }
                let ty = a.ty.clone();
                mk(ExprKind::If(Box::new(c), Box::new(a), Box::new(b)), ty)
            }
        }
    }

    fn feature_test(&mut self, f: &ast::Ident, negate: bool, value: &ast::Expr, span: Span) -> Expr {
        let err = |ty| Expr { kind: ExprKind::Literal(Literal::Bool(false)), ty, span };
        let Some(fi) = self.m.feature(&f.name) else {
            let d = Diagnostic::error(Code::UnknownFeature, format!("unknown feature `{}`", f.name))
                .at(f.span, "not declared under [features]");
            self.err(suggest(d, &f.name, self.m.features.iter().map(|f| f.name.as_str()), "feature"));
            return err(Ty::Error);
        };
        let feat = &self.m.features[fi];
        let vname = match &value.kind {
            ast::ExprKind::Name(n) => n.clone(),
            ast::ExprKind::Bool(b) if feat.toggle => (if *b { "on" } else { "off" }).to_string(),
            _ => {
                self.err(
                    Diagnostic::error(Code::InvalidFeatureTest, "a feature is compared with one of its values")
                        .at(value.span, format!("expected one of: {}", feat.values.join(", "))),
                );
                return err(Ty::Error);
            }
        };
        let Some(vi) = feat.value_index(&vname) else {
            let d =
                Diagnostic::error(Code::UnknownFeatureValue, format!("feature `{}` has no value `{vname}`", f.name))
                    .at(value.span, "not a declared value");
            let d = suggest(d, &vname, feat.values.iter().map(String::as_str), "value");
            self.err(d);
            return err(Ty::Error);
        };
        let all = if feat.values.len() >= 64 { u64::MAX } else { (1u64 << feat.values.len()) - 1 };
        let set = if negate { all & !(1u64 << vi) } else { 1u64 << vi };
        Expr { kind: ExprKind::FeatureIs { feature: fi, values: set }, ty: Ty::BOOL, span }
    }

    fn name(&mut self, n: &str, span: Span, scope: &mut Scope) -> Expr {
        let mk = |kind, ty| Expr { kind, ty, span };
        if let Some(r) = scope.lookup(n) {
            return match r {
                ScopeRef::Local(id) => mk(ExprKind::Local(id), scope.locals[id].ty.clone()),
                ScopeRef::Arg(i, ty) => mk(ExprKind::Arg(i), ty),
            };
        }
        if let Some((v, _)) = self.consts.get(n) {
            let ty = match v {
                Literal::F32(_) => Ty::F32,
                Literal::I32(_) => Ty::I32,
                Literal::U32(_) => Ty::U32,
                Literal::Bool(_) => Ty::BOOL,
            };
            return mk(ExprKind::Literal(*v), ty);
        }
        if let Some(pi) = self.m.param(n) {
            let ty = match self.m.params[pi].ty {
                ParamType::F32 => Ty::F32,
                ParamType::Vec2 => Ty::vec(2),
                ParamType::Vec3 => Ty::vec(3),
                ParamType::Vec4 | ParamType::Color => Ty::vec(4),
                ParamType::I32 => Ty::I32,
                ParamType::U32 => Ty::U32,
                ParamType::Bool => Ty::BOOL,
            };
            return mk(ExprKind::Param(pi), ty);
        }
        if let Some(ti) = self.m.texture(n) {
            let ty = match self.m.textures[ti].dim {
                TextureDim::D2 => Ty::Texture2d,
                TextureDim::Cube => Ty::TextureCube,
            };
            return mk(ExprKind::Texture(ti), ty);
        }
        match n {
            "frame" => {
                if let Some(id) = self.structs.iter().position(|s| s.name == "FrameUniforms") {
                    return mk(ExprKind::Engine(EngineGlobal::Frame), Ty::Struct(id));
                }
            }
            "draw" => {
                if let Some(id) = self.structs.iter().position(|s| s.name == "DrawUniforms") {
                    return mk(ExprKind::Engine(EngineGlobal::Draw), Ty::Struct(id));
                }
            }
            "environment" => return mk(ExprKind::Engine(EngineGlobal::Environment), Ty::Texture2d),
            _ => {}
        }
        let mut known: Vec<String> = scope.visible_names();
        known.extend(self.consts.keys().cloned());
        known.extend(self.m.params.iter().map(|p| p.name.clone()));
        known.extend(self.m.textures.iter().map(|t| t.name.clone()));
        let d = Diagnostic::error(Code::UnknownName, format!("unknown name `{n}`"))
            .at(span, "not a local, parameter, texture or constant");
        let d = match crate::diag::did_you_mean(n, known.iter().map(String::as_str)) {
            Some(k) => d.note(format!("help: did you mean `{k}`?")),
            None => d,
        };
        self.err(d);
        mk(ExprKind::Literal(Literal::F32(0.0)), Ty::Error)
    }

    fn member(&mut self, b: Expr, field: &ast::Ident, span: Span) -> Expr {
        let mk = |kind, ty| Expr { kind, ty, span };
        match b.ty.clone() {
            Ty::Struct(id) => {
                let def = &self.structs[id];
                match def.fields.iter().position(|(n, _)| *n == field.name) {
                    Some(i) => {
                        let ty = def.fields[i].1.clone();
                        mk(ExprKind::Field(Box::new(b), i as u32), ty)
                    }
                    None => {
                        let d = Diagnostic::error(
                            Code::UnknownField,
                            format!("`{}` has no field `{}`", def.name, field.name),
                        )
                        .at(field.span, "unknown field");
                        let names: Vec<String> = def.fields.iter().map(|(n, _)| n.clone()).collect();
                        let d = suggest(d, &field.name, names.iter().map(String::as_str), "field");
                        self.err(d);
                        mk(ExprKind::Literal(Literal::F32(0.0)), Ty::Error)
                    }
                }
            }
            Ty::Vector(n, s) => {
                let comps: Option<Vec<u8>> = field
                    .name
                    .chars()
                    .map(|c| match c {
                        'x' | 'r' => Some(0),
                        'y' | 'g' => Some(1),
                        'z' | 'b' => Some(2),
                        'w' | 'a' => Some(3),
                        _ => None,
                    })
                    .collect();
                let sets_mixed = {
                    let xyzw = field.name.chars().any(|c| "xyzw".contains(c));
                    let rgba = field.name.chars().any(|c| "rgba".contains(c));
                    xyzw && rgba
                };
                match comps {
                    Some(c) if !c.is_empty() && c.len() <= 4 && c.iter().all(|&i| i < n) && !sets_mixed => {
                        let ty = Ty::with_width(s, c.len() as u8);
                        mk(ExprKind::Swizzle(Box::new(b), c), ty)
                    }
                    _ => {
                        self.err(
                            Diagnostic::error(
                                Code::InvalidSwizzle,
                                format!("invalid swizzle `.{}` on vec{n}", field.name),
                            )
                            .at(field.span, format!("expected up to 4 of {}", &"xyzw"[..n as usize])),
                        );
                        mk(ExprKind::Literal(Literal::F32(0.0)), Ty::Error)
                    }
                }
            }
            Ty::Error => mk(ExprKind::Literal(Literal::F32(0.0)), Ty::Error),
            other => {
                let t = self.ty_name(&other);
                self.err(
                    Diagnostic::error(Code::UnknownField, format!("{t} has no fields")).at(field.span, "no field here"),
                );
                mk(ExprKind::Literal(Literal::F32(0.0)), Ty::Error)
            }
        }
    }

    pub(crate) fn unary(&mut self, op: ast::UnOp, x: Expr, span: Span) -> Expr {
        let ok = match op {
            ast::UnOp::Neg => matches!(x.ty.scalar(), Some(Scalar::F32 | Scalar::I32)) || x.ty.is_abstract(),
            ast::UnOp::Not => x.ty.scalar() == Some(Scalar::Bool) && x.ty.width().is_some(),
            ast::UnOp::BitNot => matches!(x.ty.scalar(), Some(Scalar::I32 | Scalar::U32)) && x.ty.width().is_some(),
        } || matches!(x.ty, Ty::Matrix(..) if op == ast::UnOp::Neg);
        if !ok && !x.ty.is_error() {
            let sym = match op {
                ast::UnOp::Neg => "-",
                ast::UnOp::Not => "!",
                ast::UnOp::BitNot => "~",
            };
            let t = self.ty_name(&x.ty);
            self.err(
                Diagnostic::error(Code::InvalidOperands, format!("cannot apply `{sym}` to {t}"))
                    .at(span, "wrong operand type"),
            );
            return Expr { kind: x.kind, ty: Ty::Error, span };
        }
        let ty = x.ty.clone();
        Expr { kind: ExprKind::Unary(op, Box::new(x)), ty, span }
    }

    /// Gives abstract literals the type of the other side.
    pub(crate) fn unify_pair(&mut self, a: Expr, b: Expr) -> (Expr, Expr) {
        match (a.ty.is_abstract(), b.ty.is_abstract()) {
            (true, false) => {
                let target = b.ty.scalar().map(Ty::Scalar).unwrap_or(Ty::F32);
                (self.coerce(a, &target, "the other operand"), b)
            }
            (false, true) => {
                let target = a.ty.scalar().map(Ty::Scalar).unwrap_or(Ty::F32);
                let b = self.coerce(b, &target, "the other operand");
                (a, b)
            }
            (true, true) if a.ty != b.ty => {
                let a = self.coerce(a, &Ty::F32, "a float");
                let b = self.coerce(b, &Ty::F32, "a float");
                (a, b)
            }
            _ => (a, b),
        }
    }

    pub(crate) fn binary(&mut self, op: ast::BinOp, a: Expr, b: Expr, span: Span) -> Expr {
        use ast::BinOp::*;
        let (a, b) = self.unify_pair(a, b);
        let fail = |this: &mut Self, a: &Expr, b: &Expr| {
            if !a.ty.is_error() && !b.ty.is_error() {
                let (x, y) = (this.ty_name(&a.ty), this.ty_name(&b.ty));
                this.err(
                    Diagnostic::error(Code::InvalidOperands, format!("cannot apply `{}` to {x} and {y}", op.symbol()))
                        .at(span, "mismatched operand types"),
                );
            }
            Ty::Error
        };
        if matches!(op, Div | Rem) {
            if let Some(z) = const_eval(&b) {
                if lit_f64(z) == 0.0 {
                    self.err(
                        Diagnostic::error(Code::ConstantEvaluation, "division by zero")
                            .at(b.span, "this divisor is the constant 0"),
                    );
                }
            }
        }
        let ty = match op {
            And | Or => {
                if a.ty == Ty::BOOL && b.ty == Ty::BOOL {
                    Ty::BOOL
                } else {
                    fail(self, &a, &b)
                }
            }
            Eq | Ne | Lt | Le | Gt | Ge => match (&a.ty, &b.ty) {
                (x, y)
                    if x == y && x.width().is_some() && (matches!(op, Eq | Ne) || x.scalar() != Some(Scalar::Bool)) =>
                {
                    Ty::with_width(Scalar::Bool, x.width().unwrap_or(1))
                }
                (x, y) if x.is_abstract() && y.is_abstract() => Ty::BOOL,
                _ => fail(self, &a, &b),
            },
            BitAnd | BitOr | BitXor | Shl | Shr => {
                let ints = |t: &Ty| matches!(t.scalar(), Some(Scalar::I32 | Scalar::U32)) && t.width().is_some();
                if matches!(op, Shl | Shr) {
                    if ints(&a.ty)
                        && (b.ty.scalar() == Some(Scalar::U32) || b.ty.is_abstract())
                        && a.ty.width() == b.ty.width()
                    {
                        a.ty.clone()
                    } else {
                        fail(self, &a, &b)
                    }
                } else if a.ty == b.ty && ints(&a.ty) {
                    a.ty.clone()
                } else if a.ty == Ty::BOOL && b.ty == Ty::BOOL && op != BitXor {
                    Ty::BOOL
                } else {
                    fail(self, &a, &b)
                }
            }
            Add | Sub | Mul | Div | Rem => match (&a.ty, &b.ty) {
                (Ty::Matrix(c, r), Ty::Vector(n, Scalar::F32)) if op == Mul && n == c => Ty::vec(*r),
                (Ty::Vector(n, Scalar::F32), Ty::Matrix(c, r)) if op == Mul && n == r => Ty::vec(*c),
                (Ty::Matrix(c1, r1), Ty::Matrix(c2, r2)) if op == Mul && c1 == r2 => Ty::Matrix(*c2, *r1),
                (Ty::Matrix(c1, r1), Ty::Matrix(c2, r2)) if matches!(op, Add | Sub) && c1 == c2 && r1 == r2 => {
                    a.ty.clone()
                }
                (Ty::Matrix(..), Ty::Scalar(Scalar::F32)) | (Ty::Scalar(Scalar::F32), Ty::Matrix(..)) if op == Mul => {
                    if matches!(a.ty, Ty::Matrix(..)) {
                        a.ty.clone()
                    } else {
                        b.ty.clone()
                    }
                }
                (x, y)
                    if x.width().is_some()
                        && y.width().is_some()
                        && x.scalar() == y.scalar()
                        && x.scalar() != Some(Scalar::Bool) =>
                {
                    match (x.width(), y.width()) {
                        (Some(p), Some(q)) if p == q => x.clone(),
                        (Some(1), Some(_)) => y.clone(),
                        (Some(_), Some(1)) => x.clone(),
                        _ => fail(self, &a, &b),
                    }
                }
                _ => fail(self, &a, &b),
            },
        };
        Expr { kind: ExprKind::Binary(op, Box::new(a), Box::new(b)), ty, span }
    }

    /// Converts abstract literals to `target`, or reports a type mismatch.
    pub(crate) fn coerce(&mut self, e: Expr, target: &Ty, context: &str) -> Expr {
        if e.ty == *target || e.ty.is_error() || target.is_error() {
            return e;
        }
        if e.ty.is_abstract() {
            if let Ty::Scalar(s) = target {
                if let Some(r) = retype_literal(&e, *s) {
                    return r;
                }
                if e.ty == Ty::AbstractFloat && s.is_integer() {
                    self.err(
                        Diagnostic::error(Code::TypeMismatch, format!("expected {}, found a float literal", s.name()))
                            .at(e.span, format!("{context} is {}", s.name())),
                    );
                    return Expr { ty: Ty::Error, ..e };
                }
                if e.ty == Ty::AbstractInt {
                    // Only reached on range errors.
                    self.err(
                        Diagnostic::error(
                            Code::LiteralOutOfRange,
                            format!("integer literal does not fit in {}", s.name()),
                        )
                        .at(e.span, "out of range"),
                    );
                    return Expr { ty: Ty::Error, ..e };
                }
            }
        }
        let (want, found) = (self.ty_name(target), self.ty_name(&e.ty));
        let mut d = Diagnostic::error(Code::TypeMismatch, format!("expected {want}, found {found}"))
            .at(e.span, format!("{context} is {want}"));
        if let (Some(ws), Some(fs)) = (target.scalar(), e.ty.scalar()) {
            if ws != fs && target.width() == e.ty.width() {
                d = d.note(format!("help: convert explicitly, e.g. `{}(...)`", self.ty_name(target)));
            }
        }
        self.err(d);
        Expr { ty: Ty::Error, ..e }
    }

    /// Gives an abstract literal expression its default concrete type (i32 or f32).
    pub(crate) fn concretize(&mut self, e: Expr) -> Expr {
        match e.ty {
            Ty::AbstractInt => self.coerce(e, &Ty::I32, "an integer"),
            Ty::AbstractFloat => self.coerce(e, &Ty::F32, "a float"),
            _ => e,
        }
    }

    fn call(
        &mut self,
        callee: &ast::Ident,
        generics: &[ast::TypeExpr],
        args: &[ast::Expr],
        span: Span,
        scope: &mut Scope,
    ) -> Expr {
        let name = callee.name.as_str();
        let targs: Vec<Expr> = args.iter().map(|a| self.expr(a, scope)).collect();
        // Type constructors and conversions.
        let ty_args: Vec<ast::TypeArg> = generics.iter().cloned().map(ast::TypeArg::Type).collect();
        let ctor = if name == "bitcast" { None } else { self.builtin_type(name, &ty_args) };
        if let Some(t) = ctor {
            return match t {
                Ok(ty) => builtins::construct(self, ty, targs, span, callee.span),
                Err(msg) => {
                    self.err(Diagnostic::error(Code::UnknownType, msg).at(callee.span, "invalid type"));
                    Expr { kind: ExprKind::Construct(targs), ty: Ty::Error, span }
                }
            };
        }
        if let Some(id) = self.structs.iter().position(|s| s.name == name) {
            return builtins::construct(self, Ty::Struct(id), targs, span, callee.span);
        }
        if let Some(&fi) = self.fn_index.get(name) {
            let params = self.fns[fi].func.params.clone();
            let ret = self.fns[fi].func.ret.clone();
            if params.len() != targs.len() {
                let sig = self.signature(&self.fns[fi].func);
                self.err(
                    Diagnostic::error(
                        Code::WrongArgumentCount,
                        format!("`{name}` takes {} argument(s), {} given", params.len(), targs.len()),
                    )
                    .at(span, format!("expected `{sig}`")),
                );
                return Expr { kind: ExprKind::Call(fi, targs), ty: ret, span };
            }
            let mut out = Vec::new();
            for (p, a) in params.iter().zip(targs) {
                let a = self.coerce(a, &p.ty, &format!("parameter `{}`", p.name));
                if p.inout && !a.ty.is_error() && !self.is_place(&a, scope) {
                    self.err(
                        Diagnostic::error(
                            Code::InvalidCall,
                            format!("`inout` parameter `{}` needs a variable", p.name),
                        )
                        .at(a.span, "not assignable")
                        .note("declare it with `var` first"),
                    );
                }
                out.push(a);
            }
            scope.calls.push((fi, callee.span));
            let ctx = scope.nonuniform();
            scope.flow.calls.push((fi, callee.span, ctx));
            return Expr { kind: ExprKind::Call(fi, out), ty: ret, span };
        }
        if builtins::is_builtin(name) {
            let e = builtins::call(self, name, generics, targs, span, callee.span);
            if let ExprKind::Builtin(b @ (Builtin::Sample | Builtin::SampleBias | Builtin::Derivative(_)), _) = &e.kind
            {
                let what = match b {
                    Builtin::Sample => "`sample`",
                    Builtin::SampleBias => "`sample_bias`",
                    _ => "a derivative (`dpdx`, `dpdy`, `fwidth`)",
                };
                let ctx = scope.nonuniform();
                scope.flow.derivatives.push((span, what, ctx));
            }
            return e;
        }
        let mut known: Vec<&str> = self.fn_index.keys().map(String::as_str).collect();
        known.extend(builtins::NAMES.iter().copied());
        let d = Diagnostic::error(Code::UnknownFunction, format!("unknown function `{name}`"))
            .at(callee.span, "not a function, builtin or type");
        let d = suggest(d, name, known.iter().copied(), "function");
        let d = if d.notes.iter().any(|n| n.starts_with("known")) { Diagnostic { notes: Vec::new(), ..d } } else { d };
        self.err(d);
        Expr { kind: ExprKind::Construct(targs), ty: Ty::Error, span }
    }
}

/// Whether `e` has the same value in every invocation of a draw (WGSL uniformity):
/// literals, parameters, uniforms and features are; per-vertex/pixel inputs, function
/// arguments, call results and texture samples are not.
fn is_uniform(e: &Expr, scope: &Scope) -> bool {
    match &e.kind {
        ExprKind::Literal(_)
        | ExprKind::Param(_)
        | ExprKind::Texture(_)
        | ExprKind::Engine(_)
        | ExprKind::FeatureIs { .. } => true,
        ExprKind::Local(id) => scope.local_uniform.get(*id).copied().unwrap_or(false),
        ExprKind::Arg(_) | ExprKind::Call(..) => false,
        ExprKind::Builtin(b, args) => {
            !matches!(
                b,
                Builtin::Sample
                    | Builtin::SampleLevel
                    | Builtin::SampleBias
                    | Builtin::SampleGrad
                    | Builtin::Derivative(_)
            ) && args.iter().all(|a| is_uniform(a, scope))
        }
        ExprKind::Unary(_, x) | ExprKind::Field(x, _) | ExprKind::Swizzle(x, _) | ExprKind::Convert(x) => {
            is_uniform(x, scope)
        }
        ExprKind::Binary(_, a, b) | ExprKind::Index(a, b) => is_uniform(a, scope) && is_uniform(b, scope),
        ExprKind::Construct(args) => args.iter().all(|a| is_uniform(a, scope)),
        ExprKind::If(c, a, b) => is_uniform(c, scope) && is_uniform(a, scope) && is_uniform(b, scope),
    }
}

impl Checker<'_> {
    /// WGSL's uniformity rule for implicit derivatives, and the stage rules: `sample`,
    /// `sample_bias` and `dpdx`/`dpdy`/`fwidth` need uniform control flow in the fragment
    /// stage (naga does not enforce this, browsers do), and neither they nor `discard`
    /// may run in the vertex stage.
    fn check_uniformity(&mut self) {
        let n = self.fns.len();
        // needs[f]: the first implicit-derivative operation f performs, directly or through a call.
        let mut needs: Vec<Option<(Span, &'static str)>> =
            self.fns.iter().map(|f| f.flow.derivatives.first().map(|(s, w, _)| (*s, *w))).collect();
        let mut fragment: Vec<Option<(Span, &'static str)>> = self
            .fns
            .iter()
            .map(|f| f.flow.derivatives.first().map(|(s, w, _)| (*s, *w)).or(f.flow.fragment_only.first().copied()))
            .collect();
        let mut changed = true;
        let mut rounds = 0;
        while changed && rounds <= n {
            changed = false;
            rounds += 1;
            for f in 0..n {
                for &(g, _, _) in &self.fns[f].flow.calls {
                    if needs[f].is_none() && needs[g].is_some() {
                        needs[f] = needs[g];
                        changed = true;
                    }
                    if fragment[f].is_none() && fragment[g].is_some() {
                        fragment[f] = fragment[g];
                        changed = true;
                    }
                }
            }
        }
        let mut errors = Vec::new();
        for f in &self.fns {
            for &(span, what, ctx) in &f.flow.derivatives {
                if let Some(cond) = ctx {
                    errors.push(
                        Diagnostic::error(Code::NonUniformControlFlow, format!("{what} needs uniform control flow"))
                            .at(span, "computes implicit derivatives here")
                            .also(cond, "but this condition differs between pixels")
                            .note("help: sample before the branch and pick the result with `if c { a } else { b }`, or use `sample_level` / `sample_grad`"),
                    );
                }
            }
            for &(g, span, ctx) in &f.flow.calls {
                if let (Some(cond), Some((op, what))) = (ctx, needs[g]) {
                    errors.push(
                        Diagnostic::error(
                            Code::NonUniformControlFlow,
                            format!("`{}` needs uniform control flow", self.fns[g].func.name),
                        )
                        .at(span, format!("called here, where control flow is not uniform (it uses {what})"))
                        .also(cond, "this condition differs between pixels")
                        .also(op, "implicit derivatives here"),
                    );
                }
            }
        }
        // The vertex stage: nothing reachable from vertex_main may be fragment-only.
        if let Some(&vs) = self.fn_index.get(VERTEX_MAIN) {
            let mut seen = vec![false; n];
            let mut stack = vec![(vs, vec![self.fns[vs].func.name.clone()])];
            while let Some((f, path)) = stack.pop() {
                if seen[f] {
                    continue;
                }
                seen[f] = true;
                let direct = self.fns[f].flow.derivatives.first().map(|(s, w, _)| (*s, *w)).or(self.fns[f]
                    .flow
                    .fragment_only
                    .first()
                    .copied());
                if let Some((span, what)) = direct {
                    errors.push(
                        Diagnostic::error(Code::NotInVertexStage, format!("{what} is not allowed in the vertex stage"))
                            .at(span, "fragment-only operation")
                            .note(format!("reached from the vertex stage through {}", path.join(" -> ")))
                            .note("help: in the vertex stage sample with `sample_level(texture, uv, 0.0)`"),
                    );
                    continue;
                }
                for &(g, _, _) in &self.fns[f].flow.calls {
                    if fragment[g].is_some() && !seen[g] {
                        let mut p = path.clone();
                        p.push(self.fns[g].func.name.clone());
                        stack.push((g, p));
                    }
                }
            }
        }
        self.diags.extend(errors);
    }
}

/// Rewrites an abstract literal (possibly negated / combined) to scalar `s`.
fn retype_literal(e: &Expr, s: Scalar) -> Option<Expr> {
    let kind = match &e.kind {
        ExprKind::Literal(l) => {
            let v = lit_f64(*l);
            let lit = match (s, e.ty.clone()) {
                (Scalar::F32, _) => Literal::F32(v as f32),
                (Scalar::I32, Ty::AbstractInt) if v >= i32::MIN as f64 && v <= i32::MAX as f64 => {
                    Literal::I32(v as i32)
                }
                (Scalar::U32, Ty::AbstractInt) if v >= 0.0 && v <= u32::MAX as f64 => Literal::U32(v as u32),
                _ => return None,
            };
            ExprKind::Literal(lit)
        }
        ExprKind::Unary(op, x) => ExprKind::Unary(*op, Box::new(retype_literal(x, s)?)),
        ExprKind::Binary(op, a, b)
            if !matches!(
                op,
                ast::BinOp::Eq | ast::BinOp::Ne | ast::BinOp::Lt | ast::BinOp::Le | ast::BinOp::Gt | ast::BinOp::Ge
            ) =>
        {
            ExprKind::Binary(*op, Box::new(retype_literal(a, s)?), Box::new(retype_literal(b, s)?))
        }
        _ => return None,
    };
    Some(Expr { kind, ty: Ty::Scalar(s), span: e.span })
}

pub(crate) fn lit_f64(l: Literal) -> f64 {
    match l {
        Literal::F32(v) => v as f64,
        Literal::I32(v) => v as f64,
        Literal::U32(v) => v as f64,
        Literal::Bool(b) => f64::from(u8::from(b)),
    }
}

fn lit_i64(l: Literal) -> i64 {
    match l {
        Literal::I32(v) => v as i64,
        Literal::U32(v) => v as i64,
        Literal::F32(v) => v as i64,
        Literal::Bool(b) => i64::from(b),
    }
}

/// Folds a scalar constant expression (literals, unary minus, arithmetic).
pub(crate) fn const_eval(e: &Expr) -> Option<Literal> {
    match &e.kind {
        ExprKind::Literal(l) => Some(match (*l, &e.ty) {
            (l, Ty::AbstractFloat) => Literal::F32(lit_f64(l) as f32),
            (Literal::U32(v), Ty::AbstractInt) => Literal::I32(v as i32),
            (l, _) => l,
        }),
        ExprKind::Unary(ast::UnOp::Neg, x) => match const_eval(x)? {
            Literal::F32(v) => Some(Literal::F32(-v)),
            Literal::I32(v) => v.checked_neg().map(Literal::I32),
            _ => None,
        },
        ExprKind::Binary(op, a, b) => {
            let (a, b) = (const_eval(a)?, const_eval(b)?);
            use ast::BinOp::*;
            match (a, b) {
                (Literal::F32(x), Literal::F32(y)) => Some(Literal::F32(match op {
                    Add => x + y,
                    Sub => x - y,
                    Mul => x * y,
                    Div if y != 0.0 => x / y,
                    _ => return None,
                })),
                (Literal::I32(x), Literal::I32(y)) => Some(Literal::I32(match op {
                    Add => x.checked_add(y)?,
                    Sub => x.checked_sub(y)?,
                    Mul => x.checked_mul(y)?,
                    Div => x.checked_div(y)?,
                    _ => return None,
                })),
                (Literal::U32(x), Literal::U32(y)) => Some(Literal::U32(match op {
                    Add => x.checked_add(y)?,
                    Sub => x.checked_sub(y)?,
                    Mul => x.checked_mul(y)?,
                    Div => x.checked_div(y)?,
                    _ => return None,
                })),
                _ => None,
            }
        }
        _ => None,
    }
}

/// Whether every path through `stmts` ends in `return` or `discard`.
fn block_returns(stmts: &[Stmt]) -> bool {
    stmts.iter().any(|s| match &s.kind {
        StmtKind::Return(_) | StmtKind::Discard => true,
        StmtKind::If { then, otherwise, .. } => block_returns(then) && block_returns(otherwise),
        StmtKind::Block(b) => block_returns(b),
        _ => false,
    })
}

enum ScopeRef {
    Local(LocalId),
    Arg(u32, Ty),
}

/// Lexical scopes of one function body.
#[derive(Default)]
pub(crate) struct Scope {
    locals: Vec<Local>,
    args: Vec<(String, u32, Ty, bool)>,
    frames: Vec<Vec<(String, LocalId)>>,
    ret: Ty,
    fn_name: String,
    loop_depth: u32,
    calls: Vec<(usize, Span)>,
    /// Per local: whether its value is the same for every invocation.
    local_uniform: Vec<bool>,
    /// Conditions of the enclosing `if`s that depend on per-invocation values.
    conditions: Vec<Span>,
    /// Set after a `return` under such a condition.
    tail_nonuniform: Option<Span>,
    flow: Flow,
}

impl Scope {
    fn enter(&mut self) {
        self.frames.push(Vec::new());
    }
    fn exit(&mut self) {
        self.frames.pop();
    }
    fn push_arg(&mut self, name: &str, i: u32, ty: Ty, inout: bool) {
        self.args.push((name.to_string(), i, ty, inout));
    }
    fn arg_inout(&self, i: u32) -> bool {
        self.args.iter().any(|(_, j, _, io)| *j == i && *io)
    }
    /// The condition that makes control flow here non-uniform, if any.
    fn nonuniform(&self) -> Option<Span> {
        self.conditions.last().copied().or(self.tail_nonuniform)
    }

    fn push_local(&mut self, l: Local) -> LocalId {
        let id = self.locals.len();
        self.local_uniform.push(false);
        let name = l.name.clone();
        self.locals.push(l);
        if self.frames.is_empty() {
            self.frames.push(Vec::new());
        }
        if let Some(f) = self.frames.last_mut() {
            f.push((name, id));
        }
        id
    }
    fn declared_here(&self, name: &str) -> Option<Span> {
        let frame = self.frames.last()?;
        let hit = frame.iter().find(|(n, _)| n == name).map(|(_, id)| self.locals[*id].span);
        if hit.is_none() && self.frames.len() == 1 && self.args.iter().any(|(n, ..)| n == name) {
            return Some(Span::NONE);
        }
        hit
    }
    fn lookup(&self, name: &str) -> Option<ScopeRef> {
        for f in self.frames.iter().rev() {
            if let Some((_, id)) = f.iter().rev().find(|(n, _)| n == name) {
                return Some(ScopeRef::Local(*id));
            }
        }
        self.args.iter().find(|(n, ..)| n == name).map(|(_, i, t, _)| ScopeRef::Arg(*i, t.clone()))
    }
    fn visible_names(&self) -> Vec<String> {
        let mut v: Vec<String> = self.frames.iter().flatten().map(|(n, _)| n.clone()).collect();
        v.extend(self.args.iter().map(|(n, ..)| n.clone()));
        v
    }
}

#[cfg(test)]
mod tests {
    use super::typed::{Scalar, Ty};
    use crate::diag::{Code, SourceMap};

    fn checked(code: &str) -> (super::Program, Vec<crate::diag::Diagnostic>) {
        let text = format!(
            "[material]\nname = \"t\"\nextends = \"weft:standard\"\n\n[params.k]\ntype = \"f32\"\ndefault = 0.5\n\n[code]\nsurface = '''\n{code}\n'''\n"
        );
        let mut sources = SourceMap::new();
        let file = sources.add("t.toml", text);
        let m = crate::material::Loader::new(&mut sources)
            .load_file(file, std::path::Path::new("t.toml"), &mut Vec::new())
            .expect("the description loads");
        super::check_partial(&m, &mut sources)
    }

    fn local_ty(p: &super::Program, f: &str, name: &str) -> Ty {
        let f = &p.functions[p.function(f).expect("function")];
        f.locals.iter().find(|l| l.name == name).expect("local").ty.clone()
    }

    #[test]
    fn literals_take_the_type_their_use_asks_for() {
        let (p, d) = checked(
            "fn surface(s: inout Surface) {\n    let a = 1;\n    let b: f32 = 2;\n    let c = 2u + 1;\n    let v = vec3<f32>(1) * k;\n}",
        );
        assert!(d.is_empty(), "{d:?}");
        assert_eq!(local_ty(&p, "surface", "a"), Ty::I32);
        assert_eq!(local_ty(&p, "surface", "b"), Ty::F32);
        assert_eq!(local_ty(&p, "surface", "c"), Ty::U32);
        assert_eq!(local_ty(&p, "surface", "v"), Ty::Vector(3, Scalar::F32));
    }

    #[test]
    fn a_program_with_errors_keeps_what_checked() {
        let (p, d) = checked("fn helper() -> f32 {\n    return 1.0;\n}\n\nfn surface(s: inout Surface) {\n    let x = helper() + nope;\n}");
        assert_eq!(d.iter().map(|d| d.code).collect::<Vec<_>>(), [Code::UnknownName]);
        assert!(p.function("helper").is_some() && p.function("surface").is_some());
        assert_eq!(local_ty(&p, "surface", "x"), Ty::Error, "the erroneous expression is typed Error");
    }
}
