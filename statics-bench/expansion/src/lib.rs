//! One `#[derive(ConstrainedStatics)]` per feature, for timing the derive (see
//! `../expansion_time.py`). With no feature the crate is empty: the baseline.
#![allow(dead_code)]

#[cfg(any(
    feature = "chain-2",
    feature = "chain-4",
    feature = "chain-8",
    feature = "chain-16",
    feature = "chain-32",
    feature = "chain-48",
    feature = "panda"
))]
use constrained_statics::ConstrainedStatics;

#[cfg(feature = "chain-2")]
#[derive(ConstrainedStatics)]
#[statics(urdf = "../robots/chain_2.urdf")]
struct Chain2;

#[cfg(feature = "chain-4")]
#[derive(ConstrainedStatics)]
#[statics(urdf = "../robots/chain_4.urdf")]
struct Chain4;

#[cfg(feature = "chain-8")]
#[derive(ConstrainedStatics)]
#[statics(urdf = "../robots/chain_8.urdf")]
struct Chain8;

#[cfg(feature = "chain-16")]
#[derive(ConstrainedStatics)]
#[statics(urdf = "../robots/chain_16.urdf")]
struct Chain16;

#[cfg(feature = "chain-32")]
#[derive(ConstrainedStatics)]
#[statics(urdf = "../robots/chain_32.urdf")]
struct Chain32;

#[cfg(feature = "chain-48")]
#[derive(ConstrainedStatics)]
#[statics(urdf = "../robots/chain_48.urdf")]
struct Chain48;

#[cfg(feature = "panda")]
#[derive(ConstrainedStatics)]
#[statics(urdf = "../../tests/robots/panda.urdf")]
struct Panda;
