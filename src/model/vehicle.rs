//! The five-sphere quadrotor (SPEC section 2): geometry, mass and inertia from
//! the parts, and the thrust force and moment (SPEC section 5).

use super::params::Parameters;
use nalgebra::Vector3;

/// Arm directions zeta_i for motors 1..4: front-right, rear-left, front-left, rear-right.
pub const MOTOR_ANGLES: [f64; 4] = [
    std::f64::consts::FRAC_PI_4,
    5.0 * std::f64::consts::FRAC_PI_4,
    7.0 * std::f64::consts::FRAC_PI_4,
    3.0 * std::f64::consts::FRAC_PI_4,
];

/// Names of the five spheres, index 0 the body, 1..4 the motors.
pub const SPHERE_NAMES: [&str; 5] = ["body", "motor 1", "motor 2", "motor 3", "motor 4"];

#[derive(Debug, Clone, PartialEq)]
pub struct Vehicle {
    pub mass: f64,
    /// Principal moments of inertia (body axes are principal by symmetry).
    pub inertia: Vector3<f64>,
    /// Sphere centres in body axes, index 0 the body sphere at G.
    pub offsets: [Vector3<f64>; 5],
    pub radii: [f64; 5],
    pub drag_coefficients: [f64; 5],
    pub max_thrust: f64,
    pub yaw_moment_coefficient: f64,
}

impl Vehicle {
    pub fn new(p: &Parameters) -> Vehicle {
        let (rb, l) = (p.body_radius, p.arm_length);
        let arm = rb + l;
        let mut offsets = [Vector3::zeros(); 5];
        for (i, z) in MOTOR_ANGLES.iter().enumerate() {
            offsets[i + 1] = Vector3::new(arm * z.cos(), arm * z.sin(), 0.0);
        }
        let mass = p.body_mass + 4.0 * p.motor_mass + 4.0 * p.arm_mass;
        let i_body = 0.4 * p.body_mass * rb * rb;
        let k = l * l / 6.0 + 2.0 * (0.5 * l + rb).powi(2);
        let lm = 2.0 * arm * arm;
        let inertia = Vector3::new(
            i_body + p.arm_mass * k + p.motor_mass * lm,
            i_body + p.arm_mass * k + p.motor_mass * lm,
            i_body + 2.0 * p.arm_mass * k + 2.0 * p.motor_mass * lm,
        );
        let rm = p.motor_radius;
        let (cb, cm) = (p.body_drag_coefficient, p.motor_drag_coefficient);
        Vehicle {
            mass,
            inertia,
            offsets,
            radii: [rb, rm, rm, rm, rm],
            drag_coefficients: [cb, cm, cm, cm, cm],
            max_thrust: p.max_thrust,
            yaw_moment_coefficient: p.yaw_moment_coefficient,
        }
    }

    /// Thrust commands clamped to [0, T_max] (NaN is refused before it gets here).
    pub fn clamp_thrust(&self, t: [f64; 4]) -> [f64; 4] {
        t.map(|x| x.clamp(0.0, self.max_thrust))
    }

    /// Thrust force and moment in body axes for clamped thrusts.
    pub fn thrust_load(&self, t: &[f64; 4]) -> (Vector3<f64>, Vector3<f64>) {
        let total: f64 = t.iter().sum();
        let force = Vector3::new(0.0, 0.0, -total);
        let mut moment = Vector3::zeros();
        for i in 0..4 {
            let r = self.offsets[i + 1];
            // r x (-T z) = -T (r_y, -r_x, 0)
            moment += Vector3::new(-t[i] * r.y, t[i] * r.x, 0.0);
        }
        moment.z += self.yaw_moment_coefficient * (t[0] + t[1] - t[2] - t[3]);
        (force, moment)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_mass_and_inertia() {
        let v = Vehicle::new(&Parameters::default());
        assert!((v.mass - 2.0).abs() < 1e-15);
        assert!((v.inertia.x - 0.01875).abs() < 1e-15);
        assert!((v.inertia.y - 0.01875).abs() < 1e-15);
        assert!((v.inertia.z - 0.0365).abs() < 1e-15);
    }

    #[test]
    fn motor_layout_is_quad_x() {
        let v = Vehicle::new(&Parameters::default());
        let o = &v.offsets;
        // 1 front-right, 2 rear-left, 3 front-left, 4 rear-right (x forward, y right).
        assert!(o[1].x > 0.0 && o[1].y > 0.0);
        assert!(o[2].x < 0.0 && o[2].y < 0.0);
        assert!(o[3].x > 0.0 && o[3].y < 0.0);
        assert!(o[4].x < 0.0 && o[4].y > 0.0);
        for r in &o[1..] {
            assert!((r.norm() - 0.2).abs() < 1e-15);
        }
    }

    #[test]
    fn thrust_moments() {
        let p = Parameters { yaw_moment_coefficient: 0.01, ..Parameters::default() };
        let v = Vehicle::new(&p);
        let (f, m) = v.thrust_load(&[1.0, 0.0, 0.0, 0.0]);
        assert_eq!(f, Vector3::new(0.0, 0.0, -1.0));
        // Motor 1 (front-right) lifts the right side and the nose: roll left (< 0), pitch up (> 0).
        let a = 0.2 * std::f64::consts::FRAC_1_SQRT_2;
        assert!((m.x + a).abs() < 1e-15 && (m.y - a).abs() < 1e-15);
        assert!((m.z - 0.01).abs() < 1e-15);
        let (_, m) = v.thrust_load(&[1.0, 1.0, 1.0, 1.0]);
        assert!(m.norm() < 1e-15);
        assert_eq!(v.clamp_thrust([-1.0, 5.0, 200.0, 0.0]), [0.0, 5.0, 100.0, 0.0]);
    }
}
