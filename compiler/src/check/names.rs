//! Namespaces. The material's code (every chunk of its `extends` chain) shares one
//! namespace with the prelude; each module has its own, holding its items, the prelude and
//! what it imports, nothing of the material that imports it. An `import` adds a module's
//! names, or its qualifier, to the namespace of the code that writes it.
//!
//! The checker's tables (functions, structs, constants) are keyed by a *table key*: a
//! material or prelude item by its name, module `m`'s item `x` by `m::x` (a digit first, so
//! no written name is a key by accident). [`Checker::key`] turns a written name into the key
//! the current namespace sees.

use super::modules::{Modules, MODULE_HOOK};
use super::*;
use rustc_hash::FxHashSet as HashSet;

/// Which namespace code is declared or checked in.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub(super) enum Ns {
    /// The material's code, the prelude's and the Standard's.
    #[default]
    Material,
    /// Module `i` of [`Modules::list`].
    Module(usize),
}

/// What one namespace's `import`s make visible.
#[derive(Default)]
pub(super) struct Visible {
    /// A name imported by name: its table key, the material (or module) whose import
    /// brought it, and that import's span.
    pub names: HashMap<String, (String, String, Span)>,
    /// A module imported for qualified use: its qualifier, the module and the import's span.
    pub quals: HashMap<String, (usize, Span)>,
    /// Names and qualifiers of imports that failed (reported already): their uses are not
    /// reported again.
    pub silenced: HashSet<String>,
}

/// One module's namespace.
pub(super) struct ModuleNames {
    /// The module's name (`weft:sheen`, or its path).
    pub name: String,
    /// The names its own items define.
    pub own: HashSet<String>,
    /// What its imports make visible.
    pub visible: Visible,
}

/// Every namespace of a material.
#[derive(Default)]
pub(super) struct Names {
    /// The names the prelude defines: the only names a module sees that it does not define
    /// or import.
    pub prelude: HashSet<String>,
    /// What the material's chunks import.
    pub material: Visible,
    /// Per module of [`Modules::list`].
    pub modules: Vec<ModuleNames>,
}

/// How a material's definition meets an import of the same name ([`Checker::import_clash`]).
pub(super) enum Clash {
    /// No import of the name, or one the definition does not override.
    None,
    /// The material both imports and defines it (reported).
    DefinedTwice,
    /// The definition overrides a parent's import of the item with this table key.
    Overrides(String),
}

/// Hooks and stage functions: names only a material defines.
pub(super) const MATERIAL_ONLY_FUNCTIONS: &[&str] =
    &["vertex", "surface", "lighting", "specular", "fresnel", "ambient_fresnel", VERTEX_MAIN, FRAGMENT_MAIN];

/// The table key of module `module`'s item `name`.
pub(super) fn module_key(module: usize, name: &str) -> String {
    format!("{module}::{name}")
}

/// The names the items of a module define, in order.
pub(super) fn item_names(items: &[ast::Item]) -> Vec<&str> {
    items
        .iter()
        .filter_map(|i| match i {
            ast::Item::Fn(f) => Some(f.name.name.as_str()),
            ast::Item::Struct(s) => Some(s.name.name.as_str()),
            ast::Item::Const(c) => Some(c.name.name.as_str()),
            ast::Item::Import(_) => None,
        })
        .collect()
}

impl<'m> Checker<'m> {
    /// What the current namespace's imports make visible.
    fn visible(&self) -> &Visible {
        match self.ns {
            Ns::Material => &self.names.material,
            Ns::Module(m) => &self.names.modules[m].visible,
        }
    }

    /// Whether code of a module is being checked (it cannot see the material's params,
    /// textures and features).
    pub(super) fn in_module(&self) -> Option<&str> {
        match self.ns {
            Ns::Material => None,
            Ns::Module(m) => Some(&self.names.modules[m].name),
        }
    }

    /// The table key the written name `written` (`x` or `qualifier::x`) has in the current
    /// namespace. A key no table holds means the name is unknown there.
    pub(super) fn key(&self, written: &str) -> String {
        if let Some((q, rest)) = written.split_once("::") {
            return match self.visible().quals.get(q) {
                Some((m, _)) => module_key(*m, rest),
                None => written.to_string(),
            };
        }
        match self.ns {
            Ns::Module(m) => {
                let own = &self.names.modules[m];
                if own.own.contains(written) {
                    module_key(m, written)
                } else if let Some((k, ..)) = own.visible.names.get(written) {
                    k.clone()
                } else if self.names.prelude.contains(written) {
                    written.to_string()
                } else {
                    module_key(m, written)
                }
            }
            Ns::Material => match self.names.material.names.get(written) {
                Some((k, ..)) => k.clone(),
                None => written.to_string(),
            },
        }
    }

    /// The error for a qualified name whose qualifier no import of this namespace gives,
    /// if `written` is one.
    pub(super) fn unknown_qualifier(&self, written: &str, span: Span) -> Option<Diagnostic> {
        let (q, _) = written.split_once("::")?;
        if self.visible().quals.contains_key(q) {
            return None;
        }
        let d = Diagnostic::error(Code::UnknownModule, format!("no module `{q}` is imported here"))
            .at(span, "not the qualifier of an imported module");
        let d = if modules::builtin_module(q).is_some() {
            d.note(format!("help: add `import weft::{q};` to use `{written}`"))
        } else {
            match crate::diag::did_you_mean(q, self.visible().quals.keys().map(String::as_str)) {
                Some(k) => d.note(format!("help: did you mean `{k}`?")),
                None => d.note(format!("help: add `import {q};` (the module `{q}.weft` beside this file)")),
            }
        };
        Some(d)
    }

    /// The written names the current namespace sees, for did-you-mean.
    pub(super) fn visible_names(&self) -> Vec<String> {
        let mut out: Vec<String> = self.visible().names.keys().cloned().collect();
        match self.ns {
            Ns::Module(m) => {
                out.extend(self.names.modules[m].own.iter().cloned());
                out.extend(self.names.prelude.iter().cloned());
            }
            Ns::Material => {
                let bare = |k: &&String| !k.contains("::");
                out.extend(self.fn_index.keys().filter(bare).cloned());
                out.extend(self.consts.keys().filter(bare).cloned());
                out.extend(self.struct_index.keys().filter(bare).cloned());
            }
        }
        out.sort();
        out.dedup();
        out
    }

    /// Sets up the namespaces of `modules`: each module's own names and imports, and the
    /// material's imports. Reports imports of names a module does not define and names
    /// imported twice.
    pub(super) fn import_all(&mut self, modules: &Modules) {
        for (i, m) in modules.list.iter().enumerate() {
            let own = item_names(&m.items).into_iter().map(str::to_string).collect();
            self.names.modules.push(ModuleNames { name: m.name.clone(), own, visible: Visible::default() });
            for (decl, target) in &m.imports {
                let visible = self.import(modules, decl, *target, &m.name);
                let into = &mut self.names.modules[i].visible;
                merge_visible(into, visible, &mut self.diags);
            }
            self.names.modules[i].visible.silenced.extend(m.failed.iter().flat_map(imported_names));
        }
        for (decl, target, importer) in &modules.material {
            let visible = self.import(modules, decl, *target, importer);
            merge_visible(&mut self.names.material, visible, &mut self.diags);
        }
        self.names.material.silenced.extend(modules.material_failed.iter().flat_map(imported_names));
    }

    /// Whether the written name comes from an import that failed (so its uses are not
    /// reported again).
    pub(super) fn silenced(&self, written: &str) -> bool {
        let head = written.split_once("::").map_or(written, |(q, _)| q);
        self.visible().silenced.contains(head)
    }

    /// What one `import` makes visible, checking that the names it lists exist.
    fn import(&mut self, modules: &Modules, decl: &ast::ImportDecl, target: usize, importer: &str) -> Visible {
        let module = &modules.list[target];
        let mut v = Visible::default();
        let Some(names) = &decl.names else {
            let q = decl.path.last().map(|i| i.name.clone()).unwrap_or_default();
            v.quals.insert(q, (target, decl.path_span()));
            return v;
        };
        let defined = item_names(&module.items);
        for n in names {
            if defined.contains(&n.name.as_str()) {
                v.names.insert(n.name.clone(), (module_key(target, &n.name), importer.to_string(), n.span));
                continue;
            }
            v.silenced.insert(n.name.clone());
            let mut d =
                Diagnostic::error(Code::UnknownImport, format!("module `{}` defines no `{}`", module.name, n.name))
                    .at(n.span, "not a function, struct or constant of the module");
            let reexport = module
                .imports
                .iter()
                .find(|(i, _)| i.names.as_ref().is_some_and(|ns| ns.iter().any(|x| x.name == n.name)));
            if let Some((_, from)) = reexport {
                d = d.note(format!(
                    "`{}` imports `{}` from `{}`; import it from there",
                    module.name, n.name, modules.list[*from].name
                ));
            } else if let Some(k) = crate::diag::did_you_mean(&n.name, defined.iter().copied()) {
                d = d.note(format!("help: did you mean `{k}`?"));
            } else {
                d = d.note(format!("`{}` defines {}", module.name, defined.join(", ")));
            }
            self.err(d);
        }
        v
    }

    /// How a material item `name` declared by material `definer` meets the material's
    /// imports: a name its own chunks also import is defined twice (reported here). A name a
    /// parent imports is overridden by the child's definition, as inherited functions are
    /// (the caller checks the signature, then [`Checker::drop_import`]); a name a parent
    /// defines is overridden by the child's import.
    pub(super) fn import_clash(&mut self, name: &ast::Ident, definer: &str) -> Clash {
        if self.ns != Ns::Material {
            return Clash::None;
        }
        let Some((key, importer, at)) = self.names.material.names.get(&name.name).cloned() else { return Clash::None };
        if importer == definer {
            self.err(
                Diagnostic::error(Code::DefinedTwice, format!("`{}` is both imported and defined", name.name))
                    .at(name.span, "defined here")
                    .also(at, "imported here")
                    .note("help: remove the import, or rename the definition"),
            );
            return Clash::DefinedTwice;
        }
        if self.level(definer) > self.level(&importer) {
            return Clash::Overrides(key);
        }
        Clash::None
    }

    /// Forgets the material's import of `name` (a child's definition overrides it).
    pub(super) fn drop_import(&mut self, name: &str) {
        self.names.material.names.remove(name);
    }

    /// How far down the `extends` chain material `name` is (parents lower).
    fn level(&self, name: &str) -> usize {
        self.m.code.iter().position(|c| c.material == name).unwrap_or(usize::MAX)
    }
}

/// The names an import brings into scope: its names, or its qualifier.
fn imported_names(decl: &ast::ImportDecl) -> Vec<String> {
    match &decl.names {
        Some(names) => names.iter().map(|n| n.name.clone()).collect(),
        None => decl.path.last().map(|q| vec![q.name.clone()]).unwrap_or_default(),
    }
}

/// Adds what one import makes visible to a namespace; a name or qualifier that already
/// means something else there is defined twice.
fn merge_visible(into: &mut Visible, add: Visible, diags: &mut Vec<Diagnostic>) {
    for (n, (key, importer, span)) in add.names {
        match into.names.get(&n) {
            Some((k, _, _)) if *k == key => {}
            Some((_, _, first)) => diags.push(
                Diagnostic::error(Code::DefinedTwice, format!("`{n}` is imported from two modules"))
                    .at(span, "imported again here")
                    .also(*first, "first imported here"),
            ),
            None => {
                into.names.insert(n, (key, importer, span));
            }
        }
    }
    into.silenced.extend(add.silenced);
    for (q, (m, span)) in add.quals {
        match into.quals.get(&q) {
            Some((k, _)) if *k == m => {}
            Some((_, first)) => diags.push(
                Diagnostic::error(Code::DefinedTwice, format!("two imported modules are both `{q}`"))
                    .at(span, "imported again here")
                    .also(*first, "first imported here")
                    .note("help: import names from one of them instead: `import PATH::{NAME};`"),
            ),
            None => {
                into.quals.insert(q, (m, span));
            }
        }
    }
}

/// Whether `f` comes from a module.
pub(crate) fn from_module(origin: &ast::Origin) -> bool {
    origin.hook == MODULE_HOOK
}
