//! GPU memory: what a frame's textures and buffers will take, estimated from the scene and the
//! view before anything is made, against a budget.
//!
//! Every value of a scene can be legal while the whole asks for more than the device has: six
//! casting point lights with 4096² shadow maps want 36 layers of 64 MiB. wgpu reports such an
//! allocation as an out-of-memory error (a panic when nobody catches it), and a software adapter
//! takes the bytes from the process's own memory. So the renderer adds up what it would make
//! and refuses a frame over the budget with a sentence naming the costliest part and the
//! setting that lowers it. wgpu tells no adapter's memory size, so the budget is a documented
//! default per kind of adapter, which the user can change (`--gpu-memory`).

pub(crate) mod budget;
pub(crate) mod estimate;

pub use budget::{BudgetOrigin, GpuMemoryBudget, Need, OverBudget, bytes, parse_bytes};
pub use estimate::{GpuMemoryEstimate, ViewPlan};
