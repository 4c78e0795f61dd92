//! The input: a ball is a centre and a non-negative radius.

use crate::error::Error;

/// One input ball: centre `(x, y, z)` and radius `r >= 0`.
///
/// `#[repr(C)]` with the layout of the C API's `evd_ball`, so that `evd_build` reads the
/// caller's array in place rather than converting a copy of it (32 bytes per ball).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct Ball {
    pub center: [f64; 3],
    pub radius: f64,
}

impl Ball {
    pub const fn new(center: [f64; 3], radius: f64) -> Self {
        Ball { center, radius }
    }
}

/// The largest magnitude of a coordinate or radius. The predicates take products of up to six
/// coordinate differences (the tangent solver's cubic cross product, squared), which overflow
/// a double beyond about 1e51; such values are refused like non-finite ones.
pub const MAX_MAGNITUDE: f64 = 1e50;

/// Rejects non-finite (or larger than [`MAX_MAGNITUDE`]) coordinates and radii, and negative
/// radii, naming the first bad ball.
pub(crate) fn validate(balls: &[Ball]) -> Result<(), Error> {
    let in_range = |v: f64| v.is_finite() && v.abs() <= MAX_MAGNITUDE;
    for (index, b) in balls.iter().enumerate() {
        if !b.center.iter().all(|&v| in_range(v)) || !in_range(b.radius) {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn magnitudes_beyond_the_limit_are_refused_like_non_finite_values() {
        let ok = Ball::new([MAX_MAGNITUDE, -MAX_MAGNITUDE, 0.0], MAX_MAGNITUDE);
        assert_eq!(validate(&[ok]), Ok(()));
        let far = Ball::new([0.0, -1e300, 0.0], 1.0);
        assert_eq!(validate(&[ok, far]), Err(Error::NonFinite { index: 1 }));
        let wide = Ball::new([0.0; 3], 2.0 * MAX_MAGNITUDE);
        assert_eq!(validate(&[wide]), Err(Error::NonFinite { index: 0 }));
    }
}
