//! A spatial 4-joint arm implementing `ConstrainedStatics` by hand, for the payload tests
//! (included with `#[path]`; not part of `support/mod.rs`).
//!
//! Joints: base yaw about z, shoulder and elbow pitch about y, wrist roll about x. Frame `i` is
//! link `i`'s (after joint `i`); joint `i` sits at `OFFSETS[i]` in frame `i − 1` and turns
//! about `AXES[i]` (its own frame's axis). Links extend along their x axes. Gravity is
//! `(0, 0, −G)`. The masses are point masses `(link, mass, position in the link frame)`, so a
//! payload is one more mass. No constraints, no wrench sites; `gravity_stiffness` is a
//! central finite difference of `gravity_torque` (the payload tests do not use it).

use nalgebra::{Matrix3, Rotation3, SMatrix, SVector, Unit, Vector3};
use statics_runtime::{ConstrainedStatics, FrameId, JointLimits, Wrench};

/// Standard gravity of the arm.
pub const G: f64 = 9.81;

/// The arm's gravity vector, world axes.
pub fn gravity() -> Vector3<f64> {
    Vector3::new(0.0, 0.0, -G)
}

/// Joint positions in the parent frame.
const OFFSETS: [[f64; 3]; 4] = [
    [0.0, 0.0, 0.0],
    [0.0, 0.0, 0.4],
    [0.5, 0.0, 0.0],
    [0.4, 0.0, 0.0],
];
/// Joint axes in the joint's frame.
const AXES: [[f64; 3]; 4] = [
    [0.0, 0.0, 1.0],
    [0.0, 1.0, 0.0],
    [0.0, 1.0, 0.0],
    [1.0, 0.0, 0.0],
];
/// The tool frame: on link 3, at this offset, with link 3's axes.
pub const TOOL: [f64; 3] = [0.1, 0.0, 0.0];

/// The arm: point masses `(link, mass, position in the link frame)`.
#[derive(Clone, Debug)]
pub struct SpatialArm {
    /// The masses.
    pub masses: Vec<(usize, f64, Vector3<f64>)>,
}

impl SpatialArm {
    /// Links with masses and centres of mass off their axes.
    pub fn new() -> Self {
        SpatialArm {
            masses: vec![
                (0, 3.0, Vector3::new(0.02, -0.01, 0.2)),
                (1, 2.5, Vector3::new(0.25, 0.03, 0.01)),
                (2, 1.5, Vector3::new(0.2, -0.02, 0.015)),
                (3, 0.6, Vector3::new(0.05, 0.01, -0.01)),
            ],
        }
    }

    /// The same arm carrying a point payload `m` at `c` (tool axes) from the tool frame.
    pub fn with_payload(&self, m: f64, c: Vector3<f64>) -> Self {
        let mut arm = self.clone();
        arm.masses.push((3, m, Vector3::from(TOOL) + c));
        arm
    }

    /// Origins and rotations of the four link frames.
    fn links(q: &SVector<f64, 4>) -> ([Vector3<f64>; 4], [Matrix3<f64>; 4]) {
        let mut o = [Vector3::zeros(); 4];
        let mut r = [Matrix3::identity(); 4];
        let (mut po, mut pr) = (Vector3::zeros(), Matrix3::identity());
        for i in 0..4 {
            o[i] = po + pr * Vector3::from(OFFSETS[i]);
            let axis = Unit::new_normalize(Vector3::from(AXES[i]));
            r[i] = pr * Rotation3::from_axis_angle(&axis, q[i]).into_inner();
            po = o[i];
            pr = r[i];
        }
        (o, r)
    }

    /// Position, rotation and geometric Jacobian of the point `d` (link axes) on `link`.
    pub fn point(
        q: &SVector<f64, 4>,
        link: usize,
        d: &Vector3<f64>,
    ) -> (Vector3<f64>, Matrix3<f64>, SMatrix<f64, 6, 4>) {
        let (o, r) = Self::links(q);
        let p = o[link] + r[link] * d;
        let mut jac = SMatrix::<f64, 6, 4>::zeros();
        for j in 0..=link {
            let z = r[j] * Vector3::from(AXES[j]);
            let lin = z.cross(&(p - o[j]));
            for a in 0..3 {
                jac[(a, j)] = lin[a];
                jac[(a + 3, j)] = z[a];
            }
        }
        (p, r[link], jac)
    }

    fn site(f: FrameId<Self>) -> (usize, Vector3<f64>) {
        match f.index() {
            i @ 0..=3 => (i, Vector3::zeros()),
            _ => (3, Vector3::from(TOOL)),
        }
    }
}

impl Default for SpatialArm {
    fn default() -> Self {
        Self::new()
    }
}

impl ConstrainedStatics<4, 0, 0> for SpatialArm {
    const JOINT_NAMES: [&'static str; 4] = ["yaw", "shoulder", "elbow", "roll"];
    const JOINT_LIMITS: [JointLimits; 4] = [JointLimits::UNBOUNDED; 4];
    const FRAME_NAMES: &'static [&'static str] = &["base", "upper", "fore", "wrist", "tool"];
    const CONSTRAINT_NAMES: [&'static str; 0] = [];
    const UNILATERAL: [bool; 0] = [];
    const WRENCH_FRAMES: [&'static str; 0] = [];

    fn frame(name: &str) -> Option<FrameId<Self>> {
        Self::FRAME_NAMES
            .iter()
            .position(|n| *n == name)
            .map(|i| FrameId::__new(i as u16))
    }
    fn potential(&self, q: &SVector<f64, 4>) -> f64 {
        self.masses
            .iter()
            .map(|(link, m, c)| -m * gravity().dot(&Self::point(q, *link, c).0))
            .sum()
    }
    fn gravity_torque(&self, q: &SVector<f64, 4>) -> SVector<f64, 4> {
        // ∂V/∂q = −Σ m J_pᵀ γ.
        let mut t = SVector::<f64, 4>::zeros();
        for (link, m, c) in &self.masses {
            let jac = Self::point(q, *link, c).2;
            t -= jac.fixed_rows::<3>(0).transpose() * (gravity() * *m);
        }
        t
    }
    fn gravity_stiffness(&self, q: &SVector<f64, 4>) -> SMatrix<f64, 4, 4> {
        let h = 1e-6;
        let mut k = SMatrix::<f64, 4, 4>::zeros();
        for j in 0..4 {
            let mut e = SVector::<f64, 4>::zeros();
            e[j] = h;
            let d = (self.gravity_torque(&(q + e)) - self.gravity_torque(&(q - e))) / (2.0 * h);
            k.set_column(j, &d);
        }
        k
    }
    fn frame_position(&self, f: FrameId<Self>, q: &SVector<f64, 4>) -> Vector3<f64> {
        let (link, d) = Self::site(f);
        Self::point(q, link, &d).0
    }
    fn frame_rotation(&self, f: FrameId<Self>, q: &SVector<f64, 4>) -> Matrix3<f64> {
        let (link, d) = Self::site(f);
        Self::point(q, link, &d).1
    }
    fn frame_jacobian(&self, f: FrameId<Self>, q: &SVector<f64, 4>) -> SMatrix<f64, 6, 4> {
        let (link, d) = Self::site(f);
        Self::point(q, link, &d).2
    }
    fn constraints(&self, _q: &SVector<f64, 4>) -> SVector<f64, 0> {
        SVector::zeros()
    }
    fn contact_normals(&self, _q: &SVector<f64, 4>) -> SMatrix<f64, 3, 0> {
        SMatrix::zeros()
    }
    fn constraint_jacobian(&self, _q: &SVector<f64, 4>) -> SMatrix<f64, 0, 4> {
        SMatrix::zeros()
    }
    fn constraint_curvature(
        &self,
        _q: &SVector<f64, 4>,
        _lambda: &SVector<f64, 0>,
    ) -> SMatrix<f64, 4, 4> {
        SMatrix::zeros()
    }
    fn wrench_torque(&self, _q: &SVector<f64, 4>, _w: &[Wrench; 0]) -> SVector<f64, 4> {
        SVector::zeros()
    }
    fn wrench_stiffness(&self, _q: &SVector<f64, 4>, _w: &[Wrench; 0]) -> SMatrix<f64, 4, 4> {
        SMatrix::zeros()
    }
    fn actuator_torque(
        &self,
        q: &SVector<f64, 4>,
        _w: &[Wrench; 0],
        _lambda: &SVector<f64, 0>,
    ) -> SVector<f64, 4> {
        self.gravity_torque(q)
    }
}
