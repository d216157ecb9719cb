//! The syntax tree of the shading DSL. Every node carries a global [`Span`].

use crate::diag::Span;

#[derive(Clone, Debug, PartialEq)]
pub struct Ident {
    pub name: String,
    pub span: Span,
}

#[derive(Clone, Debug, PartialEq)]
pub enum TypeArg {
    Type(TypeExpr),
    Int(u64, Span),
}

/// A written type: `f32`, `vec3`, `vec3<f32>`, `array<f32, 4>`, `Surface`.
#[derive(Clone, Debug, PartialEq)]
pub struct TypeExpr {
    pub name: Ident,
    pub args: Vec<TypeArg>,
    pub span: Span,
}

/// Which `[code]` entry of which material an item comes from.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Origin {
    pub material: String,
    pub hook: String,
}

#[derive(Clone, Debug, PartialEq)]
pub enum Item {
    Fn(FnDecl),
    Struct(StructDecl),
    Const(ConstDecl),
    Import(ImportDecl),
}

/// `import weft::sheen;` or `import weft::sheen::{charlie_d, neubelt_v};`.
#[derive(Clone, Debug, PartialEq)]
pub struct ImportDecl {
    /// The module's path: `weft` then a shipped module's name, or segments of a path
    /// relative to the importing file (`super` for its parent folder), the last one a
    /// `.weft` file's stem.
    pub path: Vec<Ident>,
    /// The names brought in; `None` imports the module for qualified use
    /// (`sheen::charlie_d`), under its last segment.
    pub names: Option<Vec<Ident>>,
    pub span: Span,
}

impl ImportDecl {
    /// The path as written, `weft::sheen`.
    pub fn path_text(&self) -> String {
        self.path.iter().map(|i| i.name.as_str()).collect::<Vec<_>>().join("::")
    }

    /// The span of the whole path.
    pub fn path_span(&self) -> Span {
        match (self.path.first(), self.path.last()) {
            (Some(a), Some(b)) => Span::new(a.span.start, b.span.end),
            _ => self.span,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub struct StructDecl {
    pub name: Ident,
    pub fields: Vec<(Ident, TypeExpr)>,
    pub span: Span,
    pub origin: Origin,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ConstDecl {
    pub name: Ident,
    pub ty: Option<TypeExpr>,
    pub value: Expr,
    pub span: Span,
    pub origin: Origin,
}

#[derive(Clone, Debug, PartialEq)]
pub struct ParamDecl {
    pub name: Ident,
    /// `inout`: the callee may assign it; the caller passes a variable.
    pub inout: bool,
    pub ty: TypeExpr,
}

#[derive(Clone, Debug, PartialEq)]
pub struct FnDecl {
    pub name: Ident,
    pub params: Vec<ParamDecl>,
    pub ret: Option<TypeExpr>,
    pub body: Block,
    pub span: Span,
    pub origin: Origin,
}

#[derive(Clone, Debug, PartialEq)]
pub struct Block {
    pub stmts: Vec<Stmt>,
    pub span: Span,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Rem,
    Eq,
    Ne,
    Lt,
    Le,
    Gt,
    Ge,
    And,
    Or,
    BitAnd,
    BitOr,
    BitXor,
    Shl,
    Shr,
}

impl BinOp {
    pub fn symbol(self) -> &'static str {
        use BinOp::*;
        match self {
            Add => "+",
            Sub => "-",
            Mul => "*",
            Div => "/",
            Rem => "%",
            Eq => "==",
            Ne => "!=",
            Lt => "<",
            Le => "<=",
            Gt => ">",
            Ge => ">=",
            And => "&&",
            Or => "||",
            BitAnd => "&",
            BitOr => "|",
            BitXor => "^",
            Shl => "<<",
            Shr => ">>",
        }
    }

    /// Binding power: higher binds tighter.
    pub fn precedence(self) -> u8 {
        use BinOp::*;
        match self {
            Or => 1,
            And => 2,
            BitOr => 3,
            BitXor => 4,
            BitAnd => 5,
            Eq | Ne => 6,
            Lt | Le | Gt | Ge => 7,
            Shl | Shr => 8,
            Add | Sub => 9,
            Mul | Div | Rem => 10,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnOp {
    Neg,
    Not,
    BitNot,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum IntSuffix {
    None,
    I,
    U,
}

#[derive(Clone, Debug, PartialEq)]
pub enum ExprKind {
    /// A float literal: its value, and whether it has the `f` suffix (an `f32`; without it,
    /// an abstract float).
    Float(f64, bool),
    Int(u64, IntSuffix),
    Bool(bool),
    Name(String),
    /// `feature.NAME`
    Feature(Ident),
    Unary(UnOp, Box<Expr>),
    Binary(BinOp, Box<Expr>, Box<Expr>),
    Member(Box<Expr>, Ident),
    Index(Box<Expr>, Box<Expr>),
    Call {
        callee: Ident,
        generics: Vec<TypeExpr>,
        args: Vec<Expr>,
    },
    /// `if c { a } else { b }` as a value.
    If(Box<Expr>, Box<Expr>, Box<Expr>),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Expr {
    pub kind: ExprKind,
    pub span: Span,
}

impl Expr {
    /// Height of the expression tree (a literal is 1), computed without recursion so that
    /// it is safe on any tree.
    pub fn depth(&self) -> usize {
        let mut deepest = 0;
        let mut stack = vec![(self, 1usize)];
        while let Some((e, d)) = stack.pop() {
            deepest = deepest.max(d);
            match &e.kind {
                ExprKind::Unary(_, a) | ExprKind::Member(a, _) => stack.push((a, d + 1)),
                ExprKind::Binary(_, a, b) | ExprKind::Index(a, b) => {
                    stack.push((a, d + 1));
                    stack.push((b, d + 1));
                }
                ExprKind::If(c, a, b) => {
                    stack.extend([(&**c, d + 1), (&**a, d + 1), (&**b, d + 1)]);
                }
                ExprKind::Call { args, .. } => stack.extend(args.iter().map(|a| (a, d + 1))),
                ExprKind::Float(..)
                | ExprKind::Int(..)
                | ExprKind::Bool(_)
                | ExprKind::Name(_)
                | ExprKind::Feature(_) => {}
            }
        }
        deepest
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum StmtKind {
    Let {
        name: Ident,
        ty: Option<TypeExpr>,
        init: Expr,
    },
    Var {
        name: Ident,
        ty: Option<TypeExpr>,
        init: Option<Expr>,
    },
    If {
        cond: Expr,
        then: Block,
        /// A `Block` or another `If`.
        otherwise: Option<Box<Stmt>>,
    },
    For {
        var: Ident,
        from: Expr,
        to: Expr,
        body: Block,
    },
    Return(Option<Expr>),
    Break,
    Continue,
    Discard,
    Assign {
        target: Expr,
        op: Option<BinOp>,
        value: Expr,
    },
    Expr(Expr),
    Block(Block),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Stmt {
    pub kind: StmtKind,
    pub span: Span,
}
