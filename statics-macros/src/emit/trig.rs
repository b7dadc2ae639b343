//! One robot's trigonometry from one kernel: when any of its functions is a loop over tables
//! (which takes its sines and cosines from `math::kernel` on every build), or evaluates
//! [`KERNEL_FROM_ANGLES`] angles or more at once, every function's `math::sin_cos_array`,
//! `sin_cos`, `sin` and `cos` become `math::kernel::…`, so an angle's sine has the same bits in
//! `g` and in every Jacobian.

use proc_macro2::{Group, Ident, TokenStream, TokenTree};

/// From this many angles in one function on, the robot takes its trigonometry from the kernel.
/// The runtime's kernel runs such arrays in 4 AVX lanes when a default build finds AVX at run
/// time (its `WIDE_FROM`, the same 3), where it beats libm's call per angle even in place in
/// straight-line code: on an AMD EPYC the Panda's `g` (6 angles) took 0.68 of the time of its
/// copy with libm, its hand Jacobian 0.77 (`docs/performance.md` §7). Robots of 1 or 2 angles
/// (the seed's 2R) keep libm on the default build.
pub const KERNEL_FROM_ANGLES: usize = 3;

/// The functions of `math` that have a `math::kernel` twin.
const TWINS: [&str; 4] = ["sin_cos_array", "sin_cos", "sin", "cos"];

/// `tokens` with every `math :: f` of [`TWINS`] written `math :: kernel :: f`.
pub fn from_kernel(tokens: TokenStream) -> TokenStream {
    let mut out: Vec<TokenTree> = Vec::new();
    for tree in tokens {
        match tree {
            TokenTree::Group(g) => {
                let mut group = Group::new(g.delimiter(), from_kernel(g.stream()));
                group.set_span(g.span());
                out.push(TokenTree::Group(group));
            }
            TokenTree::Ident(f) if TWINS.iter().any(|t| f == t) && after_math(&out) => {
                let kernel = Ident::new("kernel", f.span());
                out.push(TokenTree::Ident(kernel));
                out.extend(quote::quote!(::));
                out.push(TokenTree::Ident(f));
            }
            other => out.push(other),
        }
    }
    out.into_iter().collect()
}

/// Whether the last tokens are `math ::`.
fn after_math(out: &[TokenTree]) -> bool {
    match out {
        [.., TokenTree::Ident(m), TokenTree::Punct(a), TokenTree::Punct(b)] => {
            m == "math" && a.as_char() == ':' && b.as_char() == ':'
        }
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use quote::quote;

    #[test]
    fn only_the_math_twins_are_rewritten() {
        let before = quote! {
            let ([s], [c]) = __cs::math::sin_cos_array([q1]);
            let x = __cs::math::sin(q2) + __cs::math::cos(q2) + __cs::math::sqrt(q3);
            let (a, b) = { __cs::math::sin_cos(q4) };
            let sin = other::sin(q5) + sin(q6);
        };
        let after = quote! {
            let ([s], [c]) = __cs::math::kernel::sin_cos_array([q1]);
            let x = __cs::math::kernel::sin(q2) + __cs::math::kernel::cos(q2) + __cs::math::sqrt(q3);
            let (a, b) = { __cs::math::kernel::sin_cos(q4) };
            let sin = other::sin(q5) + sin(q6);
        };
        assert_eq!(from_kernel(before).to_string(), after.to_string());
    }
}
