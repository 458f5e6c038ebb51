//! The budget a frame's GPU memory is checked against, and the sentence that refuses one over it.

pub(super) const MIB: u64 = 1 << 20;
pub(super) const GIB: u64 = 1 << 30;

/// Where a budget came from, for the sentence that refuses a frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BudgetOrigin {
    /// [`GpuMemoryBudget::SOFTWARE_DEFAULT`]: the adapter renders on the CPU, in this
    /// process's memory.
    SoftwareDefault,
    /// [`GpuMemoryBudget::HARDWARE_DEFAULT`].
    HardwareDefault,
    /// Chosen by the user.
    Chosen,
}

/// The most GPU memory one frame's textures and buffers may take.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct GpuMemoryBudget {
    pub bytes: u64,
    pub origin: BudgetOrigin,
}

impl GpuMemoryBudget {
    /// On a software adapter (llvmpipe, SwiftShader, WARP) the GPU's memory is the machine's.
    pub const SOFTWARE_DEFAULT: u64 = GIB;
    /// On a GPU: within what integrated GPUs of today share and discrete ones have.
    pub const HARDWARE_DEFAULT: u64 = 4 * GIB;

    /// The default for `adapter`'s kind.
    pub fn for_adapter(adapter: &wgpu::AdapterInfo) -> Self {
        if adapter.device_type == wgpu::DeviceType::Cpu {
            Self {
                bytes: Self::SOFTWARE_DEFAULT,
                origin: BudgetOrigin::SoftwareDefault,
            }
        } else {
            Self {
                bytes: Self::HARDWARE_DEFAULT,
                origin: BudgetOrigin::HardwareDefault,
            }
        }
    }

    /// A budget the user chose.
    pub fn chosen(bytes: u64) -> Self {
        Self {
            bytes,
            origin: BudgetOrigin::Chosen,
        }
    }

    /// `Ok` when `needs` fit; otherwise why not, with the costliest part and its remedy.
    pub fn check(&self, needs: &[Need]) -> Result<(), OverBudget> {
        let needed = needs.iter().map(|n| n.bytes).sum();
        if needed <= self.bytes {
            return Ok(());
        }
        let largest = needs
            .iter()
            .max_by_key(|n| n.bytes)
            .cloned()
            .unwrap_or_else(|| Need {
                what: "the frame".into(),
                bytes: needed,
                remedy: "lower the render size",
            });
        Err(OverBudget {
            needed,
            budget: *self,
            largest,
        })
    }

    fn describe(&self) -> String {
        let why = match self.origin {
            BudgetOrigin::SoftwareDefault => "the default on a software adapter",
            BudgetOrigin::HardwareDefault => "the default on a GPU",
            BudgetOrigin::Chosen => "as chosen",
        };
        format!("{} ({why}; --gpu-memory sets it)", bytes(self.bytes))
    }
}

/// A frame the budget refuses.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error(
    "this needs {} of GPU memory, over the budget of {}: most of it is {} = {}; {}",
    bytes(*needed), budget.describe(), largest.what, bytes(largest.bytes), largest.remedy
)]
pub struct OverBudget {
    pub needed: u64,
    pub budget: GpuMemoryBudget,
    pub largest: Need,
}

/// One part of a frame's memory.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Need {
    /// What it is, with the numbers that make its size.
    pub what: String,
    pub bytes: u64,
    /// The setting that lowers it.
    pub remedy: &'static str,
}

/// `n` bytes as people read them: "2.25 GiB", "64.0 MiB".
pub fn bytes(n: u64) -> String {
    if n >= GIB {
        format!("{:.2} GiB", n as f64 / GIB as f64)
    } else {
        format!("{:.1} MiB", n as f64 / MIB as f64)
    }
}

/// Reads a size as `--gpu-memory` takes it: a number of MiB, or with a unit (`512MiB`, `2GiB`,
/// `1.5G`; `M`/`MB`/`MiB` and `G`/`GB`/`GiB` all count in powers of two).
pub fn parse_bytes(text: &str) -> Result<u64, String> {
    let text = text.trim();
    let split = text
        .find(|c: char| !(c.is_ascii_digit() || c == '.'))
        .unwrap_or(text.len());
    let (number, unit) = text.split_at(split);
    if number.is_empty() {
        return Err(format!("'{text}' is not a size: write e.g. 512MiB or 2GiB"));
    }
    let scale = match unit.trim().to_ascii_lowercase().as_str() {
        "" | "m" | "mb" | "mib" => MIB,
        "g" | "gb" | "gib" => GIB,
        other => {
            return Err(format!(
                "unknown unit '{other}' in '{text}': write MiB or GiB, e.g. 512MiB or 2GiB"
            ));
        }
    };
    let value: f64 = number
        .parse()
        .map_err(|_| format!("'{text}' is not a size: write e.g. 512MiB or 2GiB"))?;
    let bytes = value * scale as f64;
    if !(bytes.is_finite() && bytes >= MIB as f64) {
        return Err(format!("'{text}' is less than 1 MiB"));
    }
    if bytes > (1u64 << 50) as f64 {
        return Err(format!("'{text}' is more than any GPU has"));
    }
    Ok(bytes as u64)
}
