//! The checker: parses every `[code]` chunk of a material, resolves names (locals,
//! parameters, textures, features, functions, structs, builtins), types every expression
//! and reports all errors it finds, not only the first. Child materials override parent
//! functions by name; the signature must match.

mod body;
pub(crate) mod builtins;
mod consts;
mod declare;
mod flow;
mod scope;
pub mod typed;
mod types;

use consts::lit_i64;
pub(crate) use consts::{const_eval, lit_f64};
use flow::{block_returns, is_uniform};
use scope::{Scope, ScopeRef};

use crate::diag::{suggest, Code, Diagnostic, Span};
use crate::dsl::{self, ast};
use crate::material::{Material, TextureDimension};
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
/// once). Chunks `cache` parsed before, for another material of `sources`, are reused.
pub fn check(
    material: &Material,
    sources: &mut crate::diag::SourceMap,
    cache: &mut dsl::ParseCache,
) -> Result<Checked, Vec<Diagnostic>> {
    let (program, diags) = check_partial(material, sources, cache);
    if diags.iter().any(Diagnostic::is_error) {
        return Err(diags);
    }
    Ok(Checked { program })
}

/// [`check`] for tools that want what was understood despite errors (an editor's hover and
/// completion): the program as far as it checked (erroneous parts typed [`Ty::Error`], a
/// chunk that did not parse left out), and every diagnostic.
pub fn check_partial(
    material: &Material,
    sources: &mut crate::diag::SourceMap,
    cache: &mut dsl::ParseCache,
) -> (Program, Vec<Diagnostic>) {
    let prelude_file = sources.find("weft:prelude").unwrap_or_else(|| sources.add("weft:prelude", PRELUDE));
    let prelude_base = sources.base(prelude_file);
    // Parse: the prelude, then every chunk in chain order (parents first).
    let mut parse_diags = Vec::new();
    let mut chunks: Vec<std::sync::Arc<Vec<ast::Item>>> = Vec::new();
    let prelude_origin = ast::Origin { material: "weft".into(), hook: "prelude".into() };
    let mut parse = |text: &str, base: u32, origin: &ast::Origin| match cache.parse(text, base, origin) {
        Ok(items) => chunks.push(items),
        Err(d) => parse_diags.push(d),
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
        super::check_partial(&m, &mut sources, &mut crate::ParseCache::default())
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
