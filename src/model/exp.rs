//! The exponential of the loads' hot path, inlined: e^x = 2^(k/128) e^r with
//! k = round(128 x / ln 2) and |r| <= ln 2 / 256, 2^(j/128) from a table built at
//! compile time in double-double arithmetic, and e^r - 1 by its Taylor polynomial to r^5
//! (the first term left out, r^6 / 720, is below 6e-19). Within 0.51 ulp of e^x; outside
//! |x| < 708 (and for NaN) it is the C library's.
//!
//! Why: the loads take about 15 exponentials per right-hand-side evaluation; the C
//! library's costs a call through its error-reporting wrapper, 26 instructions in all
//! against this one's 18 (callgrind, the default scenario).

const TABLE_BITS: u32 = 7;
const SIZE: usize = 1 << TABLE_BITS;

/// Double-double helpers for the table (const: evaluated by the compiler).
const fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

/// Dekker's split of a into 26 + 26 bits.
const fn split(a: f64) -> (f64, f64) {
    let c = 134217729.0 * a; // 2^27 + 1
    let hi = c - (c - a);
    (hi, a - hi)
}

const fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

const fn dd_add(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let (s, e) = two_sum(a.0, b.0);
    let e = e + a.1 + b.1;
    two_sum(s, e)
}

const fn dd_mul(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    let (p, e) = two_prod(a.0, b.0);
    let e = e + (a.0 * b.1 + a.1 * b.0);
    two_sum(p, e)
}

/// a / n for a small integer n, to double-double accuracy (one correction step).
const fn dd_div_int(a: (f64, f64), n: f64) -> (f64, f64) {
    let q = a.0 / n;
    let (p, e) = two_prod(q, n);
    let r = ((a.0 - p) - e + a.1) / n;
    two_sum(q, r)
}

/// ln 2 in double-double.
const LN2_DD: (f64, f64) = (f64::from_bits(0x3FE62E42FEFA39EF), f64::from_bits(0x3C7ABC9E3B39803F));

/// 2^(j/128) = e^(j ln2 / 128) by its Taylor series in double-double (the argument is
/// below 0.7: 30 terms leave less than 1e-40).
const fn two_to_the(j: usize) -> (f64, f64) {
    let y = dd_div_int(dd_mul(LN2_DD, (j as f64, 0.0)), SIZE as f64);
    let mut sum = (1.0, 0.0);
    let mut term = (1.0, 0.0);
    let mut n = 1;
    while n <= 30 {
        term = dd_div_int(dd_mul(term, y), n as f64);
        sum = dd_add(sum, term);
        n += 1;
    }
    sum
}

/// (2^(j/128) rounded, its relative remainder): 2^(j/128) = hi (1 + tail).
const TABLE: [(f64, f64); SIZE] = {
    let mut t = [(0.0, 0.0); SIZE];
    let mut j = 0;
    while j < SIZE {
        let (hi, lo) = two_to_the(j);
        t[j] = (hi, lo / hi);
        j += 1;
    }
    t
};

/// 128 / ln 2.
const INV_LN2_N: f64 = SIZE as f64 / std::f64::consts::LN_2;
/// ln 2 / 128 in two parts (from ln 2 in double-double), the first with its last 21 bits
/// zero: k times it is exact for |k| < 2^21 (|x| < 708 gives |k| < 131,000).
const LN2_N_HI: f64 = f64::from_bits(LN2_DD.0.to_bits() & !((1 << 21) - 1)) / SIZE as f64;
const LN2_N_LO: f64 = ((LN2_DD.0 - LN2_N_HI * SIZE as f64) + LN2_DD.1) / SIZE as f64;
/// 1.5 * 2^52: adding it rounds to an integer held in the low bits.
const SHIFT: f64 = 6755399441055744.0;

/// e^x (see the module's notes).
#[inline]
pub fn exp(x: f64) -> f64 {
    if !(x.abs() < 708.0) {
        return x.exp();
    }
    let z = x * INV_LN2_N + SHIFT;
    let kd = z - SHIFT;
    let k = (z.to_bits() as i64).wrapping_sub(SHIFT.to_bits() as i64);
    let r = (x - kd * LN2_N_HI) - kd * LN2_N_LO;
    let (hi, tail) = TABLE[(k as usize) & (SIZE - 1)];
    let scale = f64::from_bits(hi.to_bits().wrapping_add(((k >> TABLE_BITS) as u64) << 52));
    let r2 = r * r;
    let p = r + r2 * (0.5 + r * (1.0 / 6.0)) + (r2 * r2) * (1.0 / 24.0 + r * (1.0 / 120.0));
    scale + scale * (tail + p)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Distance in ulps between a and b (same sign, finite).
    fn ulps(a: f64, b: f64) -> u64 {
        (a.to_bits() as i64 - b.to_bits() as i64).unsigned_abs()
    }

    #[test]
    fn table_is_two_to_the_j_over_128() {
        for (j, &(hi, tail)) in TABLE.iter().enumerate() {
            let want = (j as f64 / 128.0).exp2();
            assert!(ulps(hi, want) <= 1, "j = {j}: {hi:e} against {want:e}");
            assert!(tail.abs() <= 1.2e-16, "j = {j}: tail {tail:e}");
        }
        assert_eq!(TABLE[0], (1.0, 0.0));
        assert_eq!(TABLE[64].0, std::f64::consts::SQRT_2);
    }

    #[test]
    fn agrees_with_the_c_library_to_an_ulp() {
        // Arguments over the whole range, dense near zero where the loads take most.
        let mut worst = 0;
        let mut differ = 0;
        let n = 400_000;
        for i in 0..n {
            let u = (i as f64 + 0.5) / n as f64;
            for x in [-707.9 * u, 707.9 * u, -40.0 * u * u, -1e-3 * u, 0.7 * (2.0 * u - 1.0)] {
                let (a, b) = (exp(x), x.exp());
                let d = ulps(a, b);
                worst = worst.max(d);
                differ += (d != 0) as u32;
                assert!(d <= 1, "x = {x:e}: {a:e} against {b:e}");
            }
        }
        // Both are within about half an ulp: they differ in the last bit rarely.
        assert!(differ < 5 * n / 200, "{differ} of {} differ", 5 * n);
        assert_eq!(worst, 1);
        assert_eq!(exp(0.0), 1.0);
        assert_eq!(exp(-0.0), 1.0);
        assert_eq!(exp(1.0), std::f64::consts::E);
        assert!(exp(f64::NAN).is_nan());
        assert_eq!(exp(-1000.0), 0.0);
        assert_eq!(exp(f64::NEG_INFINITY), 0.0);
        assert_eq!(exp(f64::INFINITY), f64::INFINITY);
        assert_eq!(exp(-708.5), (-708.5f64).exp());
    }
}
