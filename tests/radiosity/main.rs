//! Radiosity, as one test binary (each binary costs CI about 40 s to build and link): against
//! analytic results — the form factor of parallel squares and the furnace (closed forms) by both
//! methods, reciprocity and the energy bounds on the Cornell box — the scenes that cannot be
//! solved, the renderer's views of a solution, the window's Radiosity section, and
//! `shadelab radiosity` end to end.

#[path = "../common/mod.rs"]
mod common;

mod analytic;
mod bad_scenes;
mod cli;
mod cornell;
mod hemicube;
mod interrupt;
mod scenes;
mod views;
mod window;
