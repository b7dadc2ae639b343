//! Function bodies: a block of straight-line code for some expressions, with the arguments it
//! reads destructured, the parameters it reads converted, and its operations counted.

use super::block::{emit, Block};
use super::counts::OpCount;
use super::locals::Locals;
use super::names::user_ident;
use super::recursive::chosen;
use crate::model::Model;
use crate::recursive::Tables;
use crate::statics::Symbolic;
use crate::sym::{Graph, Id, VarId};
use proc_macro2::{Ident, Literal, TokenStream};
use quote::quote;

/// Which inputs a generated function takes besides `q`.
#[derive(Clone, Copy)]
pub struct Inputs {
    pub multipliers: bool,
    pub wrenches: bool,
    /// A floating base's pose, `base: &Isometry3<T>`.
    pub base: bool,
}

impl Inputs {
    /// `q` only.
    pub const NONE: Inputs = Inputs {
        multipliers: false,
        wrenches: false,
        base: false,
    };
}

/// What writing the bodies of one robot needs, and the operation counts written so far.
pub struct Codegen<'a> {
    pub model: &'a Model,
    pub sym: &'a Symbolic,
    pub locals: Locals,
    /// Operation counts by function name, in the order the bodies were written.
    pub ops: Vec<(String, OpCount)>,
    /// The scalar type: the struct's own parameter, or `T` on each method of an `f64` struct.
    pub scalar: Ident,
    /// Whether the struct is generic over its scalar.
    pub generic_struct: bool,
    /// The recursive form's tables (`None` for `form = straight` or variable kinematics).
    pub tables: Option<Tables>,
    /// Whether a function was written as a loop over the tables (then every function takes
    /// its trigonometry from `math::kernel`, as the loops do: see `trig`).
    pub loops: bool,
    /// The most angles one body evaluates at once (its `sin_cos_array`): from
    /// [`KERNEL_FROM_ANGLES`](super::trig::KERNEL_FROM_ANGLES) on, every function of the robot
    /// takes its trigonometry from `math::kernel` too (see `trig`).
    pub widest_trig: usize,
}

/// A `usize` literal without suffix.
pub fn usize_lit(n: usize) -> Literal {
    Literal::usize_unsuffixed(n)
}

impl Codegen<'_> {
    /// A function body computing `roots`, wrapped by `finish` into the return value; its
    /// operations are counted under `fname` (added up when several bodies share a name).
    pub fn body(
        &mut self,
        fname: &str,
        roots: &[Id],
        inputs: Inputs,
        finish: impl FnOnce(&[TokenStream]) -> TokenStream,
    ) -> TokenStream {
        let l = &self.locals;
        let block: Block = emit(&self.sym.graph, roots, &l.vars, &l.reserved);
        self.widest_trig = self.widest_trig.max(block.ops.sin_cos);
        match self.ops.iter_mut().find(|(n, _)| n == fname) {
            Some((_, o)) => o.add(&block.ops),
            None => self.ops.push((fname.to_string(), block.ops)),
        }
        let destructure = self.arguments(&block, inputs);
        let params = self.parameters(&block);
        let mut statements = block.statements;
        // Several zero entries (sparse Jacobians) read one `zero` instead of converting 0 each.
        let zeros = roots.iter().filter(|&&r| r == Graph::ZERO).count();
        let mut root_tokens = block.roots;
        let l = &self.locals;
        if zeros > 1 {
            let (zero, num) = (&l.zero, &l.vars.num);
            statements.push(quote!(let #zero = #num(0.0);));
            for (tokens, _) in root_tokens
                .iter_mut()
                .zip(roots)
                .filter(|(_, &r)| r == Graph::ZERO)
            {
                *tokens = quote!(#zero);
            }
        }
        let result = finish(&root_tokens);
        let convert = if block.uses_constants {
            let (num, t) = (&l.vars.num, &self.scalar);
            quote!(let #num = __cs::math::num::<#t>;)
        } else {
            quote!()
        };
        quote! {
            #destructure
            #(#params)*
            #convert
            #(#statements)*
            #result
        }
    }

    /// `straight`, the body just written under `fname`, or the recursive form's body from
    /// `recursive` when the model's form (or that body's size) asks for a loop and the
    /// tables allow it; the operation count follows the body.
    pub fn recursive_instead(
        &mut self,
        fname: &str,
        straight: TokenStream,
        recursive: impl FnOnce(&Tables) -> Option<(TokenStream, OpCount)>,
    ) -> TokenStream {
        let Some(tables) = &self.tables else {
            return straight;
        };
        let Some((_, ops)) = self.ops.iter_mut().find(|(n, _)| n == fname) else {
            return straight;
        };
        match recursive(tables) {
            Some((body, count)) if chosen(self.model.form, ops, &count) => {
                *ops = count;
                self.loops = true;
                body
            }
            _ => straight,
        }
    }

    /// The arguments the block reads, destructured in one statement before any user-named
    /// local exists: `let [[q1, _]] = q.data.0;`.
    fn arguments(&self, block: &Block, inputs: Inputs) -> TokenStream {
        let (v, l) = (&self.sym.vars, &self.locals);
        let used = |var: VarId| block.used_vars.contains(&var);
        let names = |count: usize, var: &dyn Fn(usize) -> VarId, local: &[Ident]| {
            let names = (0..count).map(|i| {
                if used(var(i)) {
                    let id = &local[i];
                    quote!(#id)
                } else {
                    quote!(_)
                }
            });
            quote!([[#(#names),*]])
        };
        let mut pats = Vec::new();
        let mut vals = Vec::new();
        if (0..v.coords).any(|i| used(v.coord(i))) {
            pats.push(names(v.coords, &|i| v.coord(i), &l.coords));
            vals.push(quote!(q.data.0));
        }
        if inputs.multipliers && (0..v.constraints).any(|i| used(v.multiplier(i))) {
            pats.push(names(v.constraints, &|i| v.multiplier(i), &l.multipliers));
            vals.push(quote!(lambda.data.0));
        }
        if inputs.wrenches && !l.wrenches.is_empty() {
            let names = l.wrenches.iter().enumerate().map(|(s, w)| {
                if (0..6).any(|k| used(v.wrench(s, k))) {
                    quote!(#w)
                } else {
                    quote!(_)
                }
            });
            pats.push(quote!([#(#names),*]));
            vals.push(quote!(wrenches));
        }
        if inputs.base && v.base {
            let rotation_used = (0..9).any(|e| used(v.base_rotation(e / 3, e % 3)));
            if rotation_used {
                // Column-major storage: `data.0[c][r]` is entry (r, c).
                let columns = (0..3).map(|c| {
                    let entries = (0..3).map(|r| {
                        let id = &l.base_rotation[3 * r + c];
                        if used(v.base_rotation(r, c)) {
                            quote!(#id)
                        } else {
                            quote!(_)
                        }
                    });
                    quote!([#(#entries),*])
                });
                pats.push(quote!([#(#columns),*]));
                vals.push(quote!(
                    base.rotation.to_rotation_matrix().into_inner().data.0
                ));
            }
            if (0..3).any(|k| used(v.base_translation(k))) {
                pats.push(names(3, &|k| v.base_translation(k), &l.base_translation));
                vals.push(quote!(base.translation.vector.data.0));
            }
        }
        match pats.len() {
            0 => quote!(),
            1 => {
                let (p, x) = (&pats[0], &vals[0]);
                quote!(let #p = #x;)
            }
            _ => quote!(let (#(#pats),*) = (#(#vals),*);),
        }
    }

    /// `let l1 = num(self.l1);` for every parameter the block reads (the field itself on a
    /// struct generic over its scalar).
    fn parameters(&self, block: &Block) -> Vec<TokenStream> {
        let v = &self.sym.vars;
        (0..v.params)
            .filter(|&i| block.used_vars.contains(&v.param(i)))
            .map(|i| {
                let id = user_ident(&self.model.params[i]);
                if self.generic_struct {
                    quote!(let #id = self.#id;)
                } else {
                    let t = &self.scalar;
                    quote!(let #id = __cs::math::num::<#t>(self.#id);)
                }
            })
            .collect()
    }

    /// A `rows × cols` matrix of expressions (row-major) as an `SMatrix`, written as `layout`
    /// says (the expressions are emitted in the same order either way).
    pub fn matrix_in(
        &mut self,
        fname: &str,
        mut roots: Vec<Id>,
        (rows, cols, layout): (usize, usize, Layout),
        inputs: Inputs,
    ) -> TokenStream {
        debug_assert_eq!(roots.len(), rows * cols);
        if roots.iter().all(|&r| r == Graph::ZERO) {
            roots.clear();
        }
        let t = self.scalar.clone();
        let zero = self.locals.zero.clone();
        self.body(fname, &roots, inputs, move |r| match layout {
            Layout::Rows => matrix_tokens(&t, r, rows, cols),
            Layout::Columns => column_tokens(&t, &zero, r, rows, cols),
        })
    }
}

/// How a generated matrix is written.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// Row by row, `__cs::math::matrix([[row 0], …])`: a fixed base's matrices.
    Rows,
    /// Column by column, `__cs::math::matrix_from_columns([[column 0], …])`, nalgebra's own
    /// storage order: a floating base's, whose `6 × (6 + n)` Jacobians `matrix` wrote twice
    /// (its transpose, a copy of every entry, was not inlined). A column of zeros is
    /// `[zero; rows]`.
    Columns,
}

/// A `rows × cols` matrix of emitted entries (row-major) written column by column.
fn column_tokens(
    t: &Ident,
    zero: &Ident,
    entries: &[TokenStream],
    rows: usize,
    cols: usize,
) -> TokenStream {
    if entries.is_empty() {
        return matrix_tokens(t, entries, rows, cols);
    }
    let zero_tokens = quote!(#zero).to_string();
    let columns = (0..cols).map(|c| {
        let column: Vec<&TokenStream> = (0..rows).map(|r| &entries[r * cols + c]).collect();
        if rows > 1 && column.iter().all(|e| e.to_string() == zero_tokens) {
            let n = usize_lit(rows);
            quote!([#zero; #n])
        } else {
            quote!([#(#column),*])
        }
    });
    quote!(__cs::math::matrix_from_columns([#(#columns),*]))
}

/// A `rows × cols` matrix of emitted entries (row-major); an empty one (no constraints)
/// still needs its shape: `zeros()`.
pub fn matrix_tokens(t: &Ident, entries: &[TokenStream], rows: usize, cols: usize) -> TokenStream {
    if entries.is_empty() {
        let (rl, cl) = (usize_lit(rows), usize_lit(cols));
        return quote!(__cs::nalgebra::SMatrix::<#t, #rl, #cl>::zeros());
    }
    let rs = entries.chunks(cols.max(1)).map(|row| quote!([#(#row),*]));
    quote!(__cs::math::matrix([#(#rs),*]))
}
