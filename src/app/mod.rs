//! The explorer window (eframe). Under construction in this working tree.
pub fn run(_args: &crate::cli::WindowArgs) -> anyhow::Result<()> {
    anyhow::bail!("the window is being built")
}
