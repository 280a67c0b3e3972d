//! The few quaternion operations of the simulation's inner loop, in plain arithmetic (the
//! loop runs once per gyro sample; nalgebra's generic quaternions are an order of magnitude
//! slower in unoptimised test builds). Hamilton convention, `q ⊗ v ⊗ q*` rotates v; a
//! quaternion here is a rotation body → inertial. Checked against nalgebra in the tests.

use nalgebra::{Quaternion, UnitQuaternion, Vector3};

/// A unit quaternion (w, x, y, z).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quat {
    /// Scalar part.
    pub w: f64,
    /// Vector part.
    pub v: [f64; 3],
}

impl Quat {
    /// The identity.
    pub const IDENTITY: Quat = Quat {
        w: 1.0,
        v: [0.0; 3],
    };

    /// exp(θ/2): the rotation by the rotation vector `theta` (angle × unit axis, rad).
    #[inline]
    pub fn from_rotation_vector(theta: &[f64; 3]) -> Quat {
        let a2 = theta[0] * theta[0] + theta[1] * theta[1] + theta[2] * theta[2];
        // sin(a/2)/a and cos(a/2) by series below 1e-4 rad (error < 1e-18), directly above.
        let (s, c) = if a2 < 1e-8 {
            (0.5 - a2 / 48.0, 1.0 - a2 / 8.0 + a2 * a2 / 384.0)
        } else {
            let a = a2.sqrt();
            let (sh, ch) = (0.5 * a).sin_cos();
            (sh / a, ch)
        };
        Quat {
            w: c,
            v: [theta[0] * s, theta[1] * s, theta[2] * s],
        }
    }

    /// self ⊗ o.
    #[inline]
    pub fn mul(&self, o: &Quat) -> Quat {
        let (a, b) = (&self.v, &o.v);
        Quat {
            w: self.w * o.w - a[0] * b[0] - a[1] * b[1] - a[2] * b[2],
            v: [
                self.w * b[0] + o.w * a[0] + a[1] * b[2] - a[2] * b[1],
                self.w * b[1] + o.w * a[1] + a[2] * b[0] - a[0] * b[2],
                self.w * b[2] + o.w * a[2] + a[0] * b[1] - a[1] * b[0],
            ],
        }
    }

    /// Renormalised to unit length.
    #[inline]
    pub fn normalized(&self) -> Quat {
        let n = (self.w * self.w
            + self.v[0] * self.v[0]
            + self.v[1] * self.v[1]
            + self.v[2] * self.v[2])
            .sqrt();
        Quat {
            w: self.w / n,
            v: [self.v[0] / n, self.v[1] / n, self.v[2] / n],
        }
    }

    /// As a nalgebra unit quaternion.
    pub fn to_unit(&self) -> UnitQuaternion<f64> {
        UnitQuaternion::new_unchecked(Quaternion::new(self.w, self.v[0], self.v[1], self.v[2]))
    }

    /// From a nalgebra unit quaternion.
    pub fn from_unit(q: &UnitQuaternion<f64>) -> Quat {
        Quat {
            w: q.w,
            v: [q.i, q.j, q.k],
        }
    }

    /// The vector rotated by self.
    pub fn rotate(&self, v: &Vector3<f64>) -> Vector3<f64> {
        self.to_unit() * v
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Product, exponential and rotation against nalgebra's (an independent implementation):
    /// agreement to rounding, including rotation vectors around the series switch point.
    #[test]
    fn matches_nalgebra() {
        let a = [0.3, -1.2, 0.7];
        for scale in [1e-9, 9.99e-5, 1.0001e-4, 0.01, 1.0, 3.0] {
            let t = [a[0] * scale, a[1] * scale, a[2] * scale];
            let q = Quat::from_rotation_vector(&t);
            let n = UnitQuaternion::from_scaled_axis(Vector3::from(t));
            assert!((q.to_unit().coords - n.coords).norm() < 1e-15, "{scale}");
        }
        let p = Quat::from_rotation_vector(&[0.1, 0.2, -0.3]);
        let q = Quat::from_rotation_vector(&[-0.5, 0.05, 0.4]);
        let pq = p.mul(&q).to_unit();
        assert!((pq.coords - (p.to_unit() * q.to_unit()).coords).norm() < 1e-15);
        let v = Vector3::new(1.0, -2.0, 0.5);
        assert!((p.rotate(&v) - p.to_unit() * v).norm() < 1e-15);
    }
}
