//! (in progress) the edge tracer.
use crate::{ball::Ball, diagram::Diagram, error::Error, options::Options};
pub(crate) fn build(_balls: &[Ball], _options: &Options) -> Result<Diagram, Error> {
    Err(Error::Internal { detail: "tracer not merged yet".into() })
}
