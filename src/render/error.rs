#[derive(Clone, Debug, thiserror::Error)]
pub enum RenderError {
    #[error(
        "no GPU adapter found (backends tried: {backends}). On a machine without a GPU install a \
         software Vulkan driver: `apt-get install mesa-vulkan-drivers` (Debian/Ubuntu)"
    )]
    NoAdapter { backends: String },
    #[error("the GPU adapter {adapter} refused to create a device: {source}")]
    RequestDevice {
        adapter: String,
        source: wgpu::RequestDeviceError,
    },
    #[error("render size {width}×{height} is not drawable: each side must be 1..={max}")]
    BadSize { width: u32, height: u32, max: u32 },
    #[error("the scene has {count} objects; the renderer draws at most {max}")]
    TooManyObjects { count: usize, max: usize },
    #[error(
        "the mesh {mesh} needs a {bytes}-byte buffer, more than this GPU allows ({max} bytes); \
         lower its detail"
    )]
    MeshTooLarge { mesh: String, bytes: u64, max: u64 },
    #[error(
        "shadow map resolution {resolution} is beyond this GPU's limit of {max} texels per side \
         (max_texture_dimension_2d); choose {max} or less"
    )]
    ShadowResolution { resolution: u32, max: u32 },
    #[error("the shadow maps need {layers} layers, more than this GPU allows ({max})")]
    ShadowLayers { layers: u32, max: u32 },
    #[error(
        "hemicube resolution {resolution} is not available: choose a power of two from 16 to \
         {max} (this GPU's largest, as its id texture is 3 × {max} texels tall)"
    )]
    HemicubeResolution { resolution: u32, max: u32 },
    /// The scene's environment cannot be read or prepared: the scene draws without it.
    #[error("{0}; the scene is drawn without it")]
    Environment(String),
    #[error("reading the image back from the GPU failed: {0}")]
    Readback(String),
    /// The device refused to create GPU objects (its validation error, caught in an error
    /// scope; the message names what was being made).
    #[error("{0}")]
    Create(String),
    /// The frame would take more GPU memory than the budget allows (nothing was made).
    #[error(transparent)]
    OverBudget(#[from] crate::render::memory_budget::budget::OverBudget),
    /// The device could not allocate what was asked (caught in an out-of-memory error scope).
    #[error(
        "the GPU ran out of memory while {what}: {message}; lower the size or the shadow-map \
         resolution, or set a smaller --gpu-memory budget so such frames are refused before \
         they are made"
    )]
    OutOfMemory { what: String, message: String },
}

impl RenderError {
    /// Whether a frame whose prepare returned this is still drawable: the feature that failed
    /// is off for it and everything else is prepared (the scene is drawn without the
    /// environment it names). Other errors leave nothing to draw.
    pub fn leaves_frame_drawable(&self) -> bool {
        matches!(self, RenderError::Environment(_))
    }
}
