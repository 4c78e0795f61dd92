//! The input: a ball is a centre and a non-negative radius.

use crate::error::Error;

/// One input ball: centre `(x, y, z)` and radius `r >= 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ball {
    pub center: [f64; 3],
    pub radius: f64,
}

impl Ball {
    pub const fn new(center: [f64; 3], radius: f64) -> Self {
        Ball { center, radius }
    }
}

/// Rejects non-finite coordinates and negative or non-finite radii, naming the first bad ball.
pub(crate) fn validate(balls: &[Ball]) -> Result<(), Error> {
    for (index, b) in balls.iter().enumerate() {
        if !b.center.iter().all(|v| v.is_finite()) {
            return Err(Error::NonFinite { index });
        }
        if !b.radius.is_finite() {
            return Err(Error::NonFinite { index });
        }
        if b.radius < 0.0 {
            return Err(Error::NegativeRadius { index });
        }
    }
    if balls.len() > u32::MAX as usize / 8 {
        return Err(Error::TooLarge { n: balls.len() });
    }
    Ok(())
}
