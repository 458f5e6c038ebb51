//! Radiosity against analytic results: form factors (GPU hemicube, CPU ray cast), the furnace,
//! reciprocity on the Cornell box. One test binary: each costs CI about 40 s to link.

#[path = "../common/mod.rs"]
mod common;

mod hemicube;
