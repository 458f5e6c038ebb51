use std::path::{Path, PathBuf};

/// Why a mesh could not be made. Only OBJ files fail; the built-in kinds always generate.
/// Every variant names the file; its message reads "FILE: what is wrong".
#[derive(Debug, thiserror::Error)]
pub enum MeshError {
    /// The file does not exist (or the path is empty).
    #[error("{}: no such file", path.display())]
    Missing { path: PathBuf },
    /// The file exists but could not be read, or is a directory.
    #[error("{}: cannot read it: {error}", path.display())]
    Unreadable {
        path: PathBuf,
        error: std::io::Error,
    },
    /// The file is bigger than [`super::ObjLimits::bytes`]; checked before reading it.
    #[error(
        "{}: {bytes} bytes, over the {limit}-byte limit for OBJ files",
        path.display()
    )]
    TooLarge {
        path: PathBuf,
        bytes: u64,
        limit: u64,
    },
    /// The file is not an OBJ file at all: binary data, or text with no faces.
    #[error("{}: not an OBJ file: {reason}", path.display())]
    NotObj { path: PathBuf, reason: String },
    /// An OBJ statement that could not be read, at `line` (1-based) where it is known.
    #[error("{}{}: {message}", path.display(), line.map(|l| format!(":{l}")).unwrap_or_default())]
    Parse {
        path: PathBuf,
        line: Option<usize>,
        message: String,
    },
    /// More vertices (`v` lines) or triangles than [`super::ObjLimits`] allows; counted before
    /// the model is built.
    #[error("{}: {count} {what}, over the limit of {limit}", path.display())]
    TooComplex {
        path: PathBuf,
        what: &'static str,
        count: usize,
        limit: usize,
    },
    /// Faces that span nothing: every vertex at one point.
    #[error("{}: {reason}", path.display())]
    Degenerate { path: PathBuf, reason: String },
}

impl MeshError {
    /// The file the error is about.
    pub fn path(&self) -> &Path {
        match self {
            MeshError::Missing { path }
            | MeshError::Unreadable { path, .. }
            | MeshError::TooLarge { path, .. }
            | MeshError::NotObj { path, .. }
            | MeshError::Parse { path, .. }
            | MeshError::TooComplex { path, .. }
            | MeshError::Degenerate { path, .. } => path,
        }
    }
}
