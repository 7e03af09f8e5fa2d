//! The vehicle's pose as a host gives it (SPEC 12), its checks, and its extrapolation
//! over a communication step: position linear, attitude rotated at the constant body
//! rate, velocities constant.

use crate::model::dynamics::{State, N};
use crate::model::error::ModelError;

/// Norm of the attitude quaternion below which the inputs are refused.
pub const MIN_QUATERNION_NORM: f64 = 1e-6;
/// Largest magnitude of a position component (m), a velocity component (m/s) and a body
/// rate (rad/s) the pose may have: far beyond any vehicle (10,000 km, Mach 30), they
/// keep the extrapolated pose where the blast's fits and their interpolants are built.
pub const MAX_POSITION: f64 = 1e7;
pub const MAX_SPEED: f64 = 1e4;
pub const MAX_RATE: f64 = 1e4;

/// The names of the inputs, in [`Pose::from_inputs`] order.
pub const INPUT_NAMES: [&str; 13] = ["x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz", "p", "q", "r"];

/// The state of the vehicle at the start of a communication step: G's position and
/// velocity (inertial, NED), the unit quaternion of the body-to-inertial rotation, the
/// body rates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    pub position: [f64; 3],
    pub velocity: [f64; 3],
    /// Normalised (w, x, y, z).
    pub attitude: [f64; 4],
    pub rates: [f64; 3],
}

impl Pose {
    /// The pose of the inputs x, y, z, vx, vy, vz, qw, qx, qy, qz, p, q, r: every one
    /// finite, the quaternion of norm at least [`MIN_QUATERNION_NORM`] (normalised here).
    pub fn from_inputs(u: &[f64; 13]) -> Result<Pose, ModelError> {
        if let Some(i) = u.iter().position(|v| !v.is_finite()) {
            return Err(ModelError::BadInput(format!("input {} = {} is not a finite number", INPUT_NAMES[i], u[i])));
        }
        for (range, bound, unit) in [(0..3, MAX_POSITION, "m"), (3..6, MAX_SPEED, "m/s"), (10..13, MAX_RATE, "rad/s")] {
            if let Some(i) = range.clone().find(|&i| u[i].abs() > bound) {
                return Err(ModelError::BadInput(format!(
                    "input {} = {} is out of range: allowed [-{bound:e}, {bound:e}] {unit}",
                    INPUT_NAMES[i], u[i]
                )));
            }
        }
        let q = [u[6], u[7], u[8], u[9]];
        // (Scaled first, so that a norm of 1e-200 or 1e200 does not under- or overflow.)
        let big = q.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let scaled = if big > 0.0 { q.iter().map(|v| (v / big) * (v / big)).sum::<f64>().sqrt() } else { 0.0 };
        // (big * scaled is infinite for components near f64::MAX; the check only needs it
        // to be large, and the normalisation divides by big and scaled in turn.)
        let norm = big * scaled;
        if !(norm >= MIN_QUATERNION_NORM) {
            return Err(ModelError::BadInput(format!(
                "the attitude inputs qw, qx, qy, qz = {}, {}, {}, {} have norm {norm:e}, below {MIN_QUATERNION_NORM:e}: they must be a unit quaternion (the FMU normalises them)",
                q[0], q[1], q[2], q[3]
            )));
        }
        Ok(Pose {
            position: [u[0], u[1], u[2]],
            velocity: [u[3], u[4], u[5]],
            attitude: q.map(|v| (v / big) / scaled),
            rates: [u[10], u[11], u[12]],
        })
    }

    /// The extrapolated state `tau` seconds after the pose (the model's state layout;
    /// the impulse components zero): x + v tau, q (x) exp(tau (0, Omega) / 2), v and
    /// Omega unchanged.
    #[inline]
    pub fn state_after(&self, tau: f64) -> State {
        let [w, x, y, z] = self.attitude;
        let [p, q, r] = self.rates;
        let rate = (p * p + q * q + r * r).sqrt();
        let half = 0.5 * rate * tau;
        // (cos(half), sin(half) Omega / |Omega|), with sin(half) / |Omega| by its series
        // where |Omega| tau is small (no division by a vanishing rate).
        let (c, s_over_rate) = if half.abs() < 1e-4 {
            let h2 = half * half;
            (1.0 - 0.5 * h2 * (1.0 - h2 / 12.0), 0.5 * tau * (1.0 - h2 / 6.0 * (1.0 - h2 / 20.0)))
        } else {
            let (s, c) = half.sin_cos();
            (c, s / rate)
        };
        let (dx, dy, dz) = (s_over_rate * p, s_over_rate * q, s_over_rate * r);
        let mut out = [0.0; N];
        for k in 0..3 {
            out[k] = self.position[k] + self.velocity[k] * tau;
            out[3 + k] = self.velocity[k];
            out[10 + k] = self.rates[k];
        }
        // q (x) dq (Hamilton).
        out[6] = w * c - x * dx - y * dy - z * dz;
        out[7] = w * dx + x * c + y * dz - z * dy;
        out[8] = w * dy - x * dz + y * c + z * dx;
        out[9] = w * dz + x * dy - y * dx + z * c;
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::dynamics::quaternion_from_euler;

    fn inputs(q: [f64; 4], w: [f64; 3]) -> [f64; 13] {
        [1.0, 2.0, -3.0, 0.5, -0.25, 2.0, q[0], q[1], q[2], q[3], w[0], w[1], w[2]]
    }

    #[test]
    fn bad_inputs_are_named() {
        let mut u = inputs([1.0, 0.0, 0.0, 0.0], [0.0; 3]);
        u[4] = f64::NAN;
        let e = Pose::from_inputs(&u).unwrap_err().to_string();
        assert!(e.contains("input vy = NaN"), "{e}");
        for q in [[0.0; 4], [1e-7, 0.0, 0.0, 0.0], [0.0, -4e-7, 3e-7, 0.0]] {
            let e = Pose::from_inputs(&inputs(q, [0.0; 3])).unwrap_err().to_string();
            assert!(e.contains("qw, qx, qy, qz") && e.contains("below 1e-6"), "{e}");
        }
        // Tiny and huge but usable quaternions are normalised.
        let mut far = inputs([1.0, 0.0, 0.0, 0.0], [0.0; 3]);
        far[1] = -2e7;
        assert!(Pose::from_inputs(&far).unwrap_err().to_string().contains("input y = -20000000 is out of range: allowed [-1e7, 1e7] m"));
        let fast = inputs([1.0, 0.0, 0.0, 0.0], [0.0, 2e4, 0.0]);
        assert!(Pose::from_inputs(&fast).unwrap_err().to_string().contains("input q = 20000 is out of range"));
        for q in [[2e-6, 0.0, 0.0, 0.0], [3e200, 4e200, 0.0, 0.0]] {
            let p = Pose::from_inputs(&inputs(q, [0.0; 3])).unwrap();
            let n: f64 = p.attitude.iter().map(|v| v * v).sum();
            assert!((n - 1.0).abs() < 1e-15, "{q:?}: {n}");
        }
    }

    #[test]
    fn extrapolation_is_the_constant_rate_motion() {
        // Against the quaternion ODE q' = q (0, Omega) / 2 integrated by small RK4 steps.
        let q0 = quaternion_from_euler(0.3, -0.2, 1.1);
        for w in [[0.0, 0.0, 0.0], [4.0, -2.0, 7.0], [1e-9, 0.0, 3e-9], [300.0, 0.0, 0.0]] {
            let pose = Pose::from_inputs(&inputs(q0, w)).unwrap();
            let tau = 2e-3;
            let y = pose.state_after(tau);
            let f = |q: [f64; 4]| {
                let [qw, qx, qy, qz] = q;
                [
                    0.5 * (-qx * w[0] - qy * w[1] - qz * w[2]),
                    0.5 * (qw * w[0] + qy * w[2] - qz * w[1]),
                    0.5 * (qw * w[1] + qz * w[0] - qx * w[2]),
                    0.5 * (qw * w[2] + qx * w[1] - qy * w[0]),
                ]
            };
            let mut q = pose.attitude;
            let n = 1000;
            let h = tau / n as f64;
            for _ in 0..n {
                let add = |a: [f64; 4], b: [f64; 4], s: f64| [a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2], a[3] + s * b[3]];
                let k1 = f(q);
                let k2 = f(add(q, k1, 0.5 * h));
                let k3 = f(add(q, k2, 0.5 * h));
                let k4 = f(add(q, k3, h));
                for i in 0..4 {
                    q[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
                }
            }
            for i in 0..4 {
                assert!((y[6 + i] - q[i]).abs() < 1e-13, "{w:?}: component {i}: {} vs {}", y[6 + i], q[i]);
            }
            assert_eq!([y[0], y[1], y[2]], [1.0 + 0.5 * tau, 2.0 - 0.25 * tau, -3.0 + 2.0 * tau]);
            assert_eq!([y[3], y[4], y[5], y[10], y[11], y[12]], [0.5, -0.25, 2.0, w[0], w[1], w[2]]);
        }
        // At tau = 0 the pose itself.
        let pose = Pose::from_inputs(&inputs(q0, [4.0, -2.0, 7.0])).unwrap();
        assert_eq!(pose.state_after(0.0)[6..10], pose.attitude);
    }
}
