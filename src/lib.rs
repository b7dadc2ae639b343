//! placeholder facade
pub use statics_macros::ConstrainedStatics;
pub use statics_runtime::*;
#[doc(hidden)]
pub mod __private {
    pub use statics_runtime::math;
    pub use statics_runtime::nalgebra;
    pub use statics_runtime::{ConstrainedStatics, FrameId, Wrench};
}
