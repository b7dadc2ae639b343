//! Token-tree mutations for the fuzzer: a derive input as a tree of tokens, and edits that
//! keep it a well-formed token stream (deletions, duplications, swaps, weird numbers,
//! near-miss names, truncation, regrouping, splices of other inputs and of random text).

use proc_macro2::{Delimiter, Group, Ident, Literal, Punct, Spacing, Span, TokenStream, TokenTree};
use statics_reference::SplitMix64;

/// A token tree whose groups can be edited in place.
#[derive(Clone, Debug)]
pub enum Tok {
    Leaf(TokenTree),
    Group(Delimiter, Vec<Tok>),
}

pub fn tree(ts: TokenStream) -> Vec<Tok> {
    ts.into_iter()
        .map(|t| match t {
            TokenTree::Group(g) => Tok::Group(g.delimiter(), tree(g.stream())),
            other => Tok::Leaf(other),
        })
        .collect()
}

pub fn stream(toks: &[Tok]) -> TokenStream {
    toks.iter()
        .map(|t| match t {
            Tok::Leaf(l) => l.clone(),
            Tok::Group(d, inner) => TokenTree::Group(Group::new(*d, stream(inner))),
        })
        .collect()
}

/// Numbers that stress parsing and folding: huge, tiny, subnormal, exact quarter turns,
/// integers past `i32`, suffixes, and non-numbers.
const NUMBERS: &[&str] = &[
    "0",
    "0.0",
    "1",
    "2",
    "-1.0",
    "1e308",
    "1.7976931348623157e308",
    "1e309",
    "1e200",
    "1e-200",
    "1e-320",
    "5e-324",
    "1e-12",
    "1.5707963267948966",
    "3.141592653589793",
    "2147483647",
    "2147483648",
    "4294967296",
    "123456789012345678901234567890",
    "1e10f64",
    "1.5f32",
    "3u8",
    "0x10",
    "1_000.5",
    "'a'",
    "\"text\"",
    "b'x'",
    "true",
    "NAN",
    "inf",
    "f64::NAN",
    "1e200 * 1e200",
    "1.0 / 0.0",
    "0.0 / 0.0",
    "-1e308 - 1e308",
    "sqrt(-1.0)",
    "powi(1e200, 2)",
    "powi(2.0, 2147483647)",
    "powi(0.0, -1)",
    "1e300 * 1e300 * 0.0",
    "- 1e308",
    "(((1.0)))",
];

/// Words of the attribute grammar, for near misses and substitutions.
const WORDS: &[&str] = &[
    "statics",
    "link",
    "joint",
    "frame",
    "wrench",
    "constraint",
    "contact",
    "closure",
    "distance",
    "coupling",
    "gravity",
    "mass",
    "com",
    "parent",
    "child",
    "axis",
    "xyz",
    "rpy",
    "revolute",
    "prismatic",
    "fixed",
    "continuous",
    "x",
    "y",
    "z",
    "sin",
    "cos",
    "sqrt",
    "powi",
    "plane",
    "sphere",
    "cylinder",
    "surface",
    "offset",
    "radius",
    "inside",
    "bilateral",
    "frames",
    "axes",
    "align",
    "length",
    "source",
    "ratio",
    "through",
    "urdf",
    "f64",
    "f32",
    "struct",
    "self",
    "crate",
    "q",
    "lambda",
    "wrenches",
    "__cs",
    "base",
    "ee",
    "tip",
];

/// Bytes for random text that might still tokenize.
const BYTES: &[u8] = b"()[]{},.=+-*/:;#!<>&|'\"_0123456789eExyzqlmabc \n";

pub struct Mutator<'a> {
    pub rng: SplitMix64,
    /// Other inputs, for splices.
    pub corpus: &'a [Vec<Tok>],
}

impl Mutator<'_> {
    fn pick(&mut self, n: usize) -> usize {
        (self.rng.next_u64() % n.max(1) as u64) as usize
    }

    fn parse(&mut self, text: &str) -> Vec<Tok> {
        text.parse::<TokenStream>().map(tree).unwrap_or_default()
    }

    /// A random list of tokens in `toks` (the top level or the inside of some group), reached
    /// by walking down into groups.
    /// The two outer levels (the item, and the inside of `#[...]`) are rarely chosen: edits
    /// there mostly make inputs that are no derive input at all.
    fn list<'t>(&mut self, toks: &'t mut Vec<Tok>, depth: usize) -> &'t mut Vec<Tok> {
        let groups: Vec<usize> = (0..toks.len())
            .filter(|&i| matches!(toks[i], Tok::Group(..)))
            .collect();
        let stop = if depth < 2 { 16 } else { 3 };
        if groups.is_empty() || self.pick(stop) == 0 {
            return toks;
        }
        let i = groups[self.pick(groups.len())];
        match &mut toks[i] {
            Tok::Group(_, inner) => self.list(inner, depth + 1),
            Tok::Leaf(_) => unreachable!("a group index"),
        }
    }

    fn near_miss(&mut self, word: &str) -> String {
        let mut c: Vec<char> = word.chars().collect();
        match self.pick(7) {
            0 if c.len() > 1 => {
                let k = self.pick(c.len());
                c.remove(k);
            }
            1 => {
                let k = self.pick(c.len());
                c.insert(k, c[k]);
            }
            2 if c.len() > 1 => {
                let k = self.pick(c.len() - 1);
                c.swap(k, k + 1);
            }
            3 => c = c.iter().map(|ch| ch.to_ascii_uppercase()).collect(),
            4 => c.push(['_', '2', 's'][self.pick(3)]),
            _ => return WORDS[self.pick(WORDS.len())].to_string(),
        }
        let s: String = c.into_iter().collect();
        let valid = s.starts_with(|ch: char| ch.is_ascii_alphabetic() || ch == '_') && s != "_";
        if valid {
            s
        } else {
            "r#x".to_string()
        }
    }

    fn random_text(&mut self) -> String {
        let n = 1 + self.pick(8);
        (0..n)
            .map(|_| BYTES[self.pick(BYTES.len())] as char)
            .collect()
    }

    /// One edit somewhere in `toks`.
    /// One fuzz case's worth of edits: 1 to 4 mutations, more rarely the more of them.
    pub fn edit(&mut self, toks: &mut Vec<Tok>) {
        let edits = 1 + (self.rng.next_u64().trailing_ones() as usize).min(3);
        for _ in 0..edits {
            self.mutate(toks);
        }
    }

    pub fn mutate(&mut self, toks: &mut Vec<Tok>) {
        let op = self.pick(16);
        // A splice from elsewhere: a random subtree of this or another input.
        let donor = if op == 14 {
            let src = self.corpus[self.pick(self.corpus.len())].clone();
            let mut src = src;
            let l = self.list(&mut src, 0).clone();
            l.get(self.pick(l.len())).cloned()
        } else {
            None
        };
        let text = match op {
            11 => Some(self.random_text()),
            4 | 5 => Some(NUMBERS[self.pick(NUMBERS.len())].to_string()),
            _ => None,
        };
        let extra = text.as_deref().map(|t| self.parse(t)).unwrap_or_default();
        let l = self.list(toks, 0);
        let n = l.len();
        let i = self.pick(n);
        let mut rng = SplitMix64::new(self.rng.next_u64());
        let mut pick = |n: usize| (rng.next_u64() % n.max(1) as u64) as usize;
        match op {
            0 | 1 if n > 0 => {
                l.remove(i);
            }
            2 if n > 0 => {
                let t = l[i].clone();
                l.insert(i, t);
            }
            3 if n > 1 => l.swap(i, (i + 1) % n),
            4 => {
                // Replace a literal (or any token) by a weird number or expression.
                let at = (0..n)
                    .find(|&k| matches!(l[(i + k) % n], Tok::Leaf(TokenTree::Literal(_))))
                    .map_or(i, |k| (i + k) % n);
                if at < n {
                    l.remove(at);
                }
                for (k, t) in extra.into_iter().enumerate() {
                    l.insert((at + k).min(l.len()), t);
                }
            }
            5 => {
                for (k, t) in extra.into_iter().enumerate() {
                    l.insert((i + k).min(l.len()), t);
                }
            }
            6 | 7 if n > 0 => {
                let at = (0..n)
                    .find(|&k| matches!(l[(i + k) % n], Tok::Leaf(TokenTree::Ident(_))))
                    .map(|k| (i + k) % n);
                if let Some(at) = at {
                    let word = match &l[at] {
                        Tok::Leaf(TokenTree::Ident(w)) => w.to_string(),
                        _ => unreachable!("an identifier"),
                    };
                    let w = self.near_miss(&word);
                    let new = w.parse::<TokenStream>().map(tree).unwrap_or_default();
                    l.splice(at..=at, new);
                }
            }
            8 if n > 0 => {
                let p = [
                    '=', ',', '.', '-', '+', '*', '/', ':', ';', '#', '!', '&', '<', '>',
                ][pick(14)];
                l[i] = Tok::Leaf(TokenTree::Punct(Punct::new(p, Spacing::Alone)));
            }
            9 => l.truncate(i),
            10 if n > 0 => {
                if let Tok::Group(d, _) = &mut l[i] {
                    *d = [
                        Delimiter::Parenthesis,
                        Delimiter::Bracket,
                        Delimiter::Brace,
                        Delimiter::None,
                    ][pick(4)];
                } else {
                    let t = l.remove(i);
                    l.insert(i, Tok::Group(Delimiter::Parenthesis, vec![t]));
                }
            }
            11 => {
                for (k, t) in extra.into_iter().enumerate() {
                    l.insert((i + k).min(l.len()), t);
                }
            }
            12 if n > 0 => {
                // Unwrap a group: splice its tokens in its place.
                if let Tok::Group(_, inner) = l[i].clone() {
                    l.splice(i..=i, inner);
                }
            }
            13 if n > 0 => {
                // A literal built directly, as another macro could pass it (negative or odd).
                let v = [-1.5, -0.0, 1e-310, f64::MAX, f64::MIN_POSITIVE, -1e308][pick(6)];
                l[i] = Tok::Leaf(TokenTree::Literal(Literal::f64_unsuffixed(v)));
            }
            14 => {
                if let Some(d) = donor {
                    l.insert(i.min(l.len()), d);
                }
            }
            _ if n > 0 => {
                // Rename a token to a fresh or existing-looking name.
                let w = WORDS[pick(WORDS.len())];
                l[i] = Tok::Leaf(TokenTree::Ident(Ident::new(w, Span::call_site())));
            }
            _ => {}
        }
    }
}
