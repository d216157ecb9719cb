//! The shading DSL: a pest grammar, a parser to [`ast`], spans mapped into the material file.

pub mod ast;

use crate::diag::{Code, Diagnostic, Span};
use ast::*;
use pest::iterators::Pair;
use pest::Parser as _;

#[derive(pest_derive::Parser)]
#[grammar = "dsl/grammar.pest"]
struct Grammar;

/// Deepest bracket nesting accepted (guards the recursive parser and later passes).
pub const MAX_NESTING: usize = 64;
/// Most operands in one chain of binary operators (a chain nests as deep as it is long).
pub const MAX_CHAIN: usize = 128;
/// Most prefix operators (`-`, `!`, `~`) on one operand.
pub const MAX_PREFIX: usize = 16;
/// Most member accesses, indexings and calls after one primary (`a.b[0].c`).
pub const MAX_POSTFIX: usize = 64;
/// Deepest expression tree, after brackets, chains, prefixes and postfixes combine. Every
/// later walk (checking, constant evaluation, lowering) recurses once per level, and must
/// fit the smallest stack weft runs on: a 2 MiB rayon or test thread in an unoptimised
/// build (about 8 KiB per level in the checker). The text back ends never see deep
/// expressions: lowering names every 24th level (`ir::BAKE_DEPTH`).
pub const MAX_EXPR_DEPTH: usize = 128;
/// Deepest statement nesting in the generated code, where each `else if` nests inside the
/// `else` before it and a `for` becomes `loop { if .. { break; } .. }`. WGSL front ends stop
/// at 127 (naga, Tint) and other targets' compilers limit flow-control nesting further.
pub const MAX_STMT_DEPTH: usize = 64;
/// Most `if`s in one code entry (an `else if` chain nests as deep as it is long).
pub const MAX_IFS: usize = 256;
/// The longest name in shading code (bytes). glslang refuses names past 1024 characters,
/// and the back ends add prefixes and suffixes to some.
pub const MAX_NAME_LEN: usize = 128;
/// Type arguments nested in one another (`array<vec3<f32>, 4>` is 2).
pub const MAX_TYPE_NESTING: usize = 8;

/// Parses one `[code]` chunk. `base` is the global offset of byte 0 of `text`.
pub fn parse(text: &str, base: u32, origin: &Origin) -> Result<Vec<Item>, Diagnostic> {
    check_nesting(text, base)?;
    let mut pairs = Grammar::parse(Rule::program, text).map_err(|e| syntax_error(e, base, text))?;
    let program = pairs.next().ok_or_else(|| Diagnostic::internal("empty parse"))?;
    let p = P { base, origin };
    let mut items = Vec::new();
    for pair in program.into_inner() {
        match pair.as_rule() {
            Rule::fn_decl => items.push(Item::Fn(p.fn_decl(pair)?)),
            Rule::struct_decl => items.push(Item::Struct(p.struct_decl(pair)?)),
            Rule::const_decl => items.push(Item::Const(p.const_decl(pair)?)),
            Rule::import_decl => items.push(Item::Import(p.import_decl(pair)?)),
            Rule::EOI => {}
            r => return Err(Diagnostic::internal(format!("unexpected rule {r:?}"))),
        }
    }
    Ok(items)
}

/// Parsed `[code]` chunks by their base offset: a chunk shared by several materials of one
/// compilation (the prelude, the built-in Standard library, a common parent) is parsed once
/// and its items shared, not copied. A cache belongs to the [`SourceMap`] that placed the
/// chunks (bases are offsets into it); an entry whose text differs from the chunk asked for
/// (another source map's chunk at the same base) is parsed again, never reused.
///
/// [`SourceMap`]: crate::diag::SourceMap
#[derive(Default)]
pub struct ParseCache {
    chunks: rustc_hash::FxHashMap<u32, (u64, std::sync::Arc<Vec<Item>>)>,
}

impl ParseCache {
    /// [`parse`], or the items of the same chunk parsed before.
    pub fn parse(&mut self, text: &str, base: u32, origin: &Origin) -> Result<std::sync::Arc<Vec<Item>>, Diagnostic> {
        let digest = text_digest(text);
        if let Some((d, items)) = self.chunks.get(&base) {
            if *d == digest {
                return Ok(items.clone());
            }
        }
        let items = std::sync::Arc::new(parse(text, base, origin)?);
        self.chunks.insert(base, (digest, items.clone()));
        Ok(items)
    }
}

/// The text's length and a 64-bit hash of it: what tells two chunks at one base apart.
fn text_digest(text: &str) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = rustc_hash::FxHasher::default();
    text.hash(&mut h);
    h.finish() ^ (text.len() as u64).rotate_left(32)
}

/// Checks what the recursive parser and later passes must not see: bracket nesting beyond
/// [`MAX_NESTING`], more than [`MAX_IFS`] `if`s (an `else if` chain nests), non-ASCII or
/// control characters outside comments, and an unterminated block comment.
fn check_nesting(text: &str, base: u32) -> Result<(), Diagnostic> {
    let mut scan = LimitScan { bytes: text.as_bytes(), base, ..LimitScan::default() };
    let mut block_comment: Option<usize> = None;
    let mut line_comment = false;
    let mut chars = text.char_indices().peekable();
    while let Some((i, c)) = chars.next() {
        let next = chars.peek().map(|&(_, n)| n);
        scan.name_char(i, c, line_comment || block_comment.is_some())?;
        if line_comment {
            line_comment = c != '\n';
            continue;
        }
        if block_comment.is_some() {
            if c == '*' && next == Some('/') {
                chars.next();
                block_comment = None;
            }
            continue;
        }
        match (c, next) {
            ('/', Some('/')) => line_comment = true,
            ('/', Some('*')) => {
                chars.next();
                block_comment = Some(i);
            }
            _ => scan.code_char(i, c)?,
        }
    }
    if let Some(i) = block_comment {
        return Err(Diagnostic::error(Code::UnterminatedComment, "unterminated block comment")
            .at(scan.at(i, 2), "this `/*` has no closing `*/`"));
    }
    Ok(())
}

/// [`check_nesting`]'s counters over the code outside comments.
#[derive(Default)]
struct LimitScan<'a> {
    bytes: &'a [u8],
    base: u32,
    /// Open brackets of any kind.
    depth: usize,
    /// `if` keywords so far.
    ifs: usize,
    /// Open `<` of type arguments.
    angles: usize,
    /// Where the name the scan is in began.
    name_start: Option<usize>,
}

impl LimitScan<'_> {
    fn at(&self, i: usize, len: usize) -> Span {
        Span::new(self.base + i as u32, self.base + (i + len) as u32)
    }

    /// Measures names outside comments (a digit cannot start one) against [`MAX_NAME_LEN`].
    fn name_char(&mut self, i: usize, c: char, in_comment: bool) -> Result<(), Diagnostic> {
        if in_comment || !c.is_ascii() || !is_ident_byte(c as u8) {
            self.name_start = None;
            return Ok(());
        }
        if self.name_start.is_none() && !c.is_ascii_digit() && (i == 0 || !is_ident_byte(self.bytes[i - 1])) {
            self.name_start = Some(i);
        }
        match self.name_start {
            Some(start) if i + 1 - start > MAX_NAME_LEN => Err(Diagnostic::error(Code::NameTooLong, "name too long")
                .at(self.at(start, MAX_NAME_LEN), format!("more than {MAX_NAME_LEN} characters"))
                .note("GLSL compilers refuse long names, and the back ends lengthen some")),
            _ => Ok(()),
        }
    }

    /// One character of code (not in a comment, not opening one): brackets, type
    /// arguments, `if`s and the characters shading code may not hold.
    fn code_char(&mut self, i: usize, c: char) -> Result<(), Diagnostic> {
        let bytes = self.bytes;
        match c {
            '(' | '[' | '{' => {
                self.depth += 1;
                if self.depth > MAX_NESTING {
                    return Err(Diagnostic::error(Code::NestedTooDeep, "code is nested too deeply")
                        .at(self.at(i, 1), format!("more than {MAX_NESTING} levels of brackets")));
                }
            }
            ')' | ']' | '}' => self.depth = self.depth.saturating_sub(1),
            '<' if type_name_before(bytes, i) => {
                self.angles += 1;
                if self.angles > MAX_TYPE_NESTING {
                    return Err(Diagnostic::error(Code::NestedTooDeep, "type nested too deeply")
                        .at(self.at(i, 1), format!("more than {MAX_TYPE_NESTING} levels of type arguments")));
                }
            }
            '>' => self.angles = self.angles.saturating_sub(1),
            'i' if bytes.get(i + 1) == Some(&b'f')
                && (i == 0 || !is_ident_byte(bytes[i - 1]))
                && !bytes.get(i + 2).is_some_and(|b| is_ident_byte(*b)) =>
            {
                self.ifs += 1;
                if self.ifs > MAX_IFS {
                    return Err(Diagnostic::error(Code::TooLong, "too many `if`s in one code entry")
                        .at(self.at(i, 2), format!("more than {MAX_IFS}"))
                        .note("help: a long `else if` chain is a lookup: index a `const` array instead"));
                }
            }
            '\t' | '\n' | '\r' => {}
            c if c.is_control() => {
                return Err(Diagnostic::error(
                    Code::InvalidCharacter,
                    format!("control character U+{:04X} in shading code", c as u32),
                )
                .at(self.at(i, c.len_utf8()), "not allowed here"));
            }
            c if !c.is_ascii() => {
                return Err(Diagnostic::error(
                    Code::InvalidCharacter,
                    format!("non-ASCII character `{c}` in shading code"),
                )
                .at(self.at(i, c.len_utf8()), "names and operators are ASCII")
                .note("non-ASCII text is allowed in comments"));
            }
            _ => {}
        }
        Ok(())
    }
}

/// Nesting depth of `b` in the generated code (see [`MAX_STMT_DEPTH`]) and the span of the
/// deepest statement. Recursion is bounded by the bracket and `if` limits checked before.
fn block_depth(b: &Block) -> (usize, Span) {
    let mut deepest = (1, b.span);
    for s in &b.stmts {
        let (d, sp) = stmt_depth(s);
        if d + 1 > deepest.0 {
            deepest = (d + 1, sp);
        }
    }
    deepest
}

/// Levels a statement adds below the block that holds it.
fn stmt_depth(s: &Stmt) -> (usize, Span) {
    match &s.kind {
        StmtKind::If { then, otherwise, .. } => {
            let (t, tsp) = block_depth(then);
            let (o, osp) = match otherwise.as_deref() {
                Some(next) => {
                    let (d, sp) = stmt_depth(next);
                    (d + 1, sp)
                }
                None => (0, s.span),
            };
            if t >= o {
                (t, tsp)
            } else {
                (o, osp)
            }
        }
        StmtKind::For { body, .. } => {
            let (d, sp) = block_depth(body);
            (d + 1, sp)
        }
        StmtKind::Block(b) => block_depth(b),
        _ => (0, s.span),
    }
}

/// Whether the word before `bytes[i]` (spaces skipped) names a type that takes arguments.
fn type_name_before(bytes: &[u8], i: usize) -> bool {
    let mut end = i;
    while end > 0 && bytes[end - 1].is_ascii_whitespace() {
        end -= 1;
    }
    let mut start = end;
    while start > 0 && is_ident_byte(bytes[start - 1]) {
        start -= 1;
    }
    let word = &bytes[start..end];
    word == b"array" || word.starts_with(b"vec") || word.starts_with(b"mat") || word.starts_with(b"texture")
}

fn is_ident_byte(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

fn rule_name(r: &Rule) -> &'static str {
    match r {
        Rule::ident | Rule::name | Rule::path | Rule::module_path => "an identifier",
        Rule::expr | Rule::bin_expr | Rule::unary | Rule::postfix => "an expression",
        Rule::ty => "a type",
        Rule::block => "`{`",
        Rule::fn_decl => "`fn`",
        Rule::struct_decl => "`struct`",
        Rule::const_decl | Rule::const_stmt => "`const`",
        Rule::EOI => "end of code",
        Rule::stmt => "a statement",
        Rule::let_stmt => "`let`",
        Rule::var_stmt => "`var`",
        Rule::if_stmt | Rule::if_expr => "`if`",
        Rule::for_stmt => "`for`",
        Rule::return_stmt => "`return`",
        Rule::assign_op => "`=`",
        Rule::bin_op => "an operator",
        Rule::call_args => "`(`",
        Rule::member => "`.`",
        Rule::index => "`[`",
        Rule::param => "a parameter",
        Rule::struct_field => "a field",
        Rule::int_lit => "an integer",
        Rule::float_lit => "a number",
        Rule::inout => "`inout`",
        _ => "",
    }
}

/// Where a statement that lacks its `;` ends, when the parser stopped at the first token of
/// the next line (`at`) after an expression that could have gone on: the end of the last
/// token before `at` (skipping blanks and a `//` comment), if that token ends an expression,
/// as the byte range of its last character.
fn missing_semicolon(text: &str, at: usize) -> Option<(usize, usize)> {
    let before = text.get(..at)?;
    let line_start = before.rfind('\n')?;
    if !before[line_start..].trim().is_empty() {
        return None; // the parser stopped inside a line, not at its start
    }
    let mut end = before[..line_start].trim_end().len();
    let prev_line = &before[before[..end].rfind('\n').map_or(0, |i| i + 1)..end];
    if let Some(comment) = prev_line.find("//") {
        end = end - prev_line.len() + prev_line[..comment].trim_end().len();
    }
    let last = before[..end].chars().next_back()?;
    (last.is_alphanumeric() || last == '_' || last == ')' || last == ']').then_some((end - last.len_utf8(), end))
}

fn syntax_error(e: pest::error::Error<Rule>, base: u32, text: &str) -> Diagnostic {
    use pest::error::{ErrorVariant, InputLocation};
    let len = text.len();
    // One character wide, but never past the end of the text (an error at its very end).
    let (start, end) = match e.location {
        InputLocation::Pos(p) => (p, p + 1),
        InputLocation::Span((a, b)) => (a, b.max(a + 1)),
    };
    let (start, end) = (start.min(len), end.min(len));
    let span = Span::new(base + start as u32, base + end as u32);
    let expected = match &e.variant {
        ErrorVariant::ParsingError { positives, .. } => {
            let mut names: Vec<&str> = positives.iter().map(rule_name).filter(|n| !n.is_empty()).collect();
            names.sort();
            names.dedup();
            match names.len() {
                0 => "valid syntax".to_string(),
                1 => names[0].to_string(),
                _ => {
                    let last = names.pop().unwrap_or_default();
                    format!("{} or {}", names.join(", "), last)
                }
            }
        }
        ErrorVariant::CustomError { message } => message.clone(),
    };
    // A missing `;` is found on the next line, where the expression could have gone on with
    // an operator: point at the end of the statement instead (as rustc does).
    if expected.contains("an operator") {
        if let Some((a, b)) = missing_semicolon(text, start) {
            let at = Span::new(base + a as u32, base + b as u32);
            return Diagnostic::error(Code::SyntaxError, "syntax error in shading code: expected `;`")
                .at(at, "expected `;` after this")
                .note("help: end the statement with `;`");
        }
    }
    Diagnostic::error(Code::SyntaxError, "syntax error in shading code").at(span, format!("expected {expected}"))
}

struct P<'a> {
    base: u32,
    origin: &'a Origin,
}

type R<T> = Result<T, Diagnostic>;

impl P<'_> {
    fn span(&self, pair: &Pair<Rule>) -> Span {
        let s = pair.as_span();
        Span::new(self.base + s.start() as u32, self.base + s.end() as u32)
    }

    fn ident(&self, pair: Pair<Rule>) -> Ident {
        Ident { name: pair.as_str().to_string(), span: self.span(&pair) }
    }

    fn ty(&self, pair: Pair<Rule>) -> TypeExpr {
        let span = self.span(&pair);
        let mut inner = pair.into_inner();
        let name = inner.next().map(|p| self.ident(p)).unwrap_or(Ident { name: String::new(), span });
        let args = inner
            .map(|a| match a.as_rule() {
                Rule::int_lit => {
                    let sp = self.span(&a);
                    TypeArg::Int(parse_int(a.as_str()).map(|(v, _)| v).unwrap_or(0), sp)
                }
                _ => TypeArg::Type(self.ty(a)),
            })
            .collect();
        TypeExpr { name, args, span }
    }

    fn import_decl(&self, pair: Pair<Rule>) -> R<ImportDecl> {
        let span = self.span(&pair);
        let mut path = Vec::new();
        let mut names = None;
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::module_path => path = p.into_inner().map(|i| self.ident(i)).collect(),
                Rule::import_names => names = Some(p.into_inner().map(|i| self.ident(i)).collect()),
                r => return Err(Diagnostic::internal(format!("import: unexpected {r:?}"))),
            }
        }
        Ok(ImportDecl { path, names, span })
    }

    fn struct_decl(&self, pair: Pair<Rule>) -> R<StructDecl> {
        let span = self.span(&pair);
        let mut inner = pair.into_inner();
        let name = self.ident(part(inner.next(), "struct name")?);
        let fields = inner
            .map(|f| {
                let mut fi = f.into_inner();
                let n = self.ident(part(fi.next(), "field name")?);
                let t = self.ty(part(fi.next(), "field type")?);
                Ok((n, t))
            })
            .collect::<R<Vec<_>>>()?;
        Ok(StructDecl { name, fields, span, origin: self.origin.clone() })
    }

    fn const_decl(&self, pair: Pair<Rule>) -> R<ConstDecl> {
        let span = self.span(&pair);
        let mut name = None;
        let mut ty = None;
        let mut value = None;
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::ident => name = Some(self.ident(p)),
                Rule::ty => ty = Some(self.ty(p)),
                _ => value = Some(self.expr(p)?),
            }
        }
        Ok(ConstDecl {
            name: part(name, "const name")?,
            ty,
            value: part(value, "const value")?,
            span,
            origin: self.origin.clone(),
        })
    }

    fn fn_decl(&self, pair: Pair<Rule>) -> R<FnDecl> {
        let span = self.span(&pair);
        let mut name = None;
        let mut params = Vec::new();
        let mut ret = None;
        let mut body = None;
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::ident => name = Some(self.ident(p)),
                Rule::param => {
                    let mut pi = p.into_inner();
                    let n = self.ident(part(pi.next(), "param name")?);
                    let mut next = part(pi.next(), "param type")?;
                    let inout = next.as_rule() == Rule::inout;
                    if inout {
                        next = part(pi.next(), "param type")?;
                    }
                    params.push(ParamDecl { name: n, inout, ty: self.ty(next) });
                }
                Rule::ty => ret = Some(self.ty(p)),
                Rule::block => body = Some(self.block(p)?),
                r => return Err(Diagnostic::internal(format!("fn: unexpected {r:?}"))),
            }
        }
        let body = body.ok_or_else(|| Diagnostic::internal("grammar: fn without body"))?;
        let (depth, deepest) = block_depth(&body);
        if depth > MAX_STMT_DEPTH {
            return Err(Diagnostic::error(Code::NestedTooDeep, "statements are nested too deeply")
                .at(deepest, format!("more than {MAX_STMT_DEPTH} levels in the generated code"))
                .note("every `else if` nests one level deeper in the generated code, and a `for` two")
                .note("help: a long `else if` chain is a lookup: index a `const` array instead"));
        }
        Ok(FnDecl { name: part(name, "fn name")?, params, ret, body, span, origin: self.origin.clone() })
    }

    fn block(&self, pair: Pair<Rule>) -> R<Block> {
        let span = self.span(&pair);
        let mut stmts = Vec::new();
        for p in pair.into_inner() {
            if let Some(s) = self.stmt(p)? {
                stmts.push(s);
            }
        }
        Ok(Block { stmts, span })
    }

    fn stmt(&self, pair: Pair<Rule>) -> R<Option<Stmt>> {
        // The arms live in functions of their own: `stmt` recurses once per nesting level
        // (an `else if` chain is a nest), so its frame holds only what every level needs.
        let span = self.span(&pair);
        let rule = pair.as_rule();
        let kind = match rule {
            Rule::empty_stmt => return Ok(None),
            Rule::block => StmtKind::Block(self.block(pair)?),
            Rule::let_stmt | Rule::const_stmt | Rule::var_stmt => self.binding_stmt(pair, rule)?,
            Rule::if_stmt => self.if_stmt(pair)?,
            Rule::for_stmt => self.for_stmt(pair)?,
            Rule::return_stmt => StmtKind::Return(match pair.into_inner().next() {
                Some(e) => Some(self.expr(e)?),
                None => None,
            }),
            Rule::break_stmt => StmtKind::Break,
            Rule::continue_stmt => StmtKind::Continue,
            Rule::discard_stmt => StmtKind::Discard,
            Rule::assign_stmt => self.assign_stmt(pair)?,
            Rule::expr_stmt => self.expr_stmt(pair)?,
            r => return Err(Diagnostic::internal(format!("stmt: unexpected {r:?}"))),
        };
        Ok(Some(Stmt { kind, span }))
    }

    #[inline(never)]
    fn binding_stmt(&self, pair: Pair<Rule>, rule: Rule) -> R<StmtKind> {
        let mut name = None;
        let mut ty = None;
        let mut init = None;
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::ident => name = Some(self.ident(p)),
                Rule::ty => ty = Some(self.ty(p)),
                _ => init = Some(self.expr(p)?),
            }
        }
        let name = part(name, "binding name")?;
        Ok(if rule == Rule::var_stmt {
            StmtKind::Var { name, ty, init }
        } else {
            StmtKind::Let { name, ty, init: part(init, "let value")? }
        })
    }

    #[inline(never)]
    fn if_stmt(&self, pair: Pair<Rule>) -> R<StmtKind> {
        let mut inner = pair.into_inner();
        let cond = self.expr(part(inner.next(), "if cond")?)?;
        let then = self.block(part(inner.next(), "if body")?)?;
        let otherwise = match inner.next() {
            None => None,
            Some(p) => self.stmt(p)?.map(Box::new),
        };
        Ok(StmtKind::If { cond, then, otherwise })
    }

    #[inline(never)]
    fn for_stmt(&self, pair: Pair<Rule>) -> R<StmtKind> {
        let mut inner = pair.into_inner();
        let var = self.ident(part(inner.next(), "for var")?);
        let from = self.expr(part(inner.next(), "for from")?)?;
        let to = self.expr(part(inner.next(), "for to")?)?;
        let body = self.block(part(inner.next(), "for body")?)?;
        Ok(StmtKind::For { var, from, to, body })
    }

    #[inline(never)]
    fn assign_stmt(&self, pair: Pair<Rule>) -> R<StmtKind> {
        let mut inner = pair.into_inner();
        let target = self.postfix(part(inner.next(), "target")?)?;
        let op = match part(inner.next(), "op")?.as_str() {
            "=" => None,
            "+=" => Some(BinOp::Add),
            "-=" => Some(BinOp::Sub),
            "*=" => Some(BinOp::Mul),
            "/=" => Some(BinOp::Div),
            "%=" => Some(BinOp::Rem),
            "&=" => Some(BinOp::BitAnd),
            "|=" => Some(BinOp::BitOr),
            "^=" => Some(BinOp::BitXor),
            "<<=" => Some(BinOp::Shl),
            ">>=" => Some(BinOp::Shr),
            other => return Err(Diagnostic::internal(format!("unknown assignment operator `{other}`"))),
        };
        let value = self.expr(part(inner.next(), "value")?)?;
        Ok(StmtKind::Assign { target, op, value })
    }

    #[inline(never)]
    fn expr_stmt(&self, pair: Pair<Rule>) -> R<StmtKind> {
        Ok(StmtKind::Expr(self.expr(part(pair.into_inner().next(), "expr")?)?))
    }

    fn expr(&self, pair: Pair<Rule>) -> R<Expr> {
        match pair.as_rule() {
            Rule::expr => {
                let e = self.expr(part(pair.into_inner().next(), "expr")?)?;
                if e.depth() > MAX_EXPR_DEPTH {
                    return Err(Diagnostic::error(Code::NestedTooDeep, "expression is nested too deeply")
                        .at(e.span, format!("more than {MAX_EXPR_DEPTH} levels of operators"))
                        .note("help: split it with `let`"));
                }
                Ok(e)
            }
            Rule::if_expr => {
                let span = self.span(&pair);
                let mut inner = pair.into_inner();
                let c = self.expr(part(inner.next(), "an operand")?)?;
                let a = self.expr(part(inner.next(), "an operand")?)?;
                let b = self.expr(part(inner.next(), "an operand")?)?;
                Ok(Expr { kind: ExprKind::If(Box::new(c), Box::new(a), Box::new(b)), span })
            }
            Rule::bin_expr => self.bin_expr(pair),
            Rule::unary => self.unary(pair),
            Rule::postfix => self.postfix(pair),
            _ => self.primary(pair),
        }
    }

    fn bin_expr(&self, pair: Pair<Rule>) -> R<Expr> {
        let mut operands = Vec::new();
        let mut ops = Vec::new();
        for p in pair.into_inner() {
            if p.as_rule() == Rule::bin_op {
                let sp = self.span(&p);
                let op = bin_op(p.as_str()).ok_or_else(|| {
                    Diagnostic::internal(format!("grammar: `{}` is not a binary operator of the AST", p.as_str()))
                })?;
                ops.push((op, sp));
            } else {
                operands.push(self.unary(p)?);
            }
        }
        if operands.len() > MAX_CHAIN {
            return Err(Diagnostic::error(Code::TooLong, "expression is too long").at(
                operands[0].span.join(operands[operands.len() - 1].span),
                format!("more than {MAX_CHAIN} operands in one chain; split it with `let`"),
            ));
        }
        // Precedence climbing over the flat list (all operators left-associative).
        let mut operands = operands.into_iter();
        let first = part(operands.next(), "operand")?;
        let rest: Vec<(BinOp, Span, Expr)> = ops.into_iter().zip(operands).map(|((o, s), e)| (o, s, e)).collect();
        let mut iter = rest.into_iter().peekable();
        Ok(climb(first, 0, &mut iter))
    }

    fn unary(&self, pair: Pair<Rule>) -> R<Expr> {
        let span = self.span(&pair);
        let mut ops = Vec::new();
        let mut operand = None;
        for p in pair.into_inner() {
            match p.as_rule() {
                Rule::unary_op => ops.push((p.as_str().to_string(), self.span(&p))),
                _ => operand = Some(self.postfix(p)?),
            }
        }
        if ops.len() > MAX_PREFIX {
            return Err(Diagnostic::error(Code::TooLong, "too many prefix operators")
                .at(ops[0].1.join(ops[ops.len() - 1].1), format!("more than {MAX_PREFIX} on one operand")));
        }
        let mut e = operand.ok_or_else(|| Diagnostic::internal("grammar: unary without operand"))?;
        for (op, sp) in ops.into_iter().rev() {
            let op = match op.as_str() {
                "-" => UnOp::Neg,
                "!" => UnOp::Not,
                _ => UnOp::BitNot,
            };
            e = Expr { span: sp.join(e.span).join(span), kind: ExprKind::Unary(op, Box::new(e)) };
        }
        Ok(e)
    }

    fn postfix(&self, pair: Pair<Rule>) -> R<Expr> {
        let mut inner = pair.into_inner();
        let first = part(inner.next(), "primary")?;
        let mut e = self.primary(first)?;
        let mut pending_generics: Option<(Ident, Vec<TypeExpr>)> = None;
        if let ExprKind::Call { callee, generics, args } = &e.kind {
            if args.is_empty() && !generics.is_empty() {
                pending_generics = Some((callee.clone(), generics.clone()));
            }
        }
        for (n, p) in inner.enumerate() {
            let sp = self.span(&p);
            if n >= MAX_POSTFIX {
                return Err(Diagnostic::error(Code::TooLong, "expression is too long").at(
                    e.span.join(sp),
                    format!("more than {MAX_POSTFIX} member accesses, indexings and calls in a row"),
                ));
            }
            match p.as_rule() {
                Rule::member => {
                    let id = self.ident(part(p.into_inner().next(), "member")?);
                    e = Expr { span: e.span.join(sp), kind: ExprKind::Member(Box::new(e), id) };
                }
                Rule::index => {
                    let i = self.expr(part(p.into_inner().next(), "index")?)?;
                    e = Expr { span: e.span.join(sp), kind: ExprKind::Index(Box::new(e), Box::new(i)) };
                }
                Rule::call_args => {
                    let args = p.into_inner().map(|a| self.expr(a)).collect::<R<Vec<_>>>()?;
                    let (callee, generics) = match (pending_generics.take(), &e.kind) {
                        (Some(g), _) => g,
                        (None, ExprKind::Name(n)) => (Ident { name: n.clone(), span: e.span }, Vec::new()),
                        _ => {
                            return Err(Diagnostic::error(Code::NotCallable, "only named functions can be called")
                                .at(e.span, "this is not a function name")
                                .note("methods are written as functions: `to_world(s, v)`, not `s.to_world(v)`"))
                        }
                    };
                    e = Expr { span: e.span.join(sp), kind: ExprKind::Call { callee, generics, args } };
                }
                r => return Err(Diagnostic::internal(format!("postfix: unexpected {r:?}"))),
            }
        }
        Ok(e)
    }

    fn primary(&self, pair: Pair<Rule>) -> R<Expr> {
        let span = self.span(&pair);
        let kind = match pair.as_rule() {
            Rule::float_lit => {
                let suffixed = pair.as_str().ends_with('f');
                let t = pair.as_str().trim_end_matches('f');
                match t.parse::<f64>() {
                    Ok(v) if v.is_finite() && v <= f32::MAX as f64 => ExprKind::Float(v, suffixed),
                    _ => {
                        return Err(Diagnostic::error(Code::LiteralOutOfRange, "float literal out of range")
                            .at(span, "does not fit in f32"))
                    }
                }
            }
            Rule::int_lit => match parse_int(pair.as_str()) {
                Some((v, suffix)) => ExprKind::Int(v, suffix),
                None => {
                    return Err(Diagnostic::error(Code::LiteralOutOfRange, "integer literal out of range")
                        .at(span, "does not fit in 32 bits"))
                }
            },
            Rule::bool_lit => ExprKind::Bool(pair.as_str() == "true"),
            Rule::ident => ExprKind::Name(pair.as_str().to_string()),
            Rule::name => {
                let mut inner = pair.into_inner();
                let id = inner.next().ok_or_else(|| Diagnostic::internal("grammar: name without identifier"))?;
                let generics: Vec<TypeExpr> = inner.map(|t| self.ty(t)).collect();
                if generics.is_empty() {
                    // The rule's own span may include whitespace before a `<` that was not there.
                    return Ok(Expr { span: self.span(&id), kind: ExprKind::Name(id.as_str().to_string()) });
                } else {
                    ExprKind::Call { callee: self.ident(id), generics, args: Vec::new() }
                }
            }
            Rule::feature_ref => ExprKind::Feature(self.ident(part(pair.into_inner().next(), "feature")?)),
            Rule::paren => return self.expr(part(pair.into_inner().next(), "paren")?),
            _ => return self.expr(pair),
        };
        Ok(Expr { kind, span })
    }
}

/// A part of a rule the grammar guarantees. Were the grammar and the parser ever to
/// disagree, the result is an internal diagnostic (exit code 2), never a panic. The error is
/// one pointer until `?` turns it into a [`Diagnostic`]: the parser recurses once per
/// nesting level, and large temporaries in every frame would overflow small stacks.
fn part<T>(x: Option<T>, what: &'static str) -> Result<T, MissingPart> {
    x.ok_or(MissingPart(what))
}

/// What [`part`] did not find.
struct MissingPart(&'static str);

impl From<MissingPart> for Diagnostic {
    #[cold]
    fn from(m: MissingPart) -> Diagnostic {
        Diagnostic::internal(format!(
            "internal compiler error: the shading-code parser expected {} (the grammar and the parser disagree)",
            m.0
        ))
    }
}

fn climb(mut lhs: Expr, min_prec: u8, rest: &mut std::iter::Peekable<std::vec::IntoIter<(BinOp, Span, Expr)>>) -> Expr {
    while let Some((op, _, _)) = rest.peek() {
        let prec = op.precedence();
        if prec < min_prec {
            break;
        }
        let Some((op, _, mut rhs)) = rest.next() else { break };
        while let Some((next, _, _)) = rest.peek() {
            if next.precedence() > prec {
                rhs = climb(rhs, prec + 1, rest);
            } else {
                break;
            }
        }
        let span = lhs.span.join(rhs.span);
        lhs = Expr { kind: ExprKind::Binary(op, Box::new(lhs), Box::new(rhs)), span };
    }
    lhs
}

/// The AST operator of a `bin_op` token (`None` only if the grammar and this table disagree).
fn bin_op(s: &str) -> Option<BinOp> {
    use BinOp::*;
    Some(match s {
        "||" => Or,
        "&&" => And,
        "==" => Eq,
        "!=" => Ne,
        "<=" => Le,
        ">=" => Ge,
        "<<" => Shl,
        ">>" => Shr,
        "<" => Lt,
        ">" => Gt,
        "+" => Add,
        "-" => Sub,
        "*" => Mul,
        "/" => Div,
        "%" => Rem,
        "&" => BitAnd,
        "|" => BitOr,
        "^" => BitXor,
        _ => return None,
    })
}

/// Integer literal text -> value and suffix; `None` if it does not fit in 32 bits.
fn parse_int(s: &str) -> Option<(u64, IntSuffix)> {
    let (body, suffix) = if let Some(b) = s.strip_suffix('u') {
        (b, IntSuffix::U)
    } else if let Some(b) = s.strip_suffix('i') {
        (b, IntSuffix::I)
    } else {
        (s, IntSuffix::None)
    };
    let v = if let Some(h) = body.strip_prefix("0x") {
        u64::from_str_radix(h, 16).ok()?
    } else {
        body.parse::<u64>().ok()?
    };
    (v <= u32::MAX as u64).then_some((v, suffix))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every operator the grammar's `bin_op` accepts has its own AST operator (an unknown one
    /// used to become `^`).
    #[test]
    fn every_grammar_operator_maps_to_its_own_ast_operator() {
        let grammar = include_str!("grammar.pest");
        let rule = grammar.split("bin_op   = @{").nth(1).and_then(|r| r.split('}').next()).expect("bin_op rule");
        let tokens: Vec<&str> = rule.split('"').skip(1).step_by(2).collect();
        assert_eq!(tokens.len(), 18, "{tokens:?}");
        let ops: Vec<BinOp> =
            tokens.iter().map(|t| bin_op(t).unwrap_or_else(|| panic!("`{t}` has no AST operator"))).collect();
        for (i, a) in ops.iter().enumerate() {
            assert!(!ops[i + 1..].contains(a), "`{}` and another token map to {a:?}", tokens[i]);
        }
        assert_eq!(bin_op("**"), None);
    }

    /// Found by the `dsl_parser` fuzz target: an error at the very end of the text had a
    /// label one byte past it.
    #[test]
    fn an_error_at_the_end_of_the_text_stays_inside_it() {
        let text = include_str!("../../../tests/fuzz-regressions/dsl_parser-error-at-end-of-text.weft");
        let origin = Origin { material: "m".into(), hook: "surface".into() };
        let d = parse(text, 10, &origin).expect_err("unclosed block");
        for l in &d.labels {
            assert!(l.span.start >= 10 && l.span.end as usize <= 10 + text.len(), "{d:?}");
        }
    }

    /// Found by the `code_pipeline` fuzz target: a 200-long `else if` chain passed every
    /// source limit but nested past naga's WGSL limit (127) in the emitted code.
    #[test]
    fn an_else_if_chain_deeper_than_the_targets_allow_is_refused() {
        let text =
            include_str!("../../../tests/fuzz-regressions/code_pipeline-else-if-chain-nests-past-wgsl-limit.weft");
        let origin = Origin { material: "m".into(), hook: "surface".into() };
        let d = parse(text, 1, &origin).expect_err("too deep");
        assert_eq!(d.message, "statements are nested too deeply");
        // Sixty links are fine.
        let chain: String = (0..60).map(|i| format!(" else if s.alpha > 0.{i} {{ s.alpha = 0.2; }}")).collect();
        let ok = format!("fn surface(s: inout Surface) {{ if s.alpha > 0.5 {{ s.alpha = 0.1; }}{chain} }}");
        assert!(parse(&ok, 1, &origin).is_ok());
    }

    #[test]
    fn prescan_refuses_what_the_parser_must_not_see() {
        let origin = Origin { material: "m".into(), hook: "surface".into() };
        let msg = |t: &str| parse(t, 1, &origin).expect_err("refused").message;
        assert!(msg("fn f() { let x = 1.0; } /* open").contains("unterminated block comment"));
        assert!(msg("fn f() { let é = 1.0; }").contains("non-ASCII"));
        assert!(msg("fn f() { let x = 1.0;\u{1} }").contains("control character"));
        // Non-ASCII text and brackets inside comments are fine.
        assert!(parse("// 纱布 (((((\n/* ((( 光 */ fn f() { }", 1, &origin).is_ok());
    }
}
