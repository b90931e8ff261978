//! The commands of the supported TeX subset that stand for a single symbol.
//!
//! Kept as plain tables so adding a symbol is one line, and so an unknown
//! command is simply "not in a table", which the parser reports by name.

use crate::node::{Class, Node, Op};

/// Lower-case Greek: italic, as in TeX.
const GREEK_LOWER: &[(&str, char)] = &[
    ("alpha", 'α'),
    ("beta", 'β'),
    ("gamma", 'γ'),
    ("delta", 'δ'),
    ("epsilon", 'ϵ'),
    ("varepsilon", 'ε'),
    ("zeta", 'ζ'),
    ("eta", 'η'),
    ("theta", 'θ'),
    ("vartheta", 'ϑ'),
    ("iota", 'ι'),
    ("kappa", 'κ'),
    ("lambda", 'λ'),
    ("mu", 'μ'),
    ("nu", 'ν'),
    ("xi", 'ξ'),
    ("pi", 'π'),
    ("rho", 'ρ'),
    ("sigma", 'σ'),
    ("tau", 'τ'),
    ("upsilon", 'υ'),
    ("phi", 'ϕ'),
    ("varphi", 'φ'),
    ("chi", 'χ'),
    ("psi", 'ψ'),
    ("omega", 'ω'),
];

/// Upper-case Greek: upright, as in TeX (MathML would italicise a lone letter).
const GREEK_UPPER: &[(&str, char)] = &[
    ("Gamma", 'Γ'),
    ("Delta", 'Δ'),
    ("Theta", 'Θ'),
    ("Lambda", 'Λ'),
    ("Xi", 'Ξ'),
    ("Pi", 'Π'),
    ("Sigma", 'Σ'),
    ("Phi", 'Φ'),
    ("Psi", 'Ψ'),
    ("Omega", 'Ω'),
];

/// Ordinary symbols written as identifiers: (name, character, upright).
const ORDINARY: &[(&str, char, bool)] = &[
    ("ell", 'ℓ', false),
    // TeX's ∂ is the slanted math-italic glyph, which a plain <mi> gives.
    ("partial", '∂', false),
    ("nabla", '∇', true),
    ("infty", '∞', false),
    ("top", '⊤', true),
    ("perp", '⊥', true),
    ("emptyset", '∅', true),
    ("degree", '°', true),
    ("prime", '′', true),
];

const BINARY: &[(&str, &str)] = &[
    ("cdot", "⋅"),
    ("times", "×"),
    ("pm", "±"),
    ("mp", "∓"),
    ("circ", "∘"),
    ("ast", "∗"),
];

const RELATION: &[(&str, &str)] = &[
    ("approx", "≈"),
    ("ne", "≠"),
    ("neq", "≠"),
    ("le", "≤"),
    ("leq", "≤"),
    ("ge", "≥"),
    ("geq", "≥"),
    ("lt", "<"),
    ("gt", ">"),
    ("ll", "≪"),
    ("gg", "≫"),
    ("to", "→"),
    ("rightarrow", "→"),
    ("leftarrow", "←"),
    ("mapsto", "↦"),
    ("Rightarrow", "⇒"),
    ("implies", "⟹"),
    ("iff", "⟺"),
    ("in", "∈"),
    ("notin", "∉"),
    ("subset", "⊂"),
    ("subseteq", "⊆"),
    ("equiv", "≡"),
    ("sim", "∼"),
    ("propto", "∝"),
    ("coloneqq", "≔"),
];

/// Horizontal spaces, widths as in TeX's math mode.
const SPACES: &[(&str, &str)] = &[
    (",", "0.1667em"),
    (":", "0.2222em"),
    (">", "0.2222em"),
    (";", "0.2778em"),
    (" ", "0.3333em"),
    ("quad", "1em"),
    ("qquad", "2em"),
];

/// Operator names set upright and followed by function application.
pub(crate) const FUNCTIONS: &[&str] = &[
    "sin", "cos", "tan", "cot", "sec", "csc", "arcsin", "arccos", "arctan", "sinh", "cosh", "tanh",
    "exp", "ln", "log", "det", "dim", "ker", "max", "min", "sup", "inf", "lim", "arg",
];

/// Accent commands and the spacing mark placed over their argument.
pub(crate) const ACCENTS: &[(&str, char)] = &[
    ("dot", '\u{2d9}'),
    ("ddot", '\u{a8}'),
    ("hat", '^'),
    ("bar", '\u{af}'),
    ("tilde", '~'),
    ("vec", '→'),
];

/// The node for a symbol command, or `None` if `name` is not one.
pub(crate) fn symbol(name: &str) -> Option<Node> {
    if let Some(&(_, c)) = GREEK_LOWER.iter().find(|(n, _)| *n == name) {
        return Some(ident(c, false));
    }
    if let Some(&(_, c)) = GREEK_UPPER.iter().find(|(n, _)| *n == name) {
        return Some(ident(c, true));
    }
    if let Some(&(_, c, upright)) = ORDINARY.iter().find(|(n, _, _)| *n == name) {
        return Some(ident(c, upright));
    }
    if let Some(&(_, s)) = BINARY.iter().find(|(n, _)| *n == name) {
        return Some(Node::Op(Op::new(s, Class::Bin)));
    }
    if let Some(&(_, s)) = RELATION.iter().find(|(n, _)| *n == name) {
        return Some(Node::Op(Op::new(s, Class::Rel)));
    }
    if let Some(&(_, w)) = SPACES.iter().find(|(n, _)| *n == name) {
        return Some(Node::Space(w));
    }
    let node = match name {
        // TeX's \colon is punctuation: no space before, a thick one after.
        "colon" => Node::Op(Op {
            lspace: Some("0"),
            rspace: Some("0.2778em"),
            ..Op::new(":", Class::Punct)
        }),
        "ldots" | "dots" => Node::Op(Op::tight("…")),
        "cdots" => Node::Op(Op::tight("⋯")),
        "vdots" => Node::Op(Op::tight("⋮")),
        "ddots" => Node::Op(Op::tight("⋱")),
        "%" | "#" | "&" | "_" | "$" => Node::Op(Op::tight(name)),
        _ => return None,
    };
    Some(node)
}

/// A blackboard-bold capital, as `\mathbb{R}` writes it.
pub(crate) fn blackboard(letter: &str) -> Option<char> {
    // Five of these live in the Letterlike Symbols block, not in the
    // Mathematical Alphanumeric block with the rest.
    let c = match letter {
        "C" => 'ℂ',
        "H" => 'ℍ',
        "N" => 'ℕ',
        "P" => 'ℙ',
        "Q" => 'ℚ',
        "R" => 'ℝ',
        "Z" => 'ℤ',
        _ => {
            let mut chars = letter.chars();
            let (Some(c), None) = (chars.next(), chars.next()) else {
                return None;
            };
            if !c.is_ascii_uppercase() {
                return None;
            }
            char::from_u32(0x1D538 + (c as u32 - 'A' as u32))?
        }
    };
    Some(c)
}

fn ident(c: char, upright: bool) -> Node {
    Node::Ident {
        text: c.to_string(),
        upright,
    }
}
