//! Lexical scopes of one function body.

use super::*;

pub(super) enum ScopeRef {
    Local(LocalId),
    Arg(u32, Ty),
}

/// Lexical scopes of one function body.
#[derive(Default)]
pub(crate) struct Scope {
    pub(super) locals: Vec<Local>,
    pub(super) args: Vec<(String, u32, Ty, bool)>,
    pub(super) frames: Vec<Vec<(String, LocalId)>>,
    pub(super) ret: Ty,
    pub(super) fn_name: String,
    pub(super) loop_depth: u32,
    pub(super) calls: Vec<(usize, Span)>,
    /// Per local: whether its value is the same for every invocation.
    pub(super) local_uniform: Vec<bool>,
    /// Conditions of the enclosing `if`s that depend on per-invocation values.
    pub(super) conditions: Vec<Span>,
    /// Set after a `return` under such a condition.
    pub(super) tail_nonuniform: Option<Span>,
    pub(super) flow: Flow,
}

impl Scope {
    pub(super) fn enter(&mut self) {
        self.frames.push(Vec::new());
    }
    pub(super) fn exit(&mut self) {
        self.frames.pop();
    }
    pub(super) fn push_arg(&mut self, name: &str, i: u32, ty: Ty, inout: bool) {
        self.args.push((name.to_string(), i, ty, inout));
    }
    pub(super) fn arg_inout(&self, i: u32) -> bool {
        self.args.iter().any(|(_, j, _, io)| *j == i && *io)
    }
    /// The condition that makes control flow here non-uniform, if any.
    pub(super) fn nonuniform(&self) -> Option<Span> {
        self.conditions.last().copied().or(self.tail_nonuniform)
    }

    pub(super) fn push_local(&mut self, l: Local) -> LocalId {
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
    pub(super) fn declared_here(&self, name: &str) -> Option<Span> {
        let frame = self.frames.last()?;
        let hit = frame.iter().find(|(n, _)| n == name).map(|(_, id)| self.locals[*id].span);
        if hit.is_none() && self.frames.len() == 1 && self.args.iter().any(|(n, ..)| n == name) {
            return Some(Span::NONE);
        }
        hit
    }
    pub(super) fn lookup(&self, name: &str) -> Option<ScopeRef> {
        for f in self.frames.iter().rev() {
            if let Some((_, id)) = f.iter().rev().find(|(n, _)| n == name) {
                return Some(ScopeRef::Local(*id));
            }
        }
        self.args.iter().find(|(n, ..)| n == name).map(|(_, i, t, _)| ScopeRef::Arg(*i, t.clone()))
    }
    pub(super) fn visible_names(&self) -> Vec<String> {
        let mut v: Vec<String> = self.frames.iter().flatten().map(|(n, _)| n.clone()).collect();
        v.extend(self.args.iter().map(|(n, ..)| n.clone()));
        v
    }
}
