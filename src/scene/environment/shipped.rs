//! The environments shipped in `assets/environments/` (Poly Haven HDRIs, CC0; the folder's
//! README says where from and how they were converted), built into the binary so that they work
//! without the source tree and in a browser.

use std::path::Path;

use serde::{Deserialize, Serialize};

use super::{EnvironmentError, LoadedEnvironment, environment_from_bytes};

/// A shipped environment, by name: `shipped(studio)` in a scene file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ShippedEnvironment {
    Studio,
    Sunset,
    Park,
    Sky,
    Lobby,
}

impl ShippedEnvironment {
    pub const ALL: [ShippedEnvironment; 5] = [
        ShippedEnvironment::Studio,
        ShippedEnvironment::Sunset,
        ShippedEnvironment::Park,
        ShippedEnvironment::Sky,
        ShippedEnvironment::Lobby,
    ];

    /// Its name, as in files and as its file is called (`studio` → `studio.exr`).
    pub fn name(self) -> &'static str {
        match self {
            ShippedEnvironment::Studio => "studio",
            ShippedEnvironment::Sunset => "sunset",
            ShippedEnvironment::Park => "park",
            ShippedEnvironment::Sky => "sky",
            ShippedEnvironment::Lobby => "lobby",
        }
    }

    /// The file's bytes (512×256 half-float RGB, ZIP-compressed OpenEXR).
    pub fn bytes(self) -> &'static [u8] {
        match self {
            ShippedEnvironment::Studio => include_bytes!("../../../assets/environments/studio.exr"),
            ShippedEnvironment::Sunset => include_bytes!("../../../assets/environments/sunset.exr"),
            ShippedEnvironment::Park => include_bytes!("../../../assets/environments/park.exr"),
            ShippedEnvironment::Sky => include_bytes!("../../../assets/environments/sky.exr"),
            ShippedEnvironment::Lobby => include_bytes!("../../../assets/environments/lobby.exr"),
        }
    }

    /// Decodes it (a few milliseconds in release).
    pub fn load(self) -> Result<LoadedEnvironment, EnvironmentError> {
        let path = format!("assets/environments/{}.exr", self.name());
        environment_from_bytes(self.bytes(), Path::new(&path))
    }
}
