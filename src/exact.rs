//! Exact arithmetic on the input numbers, for predicates whose floating-point value is too close
//! to zero to trust (`predicates.rs` calls it only then).
//!
//! Every finite double is a dyadic rational m·2^e with an integer m, and sums, differences and
//! products of dyadic rationals are dyadic rationals again, so any polynomial in the input
//! coordinates and radii has an exact value of this form. A mantissa is held in an i128 while it
//! fits, in a big integer (`num-bigint`) once it does not, and a zero has exponent 0. (0.0 came
//! in with the exponent −1074, and every value added to it was shifted up by as many bits: on an
//! exact 6³ lattice, 6.63 G instructions before, 2.71 G with that alone, 2.28 G with both.)

use num_bigint::{BigInt, Sign};
use std::cmp::Ordering;

/// The rational `mantissa · 2^exponent`.
#[derive(Clone, Debug)]
pub(crate) struct Dyadic {
    mantissa: Mantissa,
    exponent: i64,
}

/// A mantissa in a machine word while it fits, else a big integer. Zero is always `Small(0)`,
/// and its exponent is ignored.
#[derive(Clone, Debug)]
enum Mantissa {
    Small(i128),
    Big(BigInt),
}

impl Mantissa {
    fn to_big(&self) -> BigInt {
        match self {
            Mantissa::Small(v) => BigInt::from(*v),
            Mantissa::Big(v) => v.clone(),
        }
    }
}

/// `v · 2^shift` if it fits in an i128.
fn shifted(v: i128, shift: i64) -> Option<i128> {
    let room = i64::from(v.unsigned_abs().leading_zeros()) - 1;
    (v == 0 || shift < room).then(|| if v == 0 { 0 } else { v << shift })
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
        if m == 0 {
            return Some(Dyadic::zero());
        }
        // Without its trailing zero bits: a lattice's coordinates (3.0, 1.5) become mantissas of
        // one or two bits, and sums and products of them stay small.
        let zeros = m.trailing_zeros();
        let (m, e) = (i128::from(m >> zeros), e + i64::from(zeros));
        Some(Dyadic { mantissa: Mantissa::Small(if negative { -m } else { m }), exponent: e })
    }

    pub fn zero() -> Dyadic {
        Dyadic { mantissa: Mantissa::Small(0), exponent: 0 }
    }

    /// Half the value (exact: one less in the exponent).
    pub fn half(&self) -> Dyadic {
        Dyadic { mantissa: self.mantissa.clone(), exponent: self.exponent - 1 }
    }

    /// A big result, back in a machine word when it fits (zero with exponent 0).
    fn big(mantissa: BigInt, exponent: i64) -> Dyadic {
        match i128::try_from(&mantissa) {
            Ok(0) => Dyadic::zero(),
            Ok(v) => Dyadic { mantissa: Mantissa::Small(v), exponent },
            Err(_) => Dyadic { mantissa: Mantissa::Big(mantissa), exponent },
        }
    }

    fn is_zero(&self) -> bool {
        matches!(self.mantissa, Mantissa::Small(0))
    }

    /// Both mantissas over the smaller exponent, as big integers.
    fn aligned(&self, other: &Dyadic) -> (BigInt, BigInt, i64) {
        let e = self.exponent.min(other.exponent);
        let lift = |d: &Dyadic| d.mantissa.to_big() << ((d.exponent - e) as usize);
        (lift(self), lift(other), e)
    }

    /// `self + sign · other`, in a machine word when both mantissas and the result fit.
    fn add_signed(&self, other: &Dyadic, sign: i128) -> Dyadic {
        // A zero's exponent says nothing: aligned to it, the other mantissa was shifted by up to
        // 1074 bits (the exponent 0.0 had as a double), and every later step was big.
        if other.is_zero() {
            return self.clone();
        }
        if self.is_zero() {
            return if sign > 0 { other.clone() } else { other.neg() };
        }
        if let (Mantissa::Small(a), Mantissa::Small(b)) = (&self.mantissa, &other.mantissa) {
            let e = self.exponent.min(other.exponent);
            let sum = shifted(*a, self.exponent - e)
                .zip(shifted(*b, other.exponent - e))
                .and_then(|(a, b)| a.checked_add(b.checked_mul(sign)?));
            if let Some(sum) = sum {
                return Dyadic { mantissa: Mantissa::Small(sum), exponent: e };
            }
        }
        let (a, b, exponent) = self.aligned(other);
        Dyadic::big(if sign > 0 { a + b } else { a - b }, exponent)
    }

    pub fn add(&self, other: &Dyadic) -> Dyadic {
        self.add_signed(other, 1)
    }

    pub fn sub(&self, other: &Dyadic) -> Dyadic {
        self.add_signed(other, -1)
    }

    pub fn neg(&self) -> Dyadic {
        match &self.mantissa {
            Mantissa::Small(v) if *v != i128::MIN => Dyadic { mantissa: Mantissa::Small(-v), exponent: self.exponent },
            m => Dyadic::big(-m.to_big(), self.exponent),
        }
    }

    pub fn mul(&self, other: &Dyadic) -> Dyadic {
        if self.is_zero() || other.is_zero() {
            return Dyadic::zero();
        }
        let exponent = self.exponent + other.exponent;
        if let (Mantissa::Small(a), Mantissa::Small(b)) = (&self.mantissa, &other.mantissa) {
            if let Some(product) = a.checked_mul(*b) {
                return Dyadic { mantissa: Mantissa::Small(product), exponent };
            }
        }
        let product = match (&self.mantissa, &other.mantissa) {
            (Mantissa::Big(a), Mantissa::Big(b)) => a * b,
            (a, b) => a.to_big() * b.to_big(),
        };
        Dyadic::big(product, exponent)
    }

    /// The value as a double, to about 2⁻⁶³ relative before the final rounding: for placing a
    /// point whose exact coordinates decide nothing more. (Beyond the range of doubles it is
    /// infinite or zero.)
    pub fn approx(&self) -> f64 {
        let (top, shift) = top_bits(&self.mantissa.to_big());
        times_power_of_two(top, self.exponent + shift)
    }

    /// self / other as a double, to about 2⁻⁶² relative before the final rounding, with no
    /// overflow between: the exponents are kept apart until the end. `other` must not be zero.
    pub fn ratio(&self, other: &Dyadic) -> f64 {
        let ((a, sa), (b, sb)) = (top_bits(&self.mantissa.to_big()), top_bits(&other.mantissa.to_big()));
        times_power_of_two(a / b, self.exponent + sa - other.exponent - sb)
    }

    /// The sign: `Less` below zero, `Equal` at zero, `Greater` above.
    pub fn sign(&self) -> Ordering {
        match &self.mantissa {
            Mantissa::Small(v) => v.cmp(&0),
            Mantissa::Big(v) => match v.sign() {
                Sign::Minus => Ordering::Less,
                Sign::NoSign => Ordering::Equal,
                Sign::Plus => Ordering::Greater,
            },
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

    /// Identities that hold only if every step is exact, on values whose mantissas start in a
    /// machine word and outgrow it (products of up to eight doubles of 53 bits, sums of
    /// exponents 10³⁰⁰ apart), and come back (differences of equal big values), with zeros
    /// among them.
    #[test]
    fn machine_word_and_big_mantissas_agree() {
        let mut rng = SplitMix(23);
        let mut pick = || match rng.next() % 5 {
            0 => 0.0,
            1 => (rng.unit() - 0.5) * 3.0,
            2 => (rng.unit() - 0.5) * 1e150,
            3 => (rng.unit() - 0.5) * 1e-150,
            _ => ((rng.unit() * 64.0).round() - 32.0) * 0.5,
        };
        for _ in 0..2000 {
            let x: Vec<Dyadic> = (0..8).map(|_| Dyadic::from_f64(pick()).unwrap()).collect();
            let forward = x.iter().fold(Dyadic::from_f64(1.0).unwrap(), |p, v| p.mul(v));
            let backward = x.iter().rev().fold(Dyadic::from_f64(1.0).unwrap(), |p, v| p.mul(v));
            assert_eq!(forward.sub(&backward).sign(), Ordering::Equal);
            let (a, b) = (x[0].add(&x[1]).add(&x[2]), x[3].sub(&x[4]).mul(&x[5]));
            let lhs = a.add(&b).mul(&a.sub(&b));
            let rhs = a.mul(&a).sub(&b.mul(&b));
            assert_eq!(lhs.sub(&rhs).sign(), Ordering::Equal);
            assert_eq!(lhs.neg().add(&rhs).sign(), Ordering::Equal);
            assert_eq!(forward.add(&x[6]).sub(&forward).sub(&x[6]).sign(), Ordering::Equal);
        }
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
