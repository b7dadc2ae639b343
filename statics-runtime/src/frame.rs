//! Typed handles to a robot's frames.

use core::fmt;
use core::hash::{Hash, Hasher};
use core::marker::PhantomData;

/// A handle to one frame (a link or a declared frame) of robot `R`.
///
/// Obtained from `R::frame("name")`; it is `Copy` and passed by value. The robot type is part of
/// the handle, so a frame of one robot cannot be handed to another one by mistake, and the
/// generated functions need no run-time check of its index.
pub struct FrameId<R: ?Sized> {
    index: u16,
    robot: PhantomData<fn() -> R>,
}

impl<R: ?Sized> FrameId<R> {
    /// Used by generated code only: frames are numbered in `FRAME_NAMES` order.
    #[doc(hidden)]
    pub const fn __new(index: u16) -> Self {
        FrameId {
            index,
            robot: PhantomData,
        }
    }

    /// Position of this frame in the robot's `FRAME_NAMES`.
    pub const fn index(self) -> usize {
        self.index as usize
    }
}

impl<R: ?Sized> Clone for FrameId<R> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<R: ?Sized> Copy for FrameId<R> {}
impl<R: ?Sized> PartialEq for FrameId<R> {
    fn eq(&self, other: &Self) -> bool {
        self.index == other.index
    }
}
impl<R: ?Sized> Eq for FrameId<R> {}
impl<R: ?Sized> Hash for FrameId<R> {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.index.hash(state);
    }
}
impl<R: ?Sized> fmt::Debug for FrameId<R> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "FrameId({})", self.index)
    }
}
