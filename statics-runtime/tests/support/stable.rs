//! Hand-written robots for the stability tests (exact derivatives written out).

use super::{chain, Plane, G};
use nalgebra::{Matrix3, SMatrix, SVector, Vector2, Vector3};
use statics_runtime::{ConstrainedStatics, FrameId, JointLimits, Wrench};

fn lookup<R>(names: &[&str], name: &str) -> Option<FrameId<R>> {
    names
        .iter()
        .position(|n| *n == name)
        .map(|i| FrameId::__new(i as u16))
}

fn rot_z(t: f64) -> Matrix3<f64> {
    let (s, c) = t.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

fn rot_y(t: f64) -> Matrix3<f64> {
    let (s, c) = t.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

/// Inverted pendulum with a torsion spring: one revolute joint about z, point mass `m` at the
/// tip, distance `l`, `q = 0` upright: tip `(−l sin q, l cos q)`,
/// `V = m g l cos q + ½ k q²`. Each of the `K` rows is a unilateral wall `x = wallᵢ` on the
/// `+x` side of the tip: `φᵢ = x_tip − wallᵢ = −l sin q − wallᵢ` (the penetration depth).
pub struct SpringPendulum<const K: usize> {
    /// Mass, kg.
    pub m: f64,
    /// Length, m.
    pub l: f64,
    /// Torsion spring stiffness, N·m/rad.
    pub k: f64,
    /// Wall positions.
    pub walls: [f64; K],
}

impl<const K: usize> SpringPendulum<K> {
    fn tip(&self, q: f64) -> [f64; 2] {
        [-self.l * q.sin(), self.l * q.cos()]
    }
}

impl<const K: usize> ConstrainedStatics<1, K, 0> for SpringPendulum<K> {
    const JOINT_NAMES: [&'static str; 1] = ["q"];
    const JOINT_LIMITS: [JointLimits; 1] = [JointLimits::UNBOUNDED; 1];
    const FRAME_NAMES: &'static [&'static str] = &["link", "tip"];
    const CONSTRAINT_NAMES: [&'static str; K] = ["wall"; K];
    const UNILATERAL: [bool; K] = [true; K];
    const WRENCH_FRAMES: [&'static str; 0] = [];

    fn frame(name: &str) -> Option<FrameId<Self>> {
        lookup(Self::FRAME_NAMES, name)
    }
    fn potential(&self, q: &SVector<f64, 1>) -> f64 {
        self.m * G * self.l * q[0].cos() + 0.5 * self.k * q[0] * q[0]
    }
    fn gravity_torque(&self, q: &SVector<f64, 1>) -> SVector<f64, 1> {
        SVector::from([-self.m * G * self.l * q[0].sin() + self.k * q[0]])
    }
    fn gravity_stiffness(&self, q: &SVector<f64, 1>) -> SMatrix<f64, 1, 1> {
        SMatrix::from([[-self.m * G * self.l * q[0].cos() + self.k]])
    }
    fn frame_position(&self, f: FrameId<Self>, q: &SVector<f64, 1>) -> Vector3<f64> {
        if f.index() == 0 {
            Vector3::zeros()
        } else {
            let [x, y] = self.tip(q[0]);
            Vector3::new(x, y, 0.0)
        }
    }
    fn frame_rotation(&self, _f: FrameId<Self>, q: &SVector<f64, 1>) -> Matrix3<f64> {
        rot_z(q[0])
    }
    fn frame_jacobian(&self, f: FrameId<Self>, q: &SVector<f64, 1>) -> SMatrix<f64, 6, 1> {
        let mut j = SMatrix::<f64, 6, 1>::zeros();
        if f.index() == 1 {
            j[0] = -self.l * q[0].cos();
            j[1] = -self.l * q[0].sin();
        }
        j[5] = 1.0;
        j
    }
    fn constraints(&self, q: &SVector<f64, 1>) -> SVector<f64, K> {
        let x = self.tip(q[0])[0];
        SVector::from_fn(|i, _| x - self.walls[i])
    }
    fn contact_normals(&self, _q: &SVector<f64, 1>) -> SMatrix<f64, 3, K> {
        SMatrix::from_fn(|r, _| if r == 0 { -1.0 } else { 0.0 })
    }
    fn constraint_jacobian(&self, q: &SVector<f64, 1>) -> SMatrix<f64, K, 1> {
        SMatrix::from_element(-self.l * q[0].cos())
    }
    fn constraint_curvature(
        &self,
        q: &SVector<f64, 1>,
        lambda: &SVector<f64, K>,
    ) -> SMatrix<f64, 1, 1> {
        SMatrix::from([[lambda.sum() * self.l * q[0].sin()]])
    }
    fn wrench_torque(&self, _q: &SVector<f64, 1>, _w: &[Wrench; 0]) -> SVector<f64, 1> {
        SVector::zeros()
    }
    fn wrench_stiffness(&self, _q: &SVector<f64, 1>, _w: &[Wrench; 0]) -> SMatrix<f64, 1, 1> {
        SMatrix::zeros()
    }
    fn actuator_torque(
        &self,
        q: &SVector<f64, 1>,
        _w: &[Wrench; 0],
        lambda: &SVector<f64, K>,
    ) -> SVector<f64, 1> {
        self.gravity_torque(q) + self.constraint_jacobian(q).transpose() * lambda
    }
}

/// A bead of mass `m` on a circular wire of radius `r` about the origin, in the vertical plane:
/// `q = (x, y)` (two prismatic joints), gravity along −y, `V = m g y`, `φ = x² + y² − r²`
/// (bilateral).
pub struct Bead {
    /// Mass, kg.
    pub m: f64,
    /// Wire radius, m.
    pub r: f64,
}

impl ConstrainedStatics<2, 1, 0> for Bead {
    const JOINT_NAMES: [&'static str; 2] = ["x", "y"];
    const JOINT_LIMITS: [JointLimits; 2] = [JointLimits::UNBOUNDED; 2];
    const FRAME_NAMES: &'static [&'static str] = &["bead"];
    const CONSTRAINT_NAMES: [&'static str; 1] = ["wire"];
    const UNILATERAL: [bool; 1] = [false];
    const WRENCH_FRAMES: [&'static str; 0] = [];

    fn frame(name: &str) -> Option<FrameId<Self>> {
        lookup(Self::FRAME_NAMES, name)
    }
    fn potential(&self, q: &SVector<f64, 2>) -> f64 {
        self.m * G * q[1]
    }
    fn gravity_torque(&self, _q: &SVector<f64, 2>) -> SVector<f64, 2> {
        Vector2::new(0.0, self.m * G)
    }
    fn gravity_stiffness(&self, _q: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        SMatrix::zeros()
    }
    fn frame_position(&self, _f: FrameId<Self>, q: &SVector<f64, 2>) -> Vector3<f64> {
        Vector3::new(q[0], q[1], 0.0)
    }
    fn frame_rotation(&self, _f: FrameId<Self>, _q: &SVector<f64, 2>) -> Matrix3<f64> {
        Matrix3::identity()
    }
    fn frame_jacobian(&self, _f: FrameId<Self>, _q: &SVector<f64, 2>) -> SMatrix<f64, 6, 2> {
        SMatrix::<f64, 6, 2>::identity()
    }
    fn constraints(&self, q: &SVector<f64, 2>) -> SVector<f64, 1> {
        SVector::from([q.norm_squared() - self.r * self.r])
    }
    fn contact_normals(&self, _q: &SVector<f64, 2>) -> SMatrix<f64, 3, 1> {
        SMatrix::zeros()
    }
    fn constraint_jacobian(&self, q: &SVector<f64, 2>) -> SMatrix<f64, 1, 2> {
        (q * 2.0).transpose()
    }
    fn constraint_curvature(
        &self,
        _q: &SVector<f64, 2>,
        lambda: &SVector<f64, 1>,
    ) -> SMatrix<f64, 2, 2> {
        SMatrix::<f64, 2, 2>::identity() * (2.0 * lambda[0])
    }
    fn wrench_torque(&self, _q: &SVector<f64, 2>, _w: &[Wrench; 0]) -> SVector<f64, 2> {
        SVector::zeros()
    }
    fn wrench_stiffness(&self, _q: &SVector<f64, 2>, _w: &[Wrench; 0]) -> SMatrix<f64, 2, 2> {
        SMatrix::zeros()
    }
    fn actuator_torque(
        &self,
        q: &SVector<f64, 2>,
        _w: &[Wrench; 0],
        lambda: &SVector<f64, 1>,
    ) -> SVector<f64, 2> {
        self.gravity_torque(q) + self.constraint_jacobian(q).transpose() * lambda
    }
}

/// A planar serial chain of `N` revolute joints about z (link `i` of length `lengths[i]`, its
/// mass at mid-link, gravity along −y; see [`chain`]), one wrench site at the tip `ee`, and the
/// tip held on the line `n · p_tip = c` by one bilateral row `φ = n · p_tip − c`. With `N = 2`
/// and `n = (0, 1)` this is the 2R arm on a horizontal rail `y = c`.
pub struct TipChain<const N: usize> {
    /// Link lengths, m.
    pub lengths: [f64; N],
    /// Link masses, kg.
    pub masses: [f64; N],
    /// The line the tip is held on.
    pub line: Plane,
}

impl<const N: usize> TipChain<N> {
    fn site(&self, f: FrameId<Self>) -> (usize, f64) {
        if f.index() == 0 {
            (0, 0.0)
        } else {
            (N - 1, self.lengths[N - 1])
        }
    }
    /// Position, Jacobian and Hessian of the tip.
    pub fn tip(&self, q: &SVector<f64, N>) -> chain::Point<N> {
        chain::point(q, &self.lengths, N - 1, self.lengths[N - 1])
    }
}

impl<const N: usize> ConstrainedStatics<N, 1, 1> for TipChain<N> {
    const JOINT_NAMES: [&'static str; N] = ["q"; N];
    const JOINT_LIMITS: [JointLimits; N] = [JointLimits::UNBOUNDED; N];
    const FRAME_NAMES: &'static [&'static str] = &["link0", "ee"];
    const CONSTRAINT_NAMES: [&'static str; 1] = ["line"];
    const UNILATERAL: [bool; 1] = [false];
    const WRENCH_FRAMES: [&'static str; 1] = ["ee"];

    fn frame(name: &str) -> Option<FrameId<Self>> {
        lookup(Self::FRAME_NAMES, name)
    }
    fn potential(&self, q: &SVector<f64, N>) -> f64 {
        chain::gravity(q, &self.lengths, &self.masses, G).0
    }
    fn gravity_torque(&self, q: &SVector<f64, N>) -> SVector<f64, N> {
        chain::gravity(q, &self.lengths, &self.masses, G).1
    }
    fn gravity_stiffness(&self, q: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        chain::gravity(q, &self.lengths, &self.masses, G).2
    }
    fn frame_position(&self, f: FrameId<Self>, q: &SVector<f64, N>) -> Vector3<f64> {
        let (k, d) = self.site(f);
        chain::frame(q, &self.lengths, k, d).0
    }
    fn frame_rotation(&self, f: FrameId<Self>, q: &SVector<f64, N>) -> Matrix3<f64> {
        let (k, d) = self.site(f);
        chain::frame(q, &self.lengths, k, d).1
    }
    fn frame_jacobian(&self, f: FrameId<Self>, q: &SVector<f64, N>) -> SMatrix<f64, 6, N> {
        let (k, d) = self.site(f);
        chain::frame(q, &self.lengths, k, d).2
    }
    fn constraints(&self, q: &SVector<f64, N>) -> SVector<f64, 1> {
        let p = self.tip(q).pos;
        let n = self.line.normal;
        SVector::from([n[0] * p[0] + n[1] * p[1] - self.line.offset])
    }
    fn contact_normals(&self, _q: &SVector<f64, N>) -> SMatrix<f64, 3, 1> {
        SMatrix::zeros()
    }
    fn constraint_jacobian(&self, q: &SVector<f64, N>) -> SMatrix<f64, 1, N> {
        let p = self.tip(q);
        let n = self.line.normal;
        SMatrix::from_fn(|_, j| n[0] * p.jac[j][0] + n[1] * p.jac[j][1])
    }
    fn constraint_curvature(
        &self,
        q: &SVector<f64, N>,
        lambda: &SVector<f64, 1>,
    ) -> SMatrix<f64, N, N> {
        let p = self.tip(q);
        let n = self.line.normal;
        SMatrix::from_fn(|a, b| lambda[0] * (n[0] * p.hess[a][b][0] + n[1] * p.hess[a][b][1]))
    }
    fn wrench_torque(&self, q: &SVector<f64, N>, w: &[Wrench; 1]) -> SVector<f64, N> {
        let p = self.tip(q);
        let (f, m) = (w[0].force, w[0].moment);
        SVector::from_fn(|j, _| f.x * p.jac[j][0] + f.y * p.jac[j][1] + m.z)
    }
    fn wrench_stiffness(&self, q: &SVector<f64, N>, w: &[Wrench; 1]) -> SMatrix<f64, N, N> {
        let p = self.tip(q);
        let f = w[0].force;
        SMatrix::from_fn(|a, b| f.x * p.hess[a][b][0] + f.y * p.hess[a][b][1])
    }
    fn actuator_torque(
        &self,
        q: &SVector<f64, N>,
        w: &[Wrench; 1],
        lambda: &SVector<f64, 1>,
    ) -> SVector<f64, N> {
        self.gravity_torque(q)
            + self.wrench_torque(q, w)
            + self.constraint_jacobian(q).transpose() * lambda
    }
}

/// A point mass `m` on two prismatic joints `q = (x, y)`, gravity along −y, held by two linear
/// springs: `V = m g y + ½ kx (x − x0)² + ½ ky (y − y0)²`. Two unilateral contacts: a table
/// `y ≥ 0` (`φ₀ = −y`) and a wall `x ≤ wall` (`φ₁ = x − wall`), so
/// `J_φ = [[0, −1], [1, 0]]` and the balance at `τ_a = 0` is `λ₀ = m g + ky (y − y0)`,
/// `λ₁ = −kx (x − x0)`.
pub struct SpringMass {
    /// Mass, kg.
    pub m: f64,
    /// Horizontal spring stiffness, N/m (negative: a repelling magnet).
    pub kx: f64,
    /// Vertical spring stiffness, N/m.
    pub ky: f64,
    /// Rest position of the horizontal spring.
    pub x0: f64,
    /// Rest position of the vertical spring.
    pub y0: f64,
    /// Wall position.
    pub wall: f64,
}

impl ConstrainedStatics<2, 2, 0> for SpringMass {
    const JOINT_NAMES: [&'static str; 2] = ["x", "y"];
    const JOINT_LIMITS: [JointLimits; 2] = [JointLimits::UNBOUNDED; 2];
    const FRAME_NAMES: &'static [&'static str] = &["mass"];
    const CONSTRAINT_NAMES: [&'static str; 2] = ["table", "wall"];
    const UNILATERAL: [bool; 2] = [true, true];
    const WRENCH_FRAMES: [&'static str; 0] = [];

    fn frame(name: &str) -> Option<FrameId<Self>> {
        lookup(Self::FRAME_NAMES, name)
    }
    fn potential(&self, q: &SVector<f64, 2>) -> f64 {
        let (dx, dy) = (q[0] - self.x0, q[1] - self.y0);
        self.m * G * q[1] + 0.5 * self.kx * dx * dx + 0.5 * self.ky * dy * dy
    }
    fn gravity_torque(&self, q: &SVector<f64, 2>) -> SVector<f64, 2> {
        Vector2::new(
            self.kx * (q[0] - self.x0),
            self.m * G + self.ky * (q[1] - self.y0),
        )
    }
    fn gravity_stiffness(&self, _q: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        SMatrix::from([[self.kx, 0.0], [0.0, self.ky]])
    }
    fn frame_position(&self, _f: FrameId<Self>, q: &SVector<f64, 2>) -> Vector3<f64> {
        Vector3::new(q[0], q[1], 0.0)
    }
    fn frame_rotation(&self, _f: FrameId<Self>, _q: &SVector<f64, 2>) -> Matrix3<f64> {
        Matrix3::identity()
    }
    fn frame_jacobian(&self, _f: FrameId<Self>, _q: &SVector<f64, 2>) -> SMatrix<f64, 6, 2> {
        SMatrix::<f64, 6, 2>::identity()
    }
    fn constraints(&self, q: &SVector<f64, 2>) -> SVector<f64, 2> {
        Vector2::new(-q[1], q[0] - self.wall)
    }
    fn contact_normals(&self, _q: &SVector<f64, 2>) -> SMatrix<f64, 3, 2> {
        SMatrix::from([[0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])
    }
    fn constraint_jacobian(&self, _q: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        // Rows: ∂(−y) = (0, −1), ∂(x − wall) = (1, 0); `from` takes columns.
        SMatrix::from([[0.0, 1.0], [-1.0, 0.0]])
    }
    fn constraint_curvature(
        &self,
        _q: &SVector<f64, 2>,
        _lambda: &SVector<f64, 2>,
    ) -> SMatrix<f64, 2, 2> {
        SMatrix::zeros()
    }
    fn wrench_torque(&self, _q: &SVector<f64, 2>, _w: &[Wrench; 0]) -> SVector<f64, 2> {
        SVector::zeros()
    }
    fn wrench_stiffness(&self, _q: &SVector<f64, 2>, _w: &[Wrench; 0]) -> SMatrix<f64, 2, 2> {
        SMatrix::zeros()
    }
    fn actuator_torque(
        &self,
        q: &SVector<f64, 2>,
        _w: &[Wrench; 0],
        lambda: &SVector<f64, 2>,
    ) -> SVector<f64, 2> {
        self.gravity_torque(q) + self.constraint_jacobian(q).transpose() * lambda
    }
}

/// A two-axis gimbal: joint 0 about world z, joint 1 about the yoke's y axis (`R = R_z(q₀)
/// R_y(q₁)`), both origins at the world origin, torsion springs `V = ½ (k₀ q₀² + k₁ q₁²)`, and
/// one wrench site at the `end` frame. A constant world moment `m` there gives
/// `Jᵀw = (m_z, −m_x sin q₀ + m_y cos q₀)`, whose derivative
/// `[[0, 0], [−m_x cos q₀ − m_y sin q₀, 0]]` is not symmetric: a constant moment is not
/// conservative.
pub struct Gimbal {
    /// Spring stiffnesses, N·m/rad.
    pub k: [f64; 2],
}

impl ConstrainedStatics<2, 0, 1> for Gimbal {
    const JOINT_NAMES: [&'static str; 2] = ["yaw", "pitch"];
    const JOINT_LIMITS: [JointLimits; 2] = [JointLimits::UNBOUNDED; 2];
    const FRAME_NAMES: &'static [&'static str] = &["yoke", "end"];
    const CONSTRAINT_NAMES: [&'static str; 0] = [];
    const UNILATERAL: [bool; 0] = [];
    const WRENCH_FRAMES: [&'static str; 1] = ["end"];

    fn frame(name: &str) -> Option<FrameId<Self>> {
        lookup(Self::FRAME_NAMES, name)
    }
    fn potential(&self, q: &SVector<f64, 2>) -> f64 {
        0.5 * (self.k[0] * q[0] * q[0] + self.k[1] * q[1] * q[1])
    }
    fn gravity_torque(&self, q: &SVector<f64, 2>) -> SVector<f64, 2> {
        Vector2::new(self.k[0] * q[0], self.k[1] * q[1])
    }
    fn gravity_stiffness(&self, _q: &SVector<f64, 2>) -> SMatrix<f64, 2, 2> {
        SMatrix::from([[self.k[0], 0.0], [0.0, self.k[1]]])
    }
    fn frame_position(&self, _f: FrameId<Self>, _q: &SVector<f64, 2>) -> Vector3<f64> {
        Vector3::zeros()
    }
    fn frame_rotation(&self, f: FrameId<Self>, q: &SVector<f64, 2>) -> Matrix3<f64> {
        if f.index() == 0 {
            rot_z(q[0])
        } else {
            rot_z(q[0]) * rot_y(q[1])
        }
    }
    fn frame_jacobian(&self, f: FrameId<Self>, q: &SVector<f64, 2>) -> SMatrix<f64, 6, 2> {
        let mut j = SMatrix::<f64, 6, 2>::zeros();
        j[(5, 0)] = 1.0;
        if f.index() == 1 {
            let (s, c) = q[0].sin_cos();
            j[(3, 1)] = -s;
            j[(4, 1)] = c;
        }
        j
    }
    fn constraints(&self, _q: &SVector<f64, 2>) -> SVector<f64, 0> {
        SVector::zeros()
    }
    fn contact_normals(&self, _q: &SVector<f64, 2>) -> SMatrix<f64, 3, 0> {
        SMatrix::zeros()
    }
    fn constraint_jacobian(&self, _q: &SVector<f64, 2>) -> SMatrix<f64, 0, 2> {
        SMatrix::zeros()
    }
    fn constraint_curvature(
        &self,
        _q: &SVector<f64, 2>,
        _lambda: &SVector<f64, 0>,
    ) -> SMatrix<f64, 2, 2> {
        SMatrix::zeros()
    }
    fn wrench_torque(&self, q: &SVector<f64, 2>, w: &[Wrench; 1]) -> SVector<f64, 2> {
        let (s, c) = q[0].sin_cos();
        let m = w[0].moment;
        Vector2::new(m.z, -m.x * s + m.y * c)
    }
    fn wrench_stiffness(&self, q: &SVector<f64, 2>, w: &[Wrench; 1]) -> SMatrix<f64, 2, 2> {
        let (s, c) = q[0].sin_cos();
        let m = w[0].moment;
        // Column-major: column 0 is ∂(Jᵀw)/∂q₀.
        SMatrix::from([[0.0, -m.x * c - m.y * s], [0.0, 0.0]])
    }
    fn actuator_torque(
        &self,
        q: &SVector<f64, 2>,
        w: &[Wrench; 1],
        _lambda: &SVector<f64, 0>,
    ) -> SVector<f64, 2> {
        self.gravity_torque(q) + self.wrench_torque(q, w)
    }
}

/// A matrix fixture: `V = ½ qᵀ A q` (`A` symmetric), linear constraints `φ = C q − e`
/// (bilateral), and a linear load torque `S q` standing in for a non-conservative load (its
/// stiffness `S` is returned by `wrench_stiffness` though there are no wrench sites). So the
/// Hessian is exactly `A + S` and the tangent space exactly `ker C`. Not a physical robot: its
/// frames are a single fixed one.
pub struct Quadratic<const N: usize, const K: usize> {
    /// Symmetric stiffness `A`.
    pub a: SMatrix<f64, N, N>,
    /// Extra stiffness `S` (any matrix).
    pub s: SMatrix<f64, N, N>,
    /// Constraint matrix `C`.
    pub c: SMatrix<f64, K, N>,
    /// Constraint offset `e`.
    pub e: SVector<f64, K>,
}

impl<const N: usize, const K: usize> ConstrainedStatics<N, K, 0> for Quadratic<N, K> {
    const JOINT_NAMES: [&'static str; N] = ["q"; N];
    const JOINT_LIMITS: [JointLimits; N] = [JointLimits::UNBOUNDED; N];
    const FRAME_NAMES: &'static [&'static str] = &["origin"];
    const CONSTRAINT_NAMES: [&'static str; K] = ["row"; K];
    const UNILATERAL: [bool; K] = [false; K];
    const WRENCH_FRAMES: [&'static str; 0] = [];

    fn frame(name: &str) -> Option<FrameId<Self>> {
        lookup(Self::FRAME_NAMES, name)
    }
    fn potential(&self, q: &SVector<f64, N>) -> f64 {
        0.5 * q.dot(&(self.a * q))
    }
    fn gravity_torque(&self, q: &SVector<f64, N>) -> SVector<f64, N> {
        self.a * q
    }
    fn gravity_stiffness(&self, _q: &SVector<f64, N>) -> SMatrix<f64, N, N> {
        self.a
    }
    fn frame_position(&self, _f: FrameId<Self>, _q: &SVector<f64, N>) -> Vector3<f64> {
        Vector3::zeros()
    }
    fn frame_rotation(&self, _f: FrameId<Self>, _q: &SVector<f64, N>) -> Matrix3<f64> {
        Matrix3::identity()
    }
    fn frame_jacobian(&self, _f: FrameId<Self>, _q: &SVector<f64, N>) -> SMatrix<f64, 6, N> {
        SMatrix::zeros()
    }
    fn constraints(&self, q: &SVector<f64, N>) -> SVector<f64, K> {
        self.c * q - self.e
    }
    fn contact_normals(&self, _q: &SVector<f64, N>) -> SMatrix<f64, 3, K> {
        SMatrix::zeros()
    }
    fn constraint_jacobian(&self, _q: &SVector<f64, N>) -> SMatrix<f64, K, N> {
        self.c
    }
    fn constraint_curvature(
        &self,
        _q: &SVector<f64, N>,
        _lambda: &SVector<f64, K>,
    ) -> SMatrix<f64, N, N> {
        SMatrix::zeros()
    }
    fn wrench_torque(&self, q: &SVector<f64, N>, _w: &[Wrench; 0]) -> SVector<f64, N> {
        self.s * q
    }
    fn wrench_stiffness(&self, _q: &SVector<f64, N>, _w: &[Wrench; 0]) -> SMatrix<f64, N, N> {
        self.s
    }
    fn actuator_torque(
        &self,
        q: &SVector<f64, N>,
        w: &[Wrench; 0],
        lambda: &SVector<f64, K>,
    ) -> SVector<f64, N> {
        self.gravity_torque(q) + self.wrench_torque(q, w) + self.c.transpose() * lambda
    }
}
