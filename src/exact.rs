//! Exact arithmetic on the input numbers, for predicates whose floating-point value is too close
//! to zero to trust (`predicates.rs` calls it only then).
//!
//! Every finite double is a dyadic rational m·2^e with an integer m, and sums, differences and
//! products of dyadic rationals are dyadic rationals again, so any polynomial in the input
//! coordinates and radii has an exact value of this form; big integers (`num-bigint`) hold the
//! mantissas.

use num_bigint::{BigInt, Sign};
use std::cmp::Ordering;

/// The rational `mantissa · 2^exponent`.
#[derive(Clone, Debug)]
pub(crate) struct Dyadic {
    mantissa: BigInt,
    exponent: i64,
}

impl Dyadic {
    /// The exact value of a finite double (`None` for infinities and NaN, and for every double
    /// in a build with the `no-exact` feature, which measures what the exact fallbacks cost).
    pub fn from_f64(x: f64) -> Option<Dyadic> {
        if !x.is_finite() || cfg!(feature = "no-exact") {
            return None;
        }
        let bits = x.to_bits();
        let negative = bits >> 63 == 1;
        let biased = ((bits >> 52) & 0x7ff) as i64;
        let fraction = bits & ((1u64 << 52) - 1);
        // Subnormals (biased exponent 0) have no implicit leading bit and the exponent of the
        // smallest normal.
        let (m, e) = if biased == 0 { (fraction, -1074) } else { (fraction | (1u64 << 52), biased - 1075) };
        let mantissa = BigInt::from(m);
        Some(Dyadic { mantissa: if negative { -mantissa } else { mantissa }, exponent: e })
    }

    pub fn zero() -> Dyadic {
        Dyadic { mantissa: BigInt::ZERO, exponent: 0 }
    }

    /// Half the value (exact: one less in the exponent).
    pub fn half(&self) -> Dyadic {
        Dyadic { mantissa: self.mantissa.clone(), exponent: self.exponent - 1 }
    }

    /// Both mantissas over the smaller exponent.
    fn aligned(&self, other: &Dyadic) -> (BigInt, BigInt, i64) {
        let e = self.exponent.min(other.exponent);
        let lift = |d: &Dyadic| &d.mantissa << ((d.exponent - e) as usize);
        (lift(self), lift(other), e)
    }

    pub fn add(&self, other: &Dyadic) -> Dyadic {
        let (a, b, exponent) = self.aligned(other);
        Dyadic { mantissa: a + b, exponent }
    }

    pub fn sub(&self, other: &Dyadic) -> Dyadic {
        let (a, b, exponent) = self.aligned(other);
        Dyadic { mantissa: a - b, exponent }
    }

    pub fn neg(&self) -> Dyadic {
        Dyadic { mantissa: -&self.mantissa, exponent: self.exponent }
    }

    pub fn mul(&self, other: &Dyadic) -> Dyadic {
        Dyadic { mantissa: &self.mantissa * &other.mantissa, exponent: self.exponent + other.exponent }
    }

    /// The value as a double, to about 2⁻⁶³ relative before the final rounding: for placing a
    /// point whose exact coordinates decide nothing more. (Beyond the range of doubles it is
    /// infinite or zero.)
    pub fn approx(&self) -> f64 {
        let (top, shift) = top_bits(&self.mantissa);
        times_power_of_two(top, self.exponent + shift)
    }

    /// self / other as a double, to about 2⁻⁶² relative before the final rounding, with no
    /// overflow between: the exponents are kept apart until the end. `other` must not be zero.
    pub fn ratio(&self, other: &Dyadic) -> f64 {
        let ((a, sa), (b, sb)) = (top_bits(&self.mantissa), top_bits(&other.mantissa));
        times_power_of_two(a / b, self.exponent + sa - other.exponent - sb)
    }

    /// The sign: `Less` below zero, `Equal` at zero, `Greater` above.
    pub fn sign(&self) -> Ordering {
        match self.mantissa.sign() {
            Sign::Minus => Ordering::Less,
            Sign::NoSign => Ordering::Equal,
            Sign::Plus => Ordering::Greater,
        }
    }
}

/// The leading 64 bits of `m` as a double (rounded once), and how far they were shifted down.
fn top_bits(m: &BigInt) -> (f64, i64) {
    let shift = m.bits().saturating_sub(64);
    let top = (m.magnitude() >> shift).iter_u64_digits().next().unwrap_or(0) as f64;
    (if m.sign() == Sign::Minus { -top } else { top }, shift as i64)
}

/// x · 2^k, in steps that stay within the range of doubles.
fn times_power_of_two(mut x: f64, mut k: i64) -> f64 {
    while k > 1000 && x.is_finite() && x != 0.0 {
        x *= 2f64.powi(1000);
        k -= 1000;
    }
    while k < -1000 && x != 0.0 {
        x *= 2f64.powi(-1000);
        k += 1000;
    }
    x * 2f64.powi(k.clamp(-1100, 1100) as i32)
}

/// The exact sign of (r_outer - r_inner)² - |c_inner - c_outer|², given r_outer >= r_inner:
/// whether the outer ball contains the inner one (`Equal`: internally tangent).
pub(crate) fn containment_sign(outer: ([f64; 3], f64), inner: ([f64; 3], f64)) -> Option<Ordering> {
    let d = |x: f64| Dyadic::from_f64(x);
    let gap = d(outer.1)?.sub(&d(inner.1)?);
    let mut distance2 = Dyadic::zero();
    for k in 0..3 {
        let delta = d(inner.0[k])?.sub(&d(outer.0[k])?);
        distance2 = distance2.add(&delta.mul(&delta));
    }
    Some(gap.mul(&gap).sub(&distance2).sign())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::splitmix::SplitMix;

    /// (a + b) - a == b exactly, for doubles whose magnitudes differ so much that floating point
    /// loses b entirely.
    #[test]
    fn sums_keep_every_digit() {
        let mut rng = SplitMix(11);
        let mut lost_in_floats = 0;
        for _ in 0..1000 {
            let a = (rng.unit() - 0.5) * 1e40;
            let b = (rng.unit() - 0.5) * 1e-30;
            if (a + b) - a != b {
                lost_in_floats += 1;
            }
            let (da, db) = (Dyadic::from_f64(a).unwrap(), Dyadic::from_f64(b).unwrap());
            assert_eq!(da.add(&db).sub(&da).sub(&db).sign(), Ordering::Equal);
            assert_eq!(da.add(&db).sub(&da).sign(), db.sign());
        }
        assert!(lost_in_floats > 900, "{lost_in_floats}");
    }

    /// Products and quotients far outside the range of doubles come back to the double of
    /// the exact result.
    #[test]
    fn approximations_keep_their_digits_across_the_range() {
        let d = |x: f64| Dyadic::from_f64(x).unwrap();
        let third = d(1.0).ratio(&d(3.0));
        assert_eq!(third, 1.0 / 3.0);
        let huge = d(1e300).mul(&d(3e300));
        assert_eq!(huge.ratio(&d(1e300).mul(&d(1e300))), 3.0);
        let tiny = d(1e-300).mul(&d(-7e-300));
        assert_eq!(tiny.ratio(&d(1e-300).mul(&d(1e-300))), -7.0);
        assert_eq!(d(-2.5e-310).approx(), -2.5e-310);
        assert_eq!(d(1.0).add(&d(1e-30)).sub(&d(1.0)).approx(), 1e-30);
        assert_eq!(huge.approx(), f64::INFINITY);
        assert_eq!(Dyadic::zero().approx(), 0.0);
    }

    #[test]
    fn subnormals_zero_and_signs() {
        for x in [0.0, -0.0, 5e-324, -5e-324, f64::MIN_POSITIVE, 1.5, -2.25e300] {
            let d = Dyadic::from_f64(x).unwrap();
            let expected = if x > 0.0 { Ordering::Greater } else if x < 0.0 { Ordering::Less } else { Ordering::Equal };
            assert_eq!(d.sign(), expected, "{x}");
            // x - x/2 - x/2 == 0 whenever x/2 is exact (not for the smallest subnormal).
            if x.abs() > 5e-324 {
                let half = Dyadic::from_f64(x / 2.0).unwrap();
                assert_eq!(d.sub(&half).sub(&half).sign(), Ordering::Equal, "{x}");
            }
        }
        assert!(Dyadic::from_f64(f64::NAN).is_none() && Dyadic::from_f64(f64::INFINITY).is_none());
    }
}
