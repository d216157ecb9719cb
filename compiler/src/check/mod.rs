//! The checker: parses every `[code]` chunk of a material, resolves names (locals,
//! parameters, textures, features, functions, structs, builtins), types every expression
//! and reports all errors it finds, not only the first. Child materials override parent
//! functions by name; the signature must match.

mod body;
pub(crate) mod builtins;
mod consts;
mod declare;
mod flow;
pub mod modules;
pub(crate) mod names;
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
    // Parse: the prelude, then every chunk in chain order (parents first), then the modules
    // they import.
    let mut parse_diags = Vec::new();
    let prelude_origin = ast::Origin { material: "weft".into(), hook: "prelude".into() };
    let prelude = match cache.parse(PRELUDE, prelude_base, &prelude_origin) {
        Ok(items) => Some(items),
        Err(d) => {
            parse_diags.push(d);
            None
        }
    };
    let chunks: Vec<Option<std::sync::Arc<Vec<ast::Item>>>> = material
        .code
        .iter()
        .map(|chunk| {
            let origin = ast::Origin { material: chunk.material.clone(), hook: chunk.hook.clone() };
            cache.parse(&chunk.text, chunk.base, &origin).map_err(|d| parse_diags.push(d)).ok()
        })
        .collect();
    let modules = modules::resolve(material, &chunks, sources, cache, &mut parse_diags);
    let mut items: Vec<(names::Ns, &ast::Item)> = Vec::new();
    items.extend(prelude.iter().flat_map(|c| c.iter()).map(|i| (names::Ns::Material, i)));
    for (i, m) in modules.list.iter().enumerate() {
        items.extend(m.items.iter().map(|it| (names::Ns::Module(i), it)));
    }
    items.extend(chunks.iter().flatten().flat_map(|c| c.iter()).map(|i| (names::Ns::Material, i)));
    let mut cx = Checker {
        m: material,
        diags: parse_diags,
        structs: Vec::new(),
        struct_spans: HashMap::default(),
        struct_index: HashMap::default(),
        struct_depths: Vec::new(),
        consts: HashMap::default(),
        fns: Vec::new(),
        fn_index: HashMap::default(),
        pending: Vec::new(),
        names: names::Names::default(),
        ns: names::Ns::Material,
    };
    cx.names.prelude = prelude.iter().flat_map(|p| names::item_names(p)).map(str::to_string).collect();
    cx.import_all(&modules);
    let parse_failed = !cx.diags.is_empty();
    cx.declare(&items);
    let bodies = std::mem::take(&mut cx.pending);
    for (idx, decl) in bodies {
        cx.ns = cx.fns[idx].ns;
        cx.check_fn(idx, decl);
    }
    cx.ns = names::Ns::Material;
    cx.check_recursion();
    cx.check_uniformity();
    // A chunk that failed to parse may hold the stage functions: do not pile on.
    if !parse_failed {
        cx.check_entry(VERTEX_MAIN, "VertexInput", "Varyings", material);
        cx.check_entry(FRAGMENT_MAIN, "Varyings", "vec4<f32>", material);
    }
    let module_files = modules.list.iter().map(|m| m.file).collect();
    let functions = cx.fns.into_iter().map(|f| f.func).collect();
    (Program { structs: cx.structs, functions, module_files }, cx.diags)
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
    /// The namespace its body is checked in.
    ns: names::Ns,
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
    /// Structs by table key (see [`names`]).
    struct_index: HashMap<String, usize>,
    /// How deeply each struct nests (a struct of scalars is 1), by struct id: every walk
    /// over types recurses that deep, so it is limited ([`MAX_STRUCT_NESTING`]).
    struct_depths: Vec<usize>,
    consts: HashMap<String, (Literal, Span)>,
    fns: Vec<FnEntry>,
    fn_index: HashMap<String, usize>,
    /// Bodies waiting to be checked once every signature is known.
    pending: Vec<(usize, &'m ast::FnDecl)>,
    /// What each namespace sees.
    names: names::Names,
    /// The namespace being declared or checked.
    ns: names::Ns,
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
