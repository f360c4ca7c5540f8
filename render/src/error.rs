//! Errors of headless rendering.

/// What can go wrong when rendering offscreen.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// No graphics adapter (GPU or software rasteriser) could be found.
    #[error("no graphics adapter available: {0}")]
    NoAdapter(String),
    /// The adapter refused to create a device.
    #[error("could not create a device on adapter {adapter}: {message}")]
    Device {
        /// Adapter name.
        adapter: String,
        /// The driver's reason.
        message: String,
    },
    /// The GPU reported a validation or out-of-memory error.
    #[error("GPU error: {0}")]
    Gpu(String),
    /// Reading the image back from the GPU failed.
    #[error("reading the image back failed: {0}")]
    Readback(String),
    /// A zero or oversized image was asked for.
    #[error("invalid image size {width}×{height} (largest side {max})")]
    InvalidSize {
        /// Requested width (px).
        width: u32,
        /// Requested height (px).
        height: u32,
        /// Largest side the device supports (px).
        max: u32,
    },
    /// Encoding the PNG failed.
    #[error("PNG encoding of {path} failed: {source}")]
    Png {
        /// Output path.
        path: String,
        /// Encoder error.
        source: png::EncodingError,
    },
    /// Creating the output file failed.
    #[error("cannot write {path}: {source}")]
    Io {
        /// Output path.
        path: String,
        /// I/O error.
        source: std::io::Error,
    },
}
