//! Where in a frame a pass runs. A frame is prepared once (its scene, its size and the draw
//! modes it will show), then recorded for each view: the pre-passes, once per prepared frame;
//! the scene pass; then the post-passes, into the view's target.

/// The stage a feature's pass runs in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Stage {
    /// Before the scene pass, into the feature's own targets, once per prepared frame: what
    /// the scene pass reads (the shadow maps, SSAO's occlusion).
    Pre,
    /// Inside the scene pass, after the scene's objects, with its depth: what is drawn over
    /// them or instead of them (the wireframe, the radiosity views' patch mesh).
    Scene,
    /// After the scene pass, into the same target, for each view: what is added to its image
    /// (the radiosity views' indirect light; tone mapping next).
    Post,
}

impl Stage {
    /// In the order a frame records them.
    pub const ALL: [Stage; 3] = [Stage::Pre, Stage::Scene, Stage::Post];

    pub fn name(self) -> &'static str {
        match self {
            Stage::Pre => "pre-pass",
            Stage::Scene => "scene pass",
            Stage::Post => "post-pass",
        }
    }
}
