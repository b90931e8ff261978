//! A recursive-descent parser for the lesson's TeX subset.
//!
//! Tokens are read lazily from the source, because a few commands (`\text`,
//! `\operatorname`, `\begin`) take their argument as raw text rather than as
//! maths. Plain brackets are paired while parsing, so an unbalanced `(` in a
//! formula is caught at build time instead of rendering lopsided.

use crate::node::{Align, Class, Node, Op, finish_row};
use crate::symbols::{ACCENTS, FUNCTIONS, blackboard, symbol};

type Result<T> = std::result::Result<T, String>;

/// Parses a whole formula into the children of its `<math>` element.
pub(crate) fn parse(tex: &str) -> Result<Vec<Node>> {
    let mut p = Parser {
        src: tex,
        pos: 0,
        open: Vec::new(),
        roman: 0,
    };
    let row = p.parse_row()?;
    match p.next()? {
        Tok::End => Ok(row),
        other => Err(format!("unexpected {}", other.describe())),
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Tok<'a> {
    Char(char),
    /// A control sequence, without its backslash: a letter run or one symbol.
    Cmd(&'a str),
    End,
}

impl Tok<'_> {
    fn describe(&self) -> String {
        match self {
            Tok::Char(c) => format!("`{c}`"),
            Tok::Cmd(name) => format!("`\\{name}`"),
            Tok::End => "end of formula".to_owned(),
        }
    }
}

/// The kinds of bracket pair the parser matches.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Delim {
    Paren,
    Bracket,
    Brace,
    Angle,
    Bar,
    DoubleBar,
}

impl Delim {
    fn chars(self) -> (&'static str, &'static str) {
        match self {
            Delim::Paren => ("(", ")"),
            Delim::Bracket => ("[", "]"),
            Delim::Brace => ("{", "}"),
            Delim::Angle => ("⟨", "⟩"),
            Delim::Bar => ("|", "|"),
            Delim::DoubleBar => ("‖", "‖"),
        }
    }

    fn opened_by(tok: Tok<'_>) -> Option<Delim> {
        Some(match tok {
            Tok::Char('(') => Delim::Paren,
            Tok::Char('[') => Delim::Bracket,
            Tok::Cmd("{") => Delim::Brace,
            Tok::Cmd("langle") => Delim::Angle,
            Tok::Char('|') | Tok::Cmd("lvert") => Delim::Bar,
            Tok::Cmd("|" | "lVert") => Delim::DoubleBar,
            _ => return None,
        })
    }

    fn closed_by(self, tok: Tok<'_>) -> bool {
        matches!(
            (self, tok),
            (Delim::Paren, Tok::Char(')'))
                | (Delim::Bracket, Tok::Char(']'))
                | (Delim::Brace, Tok::Cmd("}"))
                | (Delim::Angle, Tok::Cmd("rangle"))
                | (Delim::Bar, Tok::Char('|') | Tok::Cmd("rvert"))
                | (Delim::DoubleBar, Tok::Cmd("|" | "rVert"))
        )
    }
}

/// What encloses the row being parsed, innermost last. Groups are recorded so a
/// `|` inside `{…}` is never taken as closing a `|` outside it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Enclosure {
    Group,
    Fence(Delim),
}

#[derive(Debug)]
struct Parser<'a> {
    src: &'a str,
    pos: usize,
    open: Vec<Enclosure>,
    /// Inside `\mathrm{…}`: letters are upright and runs of them form one word.
    roman: u32,
}

impl<'a> Parser<'a> {
    /// The next token and the position just after it, without consuming it.
    fn peek_at(&self) -> (Tok<'a>, usize) {
        let rest = &self.src[self.pos..];
        let start = self.pos + (rest.len() - rest.trim_start().len());
        let mut chars = self.src[start..].chars();
        let Some(c) = chars.next() else {
            return (Tok::End, start);
        };
        if c != '\\' {
            return (Tok::Char(c), start + c.len_utf8());
        }
        let after = start + 1;
        let tail = &self.src[after..];
        let letters = tail.len()
            - tail
                .trim_start_matches(|c: char| c.is_ascii_alphabetic())
                .len();
        if letters > 0 {
            return (Tok::Cmd(&tail[..letters]), after + letters);
        }
        match tail.chars().next() {
            Some(s) => (Tok::Cmd(&tail[..s.len_utf8()]), after + s.len_utf8()),
            // A lone trailing backslash: reported as the command "\".
            None => (Tok::Cmd(""), after),
        }
    }

    fn peek(&self) -> Tok<'a> {
        self.peek_at().0
    }

    fn next(&mut self) -> Result<Tok<'a>> {
        let (tok, end) = self.peek_at();
        self.pos = end;
        Ok(tok)
    }

    fn expect(&mut self, want: Tok<'_>, context: &str) -> Result<()> {
        let got = self.next()?;
        if got == want {
            Ok(())
        } else {
            Err(format!(
                "expected {} {context}, found {}",
                want.describe(),
                got.describe()
            ))
        }
    }

    /// Reads `{…}` as raw text (for `\text`, `\operatorname`, `\begin`).
    fn raw_group(&mut self, command: &str) -> Result<&'a str> {
        self.expect(Tok::Char('{'), &format!("after `\\{command}`"))?;
        let start = self.pos;
        let mut depth = 0usize;
        for (i, c) in self.src[start..].char_indices() {
            match c {
                '{' => depth += 1,
                '}' if depth == 0 => {
                    self.pos = start + i + 1;
                    return Ok(&self.src[start..start + i]);
                }
                '}' => depth -= 1,
                _ => {}
            }
        }
        Err(format!("unclosed `{{` after `\\{command}`"))
    }

    /// True if the bar token `tok` closes the innermost bar pair: it must match
    /// the pair's kind and follow something that can end an absolute value.
    fn closes_bar(&self, tok: Tok<'_>, row: &[Node]) -> bool {
        let Some(Enclosure::Fence(d @ (Delim::Bar | Delim::DoubleBar))) = self.open.last() else {
            return false;
        };
        if !d.closed_by(tok) {
            return false;
        }
        let last = row
            .iter()
            .rev()
            .map(Node::class)
            .find(|c| *c != Class::Space);
        matches!(last, Some(Class::Ord | Class::Close | Class::Fenced))
    }

    /// Parses atoms until a token that ends a row (a closing brace or bracket,
    /// `&`, `\\`, `\end`, `\right` or the end), which is left for the caller.
    fn parse_row(&mut self) -> Result<Vec<Node>> {
        let mut row = Vec::new();
        loop {
            let tok = self.peek();
            match tok {
                Tok::End
                | Tok::Char('}' | '&' | ')' | ']')
                | Tok::Cmd("\\" | "end" | "right" | "}" | "rangle" | "rvert" | "rVert") => break,
                Tok::Char('|') | Tok::Cmd("|") if self.closes_bar(tok, &row) => break,
                _ => {}
            }
            let atom = self.parse_scripted()?;
            let is_func = atom.class() == Class::Func;
            row.push(atom);
            if is_func {
                row.push(Node::Apply { space_after: false });
            }
        }
        Ok(finish_row(row))
    }

    /// One atom with any sub- and superscripts and primes that follow it.
    fn parse_scripted(&mut self) -> Result<Node> {
        let base = self.parse_primary(true)?;
        let mut sub = None;
        let mut sup: Option<Node> = None;
        let mut primes = String::new();
        loop {
            match self.peek() {
                Tok::Char('_') => {
                    self.next()?;
                    if sub.is_some() {
                        return Err("double subscript".to_owned());
                    }
                    sub = Some(self.parse_argument()?);
                }
                Tok::Char('^') => {
                    self.next()?;
                    if sup.is_some() {
                        return Err("double superscript".to_owned());
                    }
                    sup = Some(self.parse_argument()?);
                }
                Tok::Char('\'') => {
                    self.next()?;
                    if sup.is_some() {
                        return Err("prime after a superscript".to_owned());
                    }
                    primes.push('′');
                }
                _ => break,
            }
        }
        if !primes.is_empty() {
            sup = Some(Node::Op(Op::tight(&primes)));
        }
        if sub.is_none() && sup.is_none() {
            return Ok(base);
        }
        Ok(Node::Scripts {
            base: Box::new(base),
            sub: sub.map(Box::new),
            sup: sup.map(Box::new),
        })
    }

    /// A command or script argument: a braced group, or else a single token
    /// (so `\frac12` is one half, as in TeX).
    fn parse_argument(&mut self) -> Result<Node> {
        if self.peek() == Tok::Char('{') {
            self.next()?;
            return self.parse_group_body();
        }
        self.parse_primary(false)
    }

    /// The inside of a `{…}` group whose opening brace has been consumed.
    fn parse_group_body(&mut self) -> Result<Node> {
        self.open.push(Enclosure::Group);
        let row = self.parse_row()?;
        self.open.pop();
        self.expect(Tok::Char('}'), "to close a group")?;
        Ok(Node::Row(row))
    }

    /// One atom without scripts. With `merge`, digit runs become one number and
    /// (inside `\mathrm`) letter runs one word; arguments read single tokens.
    fn parse_primary(&mut self, merge: bool) -> Result<Node> {
        let tok = self.peek();
        if let Some(delim) = Delim::opened_by(tok) {
            self.next()?;
            return self.parse_fenced(delim);
        }
        match tok {
            Tok::End => Err("missing argument at end of formula".to_owned()),
            Tok::Char(c) => self.parse_char(c, merge),
            Tok::Cmd(name) => {
                self.next()?;
                self.parse_command(name)
            }
        }
    }

    fn parse_char(&mut self, c: char, merge: bool) -> Result<Node> {
        let start =
            self.pos + (self.src[self.pos..].len() - self.src[self.pos..].trim_start().len());
        match c {
            '0'..='9' | '.' => {
                let tail = &self.src[start..];
                let len = if merge { number_len(tail) } else { 1 };
                if c == '.' && len == 1 {
                    self.next()?;
                    return Ok(Node::Op(Op::tight(".")));
                }
                self.pos = start + len;
                Ok(Node::Number(tail[..len].to_owned()))
            }
            'a'..='z' | 'A'..='Z' => {
                let tail = &self.src[start..];
                let len = if merge && self.roman > 0 {
                    tail.len()
                        - tail
                            .trim_start_matches(|c: char| c.is_ascii_alphabetic())
                            .len()
                } else {
                    1
                };
                self.pos = start + len;
                Ok(Node::Ident {
                    text: tail[..len].to_owned(),
                    upright: self.roman > 0,
                })
            }
            '{' => {
                self.next()?;
                self.parse_group_body()
            }
            '^' | '_' => Ok(Node::Row(Vec::new())),
            _ => {
                self.next()?;
                let op = match c {
                    '+' => Op::new("+", Class::Bin),
                    '-' => Op::new("−", Class::Bin),
                    '*' => Op::new("∗", Class::Bin),
                    '=' => Op::new("=", Class::Rel),
                    '>' => Op::new(">", Class::Rel),
                    ':' => Op::new(":", Class::Rel),
                    ',' => Op::new(",", Class::Punct),
                    ';' => Op::new(";", Class::Punct),
                    '!' => Op::new("!", Class::Close),
                    '/' => Op::tight("/"),
                    '~' => return Ok(Node::Space("0.3333em")),
                    '°' => {
                        return Ok(Node::Ident {
                            text: "°".to_owned(),
                            upright: true,
                        });
                    }
                    _ => return Err(format!("unsupported character `{c}`")),
                };
                Ok(Node::Op(op))
            }
        }
    }

    /// A bracketed group whose opening token has been consumed: plain brackets
    /// keep their natural size, as TeX draws them.
    fn parse_fenced(&mut self, delim: Delim) -> Result<Node> {
        self.open.push(Enclosure::Fence(delim));
        let body = self.parse_row()?;
        self.open.pop();
        let close = self.next()?;
        if !delim.closed_by(close) {
            let (open, want) = delim.chars();
            return Err(format!(
                "unbalanced `{open}`: expected `{want}`, found {}",
                close.describe()
            ));
        }
        let (open, close) = delim.chars();
        let fence = |text: &str, class| {
            Some(Op {
                stretchy: Some(false),
                ..Op::new(text, class)
            })
        };
        Ok(Node::Fenced {
            open: fence(open, Class::Open),
            body: Box::new(Node::Row(body)),
            close: fence(close, Class::Close),
        })
    }

    fn parse_command(&mut self, name: &'a str) -> Result<Node> {
        if let Some(node) = symbol(name) {
            return Ok(node);
        }
        if FUNCTIONS.contains(&name) {
            return Ok(Node::Func(name.to_owned()));
        }
        if let Some(&(_, mark)) = ACCENTS.iter().find(|(n, _)| *n == name) {
            let base = self.parse_argument()?;
            return Ok(Node::Accent {
                base: Box::new(base),
                mark,
            });
        }
        match name {
            "frac" | "tfrac" | "dfrac" => {
                let num = self.parse_argument()?;
                let den = self.parse_argument()?;
                Ok(Node::Frac {
                    num: Box::new(num),
                    den: Box::new(den),
                    display: match name {
                        "tfrac" => Some(false),
                        "dfrac" => Some(true),
                        _ => None,
                    },
                })
            }
            "sqrt" => Ok(Node::Sqrt(Box::new(self.parse_argument()?))),
            "mathrm" => {
                self.roman += 1;
                let arg = self.parse_argument();
                self.roman -= 1;
                arg
            }
            "text" | "textrm" | "mbox" => Ok(Node::Text(self.raw_group(name)?.to_owned())),
            "operatorname" => {
                let word = self.raw_group(name)?.trim();
                if word.is_empty() || !word.chars().all(|c| c.is_ascii_alphanumeric()) {
                    return Err(format!("`\\operatorname` needs a plain name, not `{word}`"));
                }
                Ok(Node::Func(word.to_owned()))
            }
            "mathbb" => {
                let letter = self.raw_group(name)?.trim();
                let c = blackboard(letter).ok_or_else(|| {
                    format!("`\\mathbb` takes one capital letter, not `{letter}`")
                })?;
                Ok(Node::Ident {
                    text: c.to_string(),
                    upright: false,
                })
            }
            "left" => self.parse_left(),
            "big" | "bigl" | "bigr" | "Big" | "Bigl" | "Bigr" | "bigg" | "biggl" | "biggr"
            | "Bigg" | "Biggl" | "Biggr" => self.parse_big(name),
            "begin" => {
                let env = self.raw_group(name)?;
                self.parse_environment(env)
            }
            "" => Err("lone `\\` at end of formula".to_owned()),
            "\\" | "end" | "right" | "}" | "rangle" | "rvert" | "rVert" => {
                Err(format!("unexpected `\\{name}`"))
            }
            _ => Err(format!("unknown command `\\{name}`")),
        }
    }

    /// The delimiter after `\left` or `\right`; `None` for the invisible `.`.
    fn sized_delimiter(&mut self, command: &str) -> Result<Option<&'static str>> {
        let tok = self.next()?;
        Ok(Some(match tok {
            Tok::Char('.') => return Ok(None),
            Tok::Char('(') => "(",
            Tok::Char(')') => ")",
            Tok::Char('[') => "[",
            Tok::Char(']') => "]",
            Tok::Char('|') | Tok::Cmd("lvert" | "rvert") => "|",
            Tok::Cmd("|" | "lVert" | "rVert") => "‖",
            Tok::Cmd("{") => "{",
            Tok::Cmd("}") => "}",
            Tok::Cmd("langle") => "⟨",
            Tok::Cmd("rangle") => "⟩",
            other => {
                return Err(format!(
                    "`\\{command}` needs a delimiter, found {}",
                    other.describe()
                ));
            }
        }))
    }

    /// `\bigl(` and friends: one delimiter at a fixed, larger size. These are
    /// not paired (TeX does not pair them either); the brackets inside still are.
    fn parse_big(&mut self, name: &str) -> Result<Node> {
        let (size, class) = match name.strip_suffix('l') {
            Some(stem) => (stem, Class::Open),
            None => match name.strip_suffix('r') {
                Some(stem) => (stem, Class::Close),
                None => (name, Class::Ord),
            },
        };
        // The heights TeX's plain format gives these sizes, in em.
        let size = match size {
            "big" => "1.2em",
            "Big" => "1.623em",
            "bigg" => "2.047em",
            _ => "2.470em",
        };
        let text = self
            .sized_delimiter(name)?
            .ok_or_else(|| format!("`\\{name}` needs a visible delimiter, not `.`"))?;
        // Not being first or last in a row, the brackets would otherwise get
        // an operator's spacing; TeX sets them tight against their contents.
        Ok(Node::Op(Op {
            stretchy: Some(true),
            size: Some(size),
            lspace: Some("0"),
            rspace: Some("0"),
            ..Op::new(text, class)
        }))
    }

    /// `\left X … \right Y`: brackets that stretch to their contents.
    fn parse_left(&mut self) -> Result<Node> {
        let open = self.sized_delimiter("left")?;
        self.open.push(Enclosure::Group);
        let body = self.parse_row()?;
        self.open.pop();
        self.expect(Tok::Cmd("right"), "to match `\\left`")?;
        let close = self.sized_delimiter("right")?;
        let fence = |text: Option<&str>, class| {
            text.map(|t| Op {
                stretchy: Some(true),
                ..Op::new(t, class)
            })
        };
        Ok(Node::Fenced {
            open: fence(open, Class::Open),
            body: Box::new(Node::Row(body)),
            close: fence(close, Class::Close),
        })
    }

    fn parse_environment(&mut self, env: &str) -> Result<Node> {
        let (open, close, align) = match env {
            "matrix" => (None, None, Align::Center),
            "pmatrix" => (Some("("), Some(")"), Align::Center),
            "bmatrix" => (Some("["), Some("]"), Align::Center),
            "Bmatrix" => (Some("{"), Some("}"), Align::Center),
            "vmatrix" => (Some("|"), Some("|"), Align::Center),
            "Vmatrix" => (Some("‖"), Some("‖"), Align::Center),
            "aligned" => (None, None, Align::RightLeft),
            "cases" => (Some("{"), None, Align::Left),
            _ => return Err(format!("unknown environment `{env}`")),
        };
        self.open.push(Enclosure::Group);
        let mut rows = Vec::new();
        let mut cells = Vec::new();
        loop {
            cells.push(Node::Row(self.parse_row()?));
            match self.next()? {
                Tok::Char('&') => {}
                Tok::Cmd("\\") => rows.push(std::mem::take(&mut cells)),
                Tok::Cmd("end") => {
                    let end = self.raw_group("end")?;
                    if end != env {
                        return Err(format!("`\\begin{{{env}}}` closed by `\\end{{{end}}}`"));
                    }
                    rows.push(cells);
                    break;
                }
                other => {
                    return Err(format!("unexpected {} in `{env}`", other.describe()));
                }
            }
        }
        self.open.pop();
        // A trailing `\\` before `\end` leaves one empty cell, not a real row.
        if rows
            .last()
            .is_some_and(|r| matches!(r.as_slice(), [Node::Row(c)] if c.is_empty()))
            && rows.len() > 1
        {
            rows.pop();
        }
        let table = Node::Table { align, rows };
        if open.is_none() && close.is_none() {
            return Ok(table);
        }
        let fence = |text: Option<&str>, class| text.map(|t| Op::new(t, class));
        Ok(Node::Fenced {
            open: fence(open, Class::Open),
            body: Box::new(table),
            close: fence(close, Class::Close),
        })
    }
}

/// Length of the number at the start of `s`: digits with at most one decimal
/// point that is followed by a digit (so "2." in "2.\," stays "2" then ".").
fn number_len(s: &str) -> usize {
    let bytes = s.as_bytes();
    let mut i = 0;
    let mut seen_point = false;
    while i < bytes.len() {
        match bytes[i] {
            b'0'..=b'9' => i += 1,
            b'.' if !seen_point && bytes.get(i + 1).is_some_and(u8::is_ascii_digit) => {
                seen_point = true;
                i += 1;
            }
            _ => break,
        }
    }
    i.max(1)
}
