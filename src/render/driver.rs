//! What is known about the driver under the renderer. One problem so far: Mesa's llvmpipe before
//! 23 (Debian 12 ships 22.3) leaks memory every frame drawn with a vertex shader that runs the
//! light loop (the per-vertex and per-face models): about 100–200 KiB a frame, inside the
//! driver, with no GPU object created by shadelab (docs/reliability.md). Mesa 25 does not.

/// The first Mesa release whose llvmpipe was seen not to leak (25 measured; 23 is the bound the
/// docs give, as nothing between was measured to leak).
pub const FIRST_GOOD_MESA: u32 = 23;

/// The major version of Mesa from a driver line: 25 from "Mesa 25.0.7-2~bpo12+1 (LLVM 15.0.6)";
/// `None` for another driver.
pub fn mesa_major(driver_info: &str) -> Option<u32> {
    let (_, after) = driver_info.split_once("Mesa ")?;
    after.split('.').next()?.trim().parse().ok()
}

/// "llvmpipe (LLVM 15.0.6, 256 bits), driver llvmpipe, Mesa 25.0.7-2~bpo12+1 (LLVM 15.0.6)":
/// the adapter and driver line shadelab prints.
pub fn driver_line(info: &wgpu::AdapterInfo) -> String {
    format!(
        "{} ({:?}), driver {}, {}",
        info.name, info.backend, info.driver, info.driver_info
    )
}

/// A sentence for the user when the driver is one with a known problem, else `None`.
pub fn driver_warning(info: &wgpu::AdapterInfo) -> Option<String> {
    let llvmpipe = info.name.contains("llvmpipe") || info.driver.contains("llvmpipe");
    let major = mesa_major(&info.driver_info)?;
    (llvmpipe && major < FIRST_GOOD_MESA).then(|| leak_warning(&info.driver_info))
}

fn leak_warning(driver_info: &str) -> String {
    format!(
        "this driver ({driver_info}, llvmpipe) leaks memory every frame with the per-vertex and \
         per-face models (Gouraud, Gouraud-Blinn, Flat); use Mesa {FIRST_GOOD_MESA} or later \
         (on Debian 12: `sudo bash .ci/setup` installs Mesa 25 from bookworm-backports)"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn info(name: &str, driver_info: &str) -> wgpu::AdapterInfo {
        wgpu::AdapterInfo {
            name: name.into(),
            driver: "llvmpipe".into(),
            driver_info: driver_info.into(),
            ..wgpu::AdapterInfo::new(wgpu::DeviceType::Cpu, wgpu::Backend::Vulkan)
        }
    }

    #[test]
    fn mesa_versions_are_read_from_the_driver_line() {
        assert_eq!(mesa_major("Mesa 25.0.7-2~bpo12+1 (LLVM 15.0.6)"), Some(25));
        assert_eq!(mesa_major("Mesa 22.3.6"), Some(22));
        assert_eq!(mesa_major("NVIDIA 550.54"), None);
    }

    #[test]
    fn only_an_old_llvmpipe_gets_the_warning() {
        let old = driver_warning(&info("llvmpipe (LLVM 15.0.6, 256 bits)", "Mesa 22.3.6"));
        assert!(old.is_some_and(|w| w.contains("Mesa 22.3.6") && w.contains("Mesa 23")));
        let new = info("llvmpipe (LLVM 15.0.6, 256 bits)", "Mesa 25.0.7-2~bpo12+1");
        assert_eq!(driver_warning(&new), None);
        let other = wgpu::AdapterInfo {
            driver: "NVIDIA".into(),
            ..info("NVIDIA H100", "550.54")
        };
        assert_eq!(driver_warning(&other), None);
    }
}
