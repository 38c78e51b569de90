//! Numbers written in decimal for messages and the CSV, without core's float formatting.
//!
//! **Why.** `{}`, `{:e}` and `{:.3}` of an `f64` pull in core's Grisu and Dragon, with their
//! big-number arithmetic and tables: 21 KB of the wasm package after optimization, 10 KB of
//! it gzipped, for the numbers in error messages. This module writes the same text from the
//! shortest digits that read back as the same `f64`, which zmij finds (serde_json's own
//! float writer, so the package carries one such algorithm, not two).
//!
//! **The method.** [`Digits`] holds those digits `d1 d2 ... dn` and the place of the point,
//! `|v| = 0.d1 d2 ... dn x 10^point`, and the writers put them in core's forms:
//!
//! - [`Plain`] writes `v` as `{}` does (`0.001`, `1500000`, `-0`, `NaN`, `inf`);
//! - [`Sci`] as `{:e}` does (`1e-3`, `1.5e6`);
//! - [`Fixed`] to `n` decimals and [`SciFixed`] to `n` decimals of a mantissa, as `{:.n}`
//!   and `{:.ne}` do: the digits rounded, and where the digit cut off is their final 5 (`0.35`
//!   to one decimal), the binary value itself compared with them exactly (0.34999...: `0.3`).
//!
//! **Error bound.** [`Plain`] and [`Sci`] read back as the same `f64` (the tests check a million
//! random bit patterns) and have core's digits, but where the value lies exactly halfway
//! between two 17-digit strings (from about 1e8 on, where few of its bits are fractional:
//! `1394865425023536.25`): core writes the upper one, zmij the even one (`...536.2`), both
//! reading back as the value. The rounded forms are core's text up to 15 significant digits
//! of values from about 1e-19 to 1e19 (where a `u128` decides a tie exactly; beyond, a tie goes
//! to even). Beyond 15 digits, and for a subnormal's fewer, core writes the exact binary
//! value's digits and this module zeros (`Fixed(0.1, 20)`: `0.10000000000000000000`, core
//! `...0555`). None of it matters in a message or a CSV cell.
//!
//! [`Shown`] and [`SixDigits`] are the messages' two ways of writing a bound or a value read.

use core::cmp::Ordering;
use core::fmt::{self, Write};

/// The shortest decimal digits of a finite `f64` that read back as it: `|v| = 0.digits x
/// 10^point`, without leading or trailing zeros (none at all for zero).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Digits {
    negative: bool,
    digits: [u8; 17],
    len: usize,
    point: i32,
    /// `|v|`, for a tie of the digits (see [`Digits::rounded`]).
    magnitude: f64,
}

impl Digits {
    /// The digits of finite `v`.
    fn of(v: f64) -> Digits {
        Digits::from_text(v, zmij::Buffer::new().format_finite(v))
    }

    /// The digits of finite `v` from zmij's text of it (`1e-9`, `0.333`, `1.5e+16`, `100.0`;
    /// its exponent is always a number).
    fn from_text(v: f64, text: &str) -> Digits {
        let (negative, text) = match text.strip_prefix('-') {
            Some(rest) => (true, rest),
            None => (false, text),
        };
        let (mantissa, exponent) = match text.split_once('e') {
            Some((m, e)) => (m, e.trim_start_matches('+').parse::<i32>().unwrap_or(0)),
            None => (text, 0),
        };
        // 0.(the mantissa's digits) x 10^(the point's place + exponent), less a place for
        // each leading zero; trailing zeros are no digits ("100.0" is 0.1 x 10^3).
        let place = mantissa.find('.').unwrap_or(mantissa.len()) as i32;
        let mut d = Digits { negative, digits: [0; 17], len: 0, point: 0, magnitude: v.abs() };
        let mut leading = 0;
        for c in mantissa.bytes().filter(u8::is_ascii_digit) {
            if d.len == 0 && c == b'0' {
                leading += 1;
            } else if d.len < d.digits.len() {
                d.digits[d.len] = c - b'0';
                d.len += 1;
            }
        }
        d.point = place + exponent - leading;
        d.trimmed()
    }

    /// Without trailing zeros (and the point at 0 for zero).
    fn trimmed(mut self) -> Digits {
        while self.len > 0 && self.digits[self.len - 1] == 0 {
            self.len -= 1;
        }
        if self.len == 0 {
            self.point = 0;
        }
        self
    }

    /// The digit at place `i` (0 beyond the digits).
    fn at(&self, i: i32) -> u8 {
        if (0..self.len as i32).contains(&i) {
            self.digits[i as usize]
        } else {
            0
        }
    }

    /// The digits rounded to the first `keep` of them (`keep` may be 0: then to 0 or to one
    /// unit at the first place; below 0 always to 0). Where the digit cut off is a final 5, a
    /// tie of the digits, the value itself decides ([`exact_order`]): up if it lies above the
    /// digits' own value, down if below, to even if on it (as core rounds the exact value).
    fn rounded(mut self, keep: i32) -> Digits {
        if keep >= self.len as i32 {
            return self;
        }
        if keep < 0 {
            self.len = 0;
            self.point = 0;
            return self;
        }
        let k = keep as usize;
        let next = self.digits[k];
        let previous_odd = k > 0 && self.digits[k - 1] % 2 == 1;
        let up = match (next, self.len > k + 1) {
            (6..=9, _) | (5, true) => true,
            (5, false) => match exact_order(&self) {
                Some(Ordering::Greater) => true,
                Some(Ordering::Less) => false,
                _ => previous_odd,
            },
            _ => false,
        };
        self.len = k;
        if up {
            // Carry from the last kept digit up; all nines become a 1 one place higher.
            let mut i = k;
            loop {
                if i == 0 {
                    self.digits[0] = 1;
                    self.len = 1;
                    self.point += 1;
                    break;
                }
                i -= 1;
                if self.digits[i] == 9 {
                    self.len = i;
                } else {
                    self.digits[i] += 1;
                    break;
                }
            }
        }
        self.trimmed()
    }

    /// Writes the digits with the point in place and `decimals` digits after it (`None`: as
    /// many as there are).
    fn write_plain(&self, f: &mut fmt::Formatter<'_>, decimals: Option<usize>) -> fmt::Result {
        if self.negative {
            f.write_char('-')?;
        }
        if self.point <= 0 {
            write_digit(f, 0)?;
        }
        for i in 0..self.point {
            write_digit(f, self.at(i))?;
        }
        let after = decimals.unwrap_or((self.len as i32 - self.point).max(0) as usize);
        if after > 0 {
            f.write_char('.')?;
            for i in 0..after as i32 {
                write_digit(f, self.at(self.point + i))?;
            }
        }
        Ok(())
    }

    /// Writes `d.ddd` `e` exponent with `decimals` digits after the point at least (`None`:
    /// as many as there are).
    fn write_sci(&self, f: &mut fmt::Formatter<'_>, decimals: Option<usize>) -> fmt::Result {
        if self.negative {
            f.write_char('-')?;
        }
        write_digit(f, self.at(0))?;
        let after = decimals.unwrap_or(self.len.saturating_sub(1));
        if after > 0 {
            f.write_char('.')?;
            for i in 1..=after as i32 {
                write_digit(f, self.at(i))?;
            }
        }
        let exponent = if self.len == 0 { 0 } else { self.point - 1 };
        write!(f, "e{exponent}")
    }
}

/// How `|v|` compares with the digits' own value `0.d1...dn x 10^point`, exactly: `m 2^e`
/// against `D 10^s` as integers, each side multiplied up until no exponent is negative and the
/// powers of two both then hold cancelled, where a `u128` holds them (values from about 1e-19
/// to 1e19 with the digits a tie has there); `None` beyond.
fn exact_order(d: &Digits) -> Option<Ordering> {
    let bits = d.magnitude.to_bits();
    let (biased, fraction) = ((bits >> 52) as i32 & 0x7ff, bits & ((1 << 52) - 1));
    let (m, e) = if biased == 0 { (fraction, -1074) } else { (fraction | 1 << 52, biased - 1075) };
    let digits = d.digits[..d.len].iter().fold(0u128, |a, &x| a * 10 + u128::from(x));
    let s = d.point - d.len as i32;
    // m 2^e 2^twos 10^tens against D 10^s 10^tens 2^twos, every exponent >= 0; the factor
    // 2^tens of 10^tens on the left and the 2^twos on the right share 2^min(twos, tens).
    let (twos, tens) = ((-e).max(0), (-s).max(0));
    let shared = twos.min(tens);
    let value = mul(mul(u128::from(m), pow(2, e + twos + tens - shared)?)?, pow(5, tens)?)?;
    let written = mul(mul(digits, pow(10, s + tens)?)?, pow(2, twos - shared)?)?;
    Some(value.cmp(&written))
}

/// `a b` where the factors' bits sum to at most 128 (so it fits), else `None`. (Not
/// `checked_mul`, whose overflow-checked 128-bit multiply is a kilobyte of the wasm package.)
fn mul(a: u128, b: u128) -> Option<u128> {
    (a.leading_zeros() + b.leading_zeros() >= 128).then(|| a * b)
}

/// `base^exp` (`exp >= 0`) where it fits as [`mul`] counts, else `None`.
fn pow(base: u128, exp: i32) -> Option<u128> {
    (0..exp).try_fold(1, |p, _| mul(p, base))
}

fn write_digit(f: &mut fmt::Formatter<'_>, d: u8) -> fmt::Result {
    f.write_char(char::from(b'0' + d))
}

/// NaN and the infinities as core writes them (`NaN`, `inf`, `-inf`); false for a finite `v`.
fn non_finite(f: &mut fmt::Formatter<'_>, v: f64) -> Result<bool, fmt::Error> {
    if v.is_nan() {
        f.write_str("NaN")?;
    } else if v.is_infinite() {
        f.write_str(if v > 0.0 { "inf" } else { "-inf" })?;
    } else {
        return Ok(false);
    }
    Ok(true)
}

/// `v` as `{}` writes an `f64`: every digit in place, no exponent (`0.000000001`, `-0`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Plain(pub f64);

impl fmt::Display for Plain {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if non_finite(f, self.0)? {
            return Ok(());
        }
        // From 1e-5 to 1e16 zmij writes the value plainly itself (`0.00001`, `123.456`,
        // `100.0`): that is `{}`'s text less an integer's `.0` (a CSV's cells, written at once).
        let mut buffer = zmij::Buffer::new();
        let text = buffer.format_finite(self.0);
        if !text.contains('e') {
            return f.write_str(text.strip_suffix(".0").unwrap_or(text));
        }
        Digits::from_text(self.0, text).write_plain(f, None)
    }
}

/// `v` as `{:e}` writes an `f64`: the shortest digits with an exponent (`1.5e-7`, `0e0`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Sci(pub f64);

impl fmt::Display for Sci {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if non_finite(f, self.0)? {
            return Ok(());
        }
        Digits::of(self.0).write_sci(f, None)
    }
}

/// `v` to `.1` decimals, as `{:.n}` writes it (`Fixed(2.0 / 3.0, 3)`: `0.667`; see the
/// module's error bound for a tie of the shortest digits).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Fixed(pub f64, pub usize);

impl fmt::Display for Fixed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if non_finite(f, self.0)? {
            return Ok(());
        }
        let d = Digits::of(self.0);
        let keep = d.point.saturating_add(self.1 as i32);
        d.rounded(keep).write_plain(f, Some(self.1))
    }
}

/// `v` with `.1` decimals of its mantissa, as `{:.ne}` writes it (`SciFixed(12345.0, 2)`:
/// `1.23e4`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct SciFixed(pub f64, pub usize);

impl fmt::Display for SciFixed {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if non_finite(f, self.0)? {
            return Ok(());
        }
        Digits::of(self.0).rounded(self.1 as i32 + 1).write_sci(f, Some(self.1))
    }
}

/// A number as a message shows it: plainly in the usual range, in scientific notation
/// beyond it (`1e300`, not three hundred digits; `1e-9`, not nine zeros).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Shown(pub f64);

impl fmt::Display for Shown {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        if v == 0.0 || !v.is_finite() || (1e-4..1e9).contains(&v.abs()) {
            Plain(v).fmt(f)
        } else {
            Sci(v).fmt(f)
        }
    }
}

/// A number to six significant digits, trailing zeros dropped (`0.333333` for 1/3, `1.5`),
/// as the lab's fields show it: for a bound that a value written to six digits must be told
/// apart from. From 1e5 on every integer digit is written (123457, not 1.23457e5), up to
/// 1e9; beyond the plain range as [`Shown`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct SixDigits(pub f64);

impl fmt::Display for SixDigits {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = self.0;
        if v == 0.0 || !v.is_finite() || !(1e-4..1e9).contains(&v.abs()) {
            return Shown(v).fmt(f);
        }
        // Six significant digits, and every integer digit from 1e6 on; trailing zeros dropped.
        let d = Digits::of(v);
        let rounded = d.rounded(d.point.max(6));
        let decimals = (rounded.len as i32 - rounded.point).max(0) as usize;
        rounded.write_plain(f, Some(decimals))
    }
}

#[cfg(test)]
mod tests {
    use super::{Fixed, Plain, Sci, SciFixed, Shown, SixDigits};
    use alloc::format;

    /// Special values: zeros, the extremes, subnormals, powers of ten, integers near 2^53.
    const SPECIAL: &[f64] = &[
        0.0,
        -0.0,
        1.0,
        -1.0,
        0.1,
        0.5,
        1.5,
        100.0,
        1e-9,
        1e9,
        1e15,
        1e16,
        1e21,
        1e22,
        1e300,
        -1e-300,
        1.5e-7,
        123.456,
        1.0 / 3.0,
        2.0 / 3.0,
        f64::MAX,
        f64::MIN_POSITIVE,
        5e-324,
        9007199254740993.0,
        0.3333333333333333,
        12345678.9,
        299_792_458.0,
        core::f64::consts::PI,
    ];

    /// xorshift64*: reproducible bit patterns, every exponent alike.
    fn random_bits(n: usize) -> impl Iterator<Item = f64> {
        let mut x: u64 = 0x9E37_79B9_7F4A_7C15;
        core::iter::repeat_with(move || {
            x ^= x >> 12;
            x ^= x << 25;
            x ^= x >> 27;
            f64::from_bits(x.wrapping_mul(0x2545_F491_4F6C_DD1D))
        })
        .filter(|v| v.is_finite())
        .take(n)
    }

    /// Reads `text` back (core's parser is exact).
    fn read(text: &str) -> f64 {
        text.parse().unwrap_or(f64::NAN)
    }

    #[test]
    fn plain_and_sci_read_back_as_the_value_with_cores_digits() {
        for &v in SPECIAL.iter().chain(&[f64::NAN, f64::INFINITY, f64::NEG_INFINITY]) {
            assert_eq!(format!("{}", Plain(v)), format!("{v}"), "{v:e}");
            assert_eq!(format!("{}", Sci(v)), format!("{v:e}"), "{v:e}");
        }
        let mut other = 0;
        for v in random_bits(1_000_000) {
            let (sci, core_sci) = (format!("{}", Sci(v)), format!("{v:e}"));
            assert_eq!(read(&sci).to_bits(), v.to_bits(), "{sci}");
            if sci != core_sci {
                // Another 17-digit string of the same value (see the module's error bound).
                assert_eq!(sci.len(), core_sci.len(), "{sci} {core_sci}");
                assert_eq!(read(&core_sci).to_bits(), v.to_bits());
                other += 1;
            }
            // (Plain of a random pattern is hundreds of digits: checked where it is short.)
            if (1e-30..1e30).contains(&v.abs()) {
                let plain = format!("{}", Plain(v));
                assert_eq!(read(&plain).to_bits(), v.to_bits(), "{plain}");
                assert!(plain == format!("{v}") || sci != core_sci, "{plain}");
            }
        }
        assert!(other < 1_000, "{other} in a million differ from core's digits");
    }

    #[test]
    fn rounded_forms_are_cores_text_up_to_fifteen_digits() {
        // Ties of the shortest digits included: in this range the value decides them exactly.
        let values = random_bits(200_000).map(|v| v.rem_euclid(1e6) * 1e-3);
        // And every size from 1e-19 to 1e19, either sign.
        let sizes = random_bits(200_000)
            .zip(0..)
            .map(|(v, i)| v.rem_euclid(20.0) * 10f64.powi(i % 39 - 19) - 10.0 * f64::from(i % 2));
        let ties = [0.125, 0.35, 0.45, 2.5, 9.995, 123456.5, 99999.95, 0.0005, 1.005, 2.675];
        let in_range = |v: &f64| v.abs() < 1e20 && (*v == 0.0 || v.abs() > 1e-20);
        for v in SPECIAL.iter().chain(&ties).copied().chain(values).chain(sizes).filter(in_range) {
            let shortest = format!("{v:e}");
            let point = shortest.split_once('e').map_or(0, |(_, e)| e.parse::<i32>().unwrap_or(0)) + 1;
            for n in [0, 1, 2, 3, 6] {
                if point + n as i32 <= 15 {
                    assert_eq!(format!("{}", Fixed(v, n)), format!("{v:.n$}"), "{v:e} to {n}");
                }
                assert_eq!(format!("{}", SciFixed(v, n)), format!("{v:.n$e}"), "{v:e} to {n}e");
            }
        }
    }

    #[test]
    fn a_tie_of_the_digits_is_decided_by_the_value() {
        assert_eq!(format!("{}", Fixed(0.125, 2)), "0.12"); // exactly halfway: to even, as core
        assert_eq!(format!("{}", Fixed(2.5, 0)), "2");
        assert_eq!(format!("{}", Fixed(0.35, 1)), "0.3"); // 0.34999...
        assert_eq!(format!("{}", Fixed(0.45, 1)), "0.5"); // 0.45000...01
        assert_eq!(format!("{}", Fixed(9.9999, 3)), "10.000");
        assert_eq!(format!("{}", Fixed(-0.001, 2)), "-0.00");
        assert_eq!(format!("{}", SciFixed(99999.0, 2)), "1.00e5");
        assert_eq!(format!("{}", SixDigits(99999.95)), "99999.9"); // 99999.949999...
    }

    #[test]
    fn six_digits_are_what_a_field_shows() {
        assert_eq!(format!("{}", SixDigits(1.0 / 3.0)), "0.333333");
        assert_eq!(format!("{}", SixDigits(1.0 / 7.0)), "0.142857");
        assert_eq!(format!("{}", SixDigits(1.5)), "1.5");
        assert_eq!(format!("{}", SixDigits(2.0)), "2");
        assert_eq!(format!("{}", SixDigits(1234.56789)), "1234.57");
        assert_eq!(format!("{}", SixDigits(123456.7)), "123457");
        assert_eq!(format!("{}", SixDigits(999999.7)), "1000000");
        assert_eq!(format!("{}", SixDigits(1e-9)), "1e-9");
    }

    #[test]
    fn shown_numbers_are_short_at_any_size() {
        assert_eq!(format!("{}", Shown(1e300)), "1e300");
        assert_eq!(format!("{}", Shown(-3601.0)), "-3601");
        assert_eq!(format!("{}", Shown(0.05)), "0.05");
        assert_eq!(format!("{}", Shown(1e-9)), "1e-9");
        assert_eq!(format!("{}", Shown(0.0)), "0");
    }
}
