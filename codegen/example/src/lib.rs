//! The guide's example of generating code for your own function: `src/attitude.rs` declares
//! an attitude law, `build.rs` generates it, and this crate is the generated code.
#![no_std]
include!(concat!(env!("OUT_DIR"), "/attitude.rs"));
