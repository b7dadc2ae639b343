//! placeholder
use proc_macro::TokenStream;
#[proc_macro_derive(ConstrainedStatics, attributes(statics))]
pub fn derive(input: TokenStream) -> TokenStream { let _ = input; TokenStream::new() }
