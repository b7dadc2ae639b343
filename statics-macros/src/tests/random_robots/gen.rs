//! Random kinematic trees, described four ways: a [`Model`] built directly, the same robot as
//! `#[statics(...)]` attribute text, a [`RefRobot`] from the oracle's builder, and URDF text
//! (extra frames become massless links on fixed joints there).

use crate::model::{
    Constraint, ConstraintKind, Expr, Frame, Joint, JointKind, Limits, Link, Model, Motion,
};
use statics_reference::{JointType, RefJoint, RefRobot, SplitMix64};
use std::f64::consts::{FRAC_PI_2, PI};
use std::fmt::Write;

/// One random robot.
pub struct Robot {
    pub model: Model,
    /// Values of the struct parameters.
    pub params: Vec<f64>,
    /// The robot as derive attributes (`None` when it has mimic joints, which attributes
    /// cannot describe).
    pub attributes: Option<String>,
    pub urdf: String,
    pub reference: RefRobot,
    /// Natural length scale (metres): 1 + the lengths of all offsets.
    pub length: f64,
    /// 1 + the sum of the |multipliers| of mimic joints: how many times a coordinate can act.
    pub multiplicity: f64,
}

/// An axis as written, and for a named one (`-y`) its index and sign.
type Axis = ([f64; 3], Option<(usize, f64)>);

struct Gen<'a> {
    rng: &'a mut SplitMix64,
    params: Vec<f64>,
}

fn b(e: Expr) -> Box<Expr> {
    Box::new(e)
}

/// The value of a model expression made of numbers and parameters.
pub fn value(e: &Expr, params: &[f64]) -> f64 {
    match e {
        Expr::Num(v) => *v,
        Expr::Param(i) => params[*i],
        Expr::Neg(a) => -value(a, params),
        Expr::Add(x, y) => value(x, params) + value(y, params),
        Expr::Sub(x, y) => value(x, params) - value(y, params),
        Expr::Mul(x, y) => value(x, params) * value(y, params),
        Expr::Div(x, y) => value(x, params) / value(y, params),
        other => panic!("not a parameter expression: {other:?}"),
    }
}

/// Attribute syntax for a model expression.
pub fn text(e: &Expr, m: &Model) -> String {
    let frame = |f: usize| m.frame_names()[f].clone();
    match e {
        Expr::Num(v) if *v < 0.0 => format!("(-{:?})", -v),
        Expr::Num(v) => format!("{v:?}"),
        Expr::Param(i) => m.params[*i].clone(),
        Expr::Coord(i) => m.coords[*i].clone(),
        Expr::FramePos(f, k) => format!("{}.{}", frame(*f), ["x", "y", "z"][*k as usize]),
        Expr::Neg(a) => format!("(-{})", text(a, m)),
        Expr::Add(x, y) => format!("({} + {})", text(x, m), text(y, m)),
        Expr::Sub(x, y) => format!("({} - {})", text(x, m), text(y, m)),
        Expr::Mul(x, y) => format!("({} * {})", text(x, m), text(y, m)),
        Expr::Div(x, y) => format!("({} / {})", text(x, m), text(y, m)),
        other => panic!("not generated: {other:?}"),
    }
}

impl Gen<'_> {
    fn chance(&mut self, p: f64) -> bool {
        self.rng.next_f64() < p
    }
    fn pick(&mut self, n: usize) -> usize {
        (self.rng.next_u64() % n as u64) as usize
    }
    /// `v` as a number, or through a fresh parameter in one of a few shapes.
    fn expr(&mut self, v: f64) -> Expr {
        if !self.chance(0.3) {
            return Expr::Num(v);
        }
        let k = self.params.len();
        let (e, pv) = match self.pick(4) {
            0 => (Expr::Param(k), v),
            1 => (Expr::Mul(b(Expr::Num(2.0)), b(Expr::Param(k))), v / 2.0),
            2 => (Expr::Div(b(Expr::Param(k)), b(Expr::Num(2.0))), v * 2.0),
            _ => (Expr::Neg(b(Expr::Param(k))), -v),
        };
        self.params.push(pv);
        e
    }
    fn vec3(&mut self, zero: f64, scale: f64) -> [Expr; 3] {
        if self.chance(zero) {
            return Expr::vec3([0.0; 3]);
        }
        [0, 1, 2].map(|_| {
            let v = if self.chance(0.3) {
                0.0
            } else {
                self.rng.uniform(-scale, scale)
            };
            self.expr(v)
        })
    }
    fn rpy(&mut self) -> [Expr; 3] {
        let turns = [0.0, FRAC_PI_2, -FRAC_PI_2, PI];
        match self.pick(20) {
            0..=8 => Expr::vec3([0.0; 3]),
            9..=12 => [0, 1, 2].map(|_| Expr::Num(turns[self.pick(4)])),
            13..=17 => [0, 1, 2].map(|_| Expr::Num(self.rng.uniform(-PI, PI))),
            _ => [0, 1, 2].map(|_| {
                let k = self.params.len();
                self.params.push(self.rng.uniform(-PI, PI));
                Expr::Param(k)
            }),
        }
    }
    /// A joint axis as written (and, for `±x`, `±y`, `±z`, which one); often the axis of the
    /// parent joint, so that consecutive revolute joints merge into one rotation.
    fn axis(&mut self, previous: Option<Axis>) -> Axis {
        match (self.pick(10), previous) {
            (0..=2, Some(p)) => p,
            (0..=5, _) => {
                let (k, s) = (self.pick(3), if self.chance(0.5) { 1.0 } else { -1.0 });
                let mut a = [0.0; 3];
                a[k] = s;
                (a, Some((k, s)))
            }
            _ => loop {
                let a = [0, 1, 2].map(|_| (self.rng.uniform(-2.0, 2.0) * 4.0).round() / 4.0);
                if a.iter().map(|v| v * v).sum::<f64>() > 0.01 {
                    break (a, None);
                }
            },
        }
    }
}

fn norm3(v: &[f64; 3]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// A random robot with 1–`max_joints` joints.
pub fn robot(rng: &mut SplitMix64, max_joints: usize) -> Robot {
    let mut gen = Gen {
        rng,
        params: Vec::new(),
    };
    let nj = 1 + gen.pick(max_joints);
    let mut links = Vec::new();
    for i in 0..=nj {
        let mass = if i == 0 || gen.chance(0.2) {
            0.0
        } else {
            gen.rng.uniform(0.1, 5.0)
        };
        let mass = gen.expr(mass);
        links.push(Link {
            name: format!("l{i}"),
            mass,
            com: gen.vec3(0.2, 0.5),
        });
    }
    // Joint i has child link i + 1 and a parent among the links before it (often the last).
    let mut joints: Vec<Joint> = Vec::new();
    let mut raw_axes: Vec<Axis> = Vec::new();
    let mut mimic: Vec<Option<(usize, f64, f64)>> = Vec::new();
    let mut coordinate_joints: Vec<usize> = Vec::new();
    for i in 0..nj {
        let parent = if gen.chance(0.6) { i } else { gen.pick(i + 1) };
        let kind = match gen.pick(4) {
            0 | 1 => JointKind::Revolute,
            2 => JointKind::Prismatic,
            _ => JointKind::Fixed,
        };
        let kind = if i == nj - 1 && coordinate_joints.is_empty() {
            JointKind::Revolute
        } else {
            kind
        };
        let previous = (parent > 0).then(|| raw_axes[parent - 1]);
        let (raw, named) = gen.axis(previous);
        let n = norm3(&raw);
        let axis = raw.map(|a| a / n);
        let m = (kind != JointKind::Fixed && !coordinate_joints.is_empty() && gen.chance(0.1))
            .then(|| {
                (
                    coordinate_joints[gen.pick(coordinate_joints.len())],
                    gen.rng.uniform(-2.0, 2.0),
                    gen.rng.uniform(-1.0, 1.0),
                )
            });
        if kind != JointKind::Fixed && m.is_none() {
            coordinate_joints.push(i);
        }
        mimic.push(m);
        raw_axes.push((raw, named));
        joints.push(Joint {
            name: format!("j{i}"),
            kind,
            parent,
            child: i + 1,
            axis: if kind == JointKind::Fixed {
                [0.0, 0.0, 1.0]
            } else {
                axis
            },
            xyz: gen.vec3(0.2, 1.0),
            rpy: gen.rpy(),
            motion: None,
        });
    }
    // Coordinates in a random order.
    let mut order = coordinate_joints.clone();
    for k in (1..order.len()).rev() {
        order.swap(k, gen.pick(k + 1));
    }
    let coord_of = |j: usize| {
        order
            .iter()
            .position(|&o| o == j)
            .expect("a coordinate joint")
    };
    for (i, j) in joints.iter_mut().enumerate() {
        j.motion = match (j.kind, mimic[i]) {
            (JointKind::Fixed, _) => None,
            (_, Some((src, multiplier, offset))) => Some(Motion {
                coord: coord_of(src),
                multiplier,
                offset,
            }),
            _ => Some(Motion {
                coord: coord_of(i),
                multiplier: 1.0,
                offset: 0.0,
            }),
        };
    }
    let nframes = gen.pick(4);
    let frames: Vec<Frame> = (0..nframes)
        .map(|k| Frame {
            name: format!("f{k}"),
            link: gen.pick(nj + 1),
            xyz: gen.vec3(0.1, 1.0),
            rpy: gen.rpy(),
        })
        .collect();
    let gravity = if gen.chance(0.5) {
        Expr::vec3([0.0, 0.0, -9.81])
    } else {
        [0, 1, 2].map(|_| {
            let v = gen.rng.uniform(-10.0, 10.0);
            gen.expr(v)
        })
    };
    let nf = nj + 1 + nframes;
    let mut wrenches: Vec<usize> = Vec::new();
    for _ in 0..gen.pick(3) {
        let f = gen.pick(nf);
        if !wrenches.contains(&f) {
            wrenches.push(f);
        }
    }
    let constraints = (0..gen.pick(3))
        .map(|k| {
            let a = gen.rng.uniform(-2.0, 2.0);
            let c = gen.rng.uniform(-2.0, 2.0);
            let f = gen.pick(nf);
            let axis = gen.pick(3) as u8;
            let p = gen.params.len();
            gen.params.push(gen.rng.uniform(-1.0, 1.0));
            let term = Expr::Mul(b(Expr::Num(a)), b(Expr::FramePos(f, axis)));
            let coord = Expr::Mul(b(Expr::Num(c)), b(Expr::Coord(gen.pick(order.len()))));
            Constraint {
                name: format!("c{k}"),
                expr: Expr::Sub(b(Expr::Add(b(term), b(coord))), b(Expr::Param(p))),
                unilateral: false,
                kind: ConstraintKind::Plain,
                friction: None,
            }
        })
        .collect();
    let params = gen.params;
    let n_frames = links.len() + frames.len();
    let model = Model {
        params: (0..params.len()).map(|k| format!("p{k}")).collect(),
        coords: order.iter().map(|&j| format!("j{j}")).collect(),
        limits: vec![Limits::UNBOUNDED; order.len()],
        links,
        joints,
        root: 0,
        floating: None,
        public_frames: (0..n_frames).collect(),
        frames,
        gravity,
        wrenches,
        constraints,
        springs: Vec::new(),
        report: Default::default(),
        form: Default::default(),
    };
    let has_mimic = mimic.iter().any(Option::is_some);
    let attributes = (!has_mimic).then(|| attributes(&model, &raw_axes));
    let (reference, urdf) = reference(&model, &params, &raw_axes, &mimic, rng_shuffle(gen.rng, nj));
    let v = |e: &[Expr; 3]| norm3(&e.clone().map(|x| value(&x, &params)));
    let length = 1.0
        + model.joints.iter().map(|j| v(&j.xyz)).sum::<f64>()
        + model.links.iter().map(|l| v(&l.com)).sum::<f64>()
        + model.frames.iter().map(|f| v(&f.xyz)).sum::<f64>();
    let multiplicity = 1.0 + mimic.iter().flatten().map(|m| m.1.abs()).sum::<f64>();
    Robot {
        model,
        params,
        attributes,
        urdf,
        reference,
        length,
        multiplicity,
    }
}

fn rng_shuffle(rng: &mut SplitMix64, n: usize) -> Vec<usize> {
    let mut p: Vec<usize> = (0..n).collect();
    for k in (1..n).rev() {
        p.swap(k, (rng.next_u64() % (k as u64 + 1)) as usize);
    }
    p
}

fn list(v: &[Expr; 3], m: &Model) -> String {
    format!(
        "[{}, {}, {}]",
        text(&v[0], m),
        text(&v[1], m),
        text(&v[2], m)
    )
}

fn attributes(m: &Model, raw_axes: &[Axis]) -> String {
    let mut s = format!("#[statics(gravity = {})]\n", list(&m.gravity, m));
    for l in &m.links {
        let _ = writeln!(
            s,
            "#[statics(link({}, mass = {}, com = {}))]",
            l.name,
            text(&l.mass, m),
            list(&l.com, m)
        );
    }
    for (j, (raw, named)) in m.joints.iter().zip(raw_axes) {
        let kind = match j.kind {
            JointKind::Revolute => "revolute",
            JointKind::Prismatic => "prismatic",
            JointKind::Fixed => "fixed",
        };
        let axis = match (j.kind, named) {
            (JointKind::Fixed, _) => String::new(),
            (_, Some((k, sign))) => format!(
                ", axis = {}{}",
                if *sign < 0.0 { "-" } else { "" },
                ["x", "y", "z"][*k]
            ),
            _ => format!(", axis = [{:?}, {:?}, {:?}]", raw[0], raw[1], raw[2]),
        };
        let (parent, child) = (&m.links[j.parent].name, &m.links[j.child].name);
        let _ = writeln!(
            s,
            "#[statics(joint({}, {kind}, parent = {parent}, child = {child}{axis}, xyz = {}, rpy = {}))]",
            j.name,
            list(&j.xyz, m),
            list(&j.rpy, m)
        );
    }
    for f in &m.frames {
        let _ = writeln!(
            s,
            "#[statics(frame({}, link = {}, xyz = {}, rpy = {}))]",
            f.name,
            m.links[f.link].name,
            list(&f.xyz, m),
            list(&f.rpy, m)
        );
    }
    let names = m.frame_names();
    if !m.wrenches.is_empty() {
        let w: Vec<&str> = m.wrenches.iter().map(|&f| names[f].as_str()).collect();
        let _ = writeln!(s, "#[statics(wrench({}))]", w.join(", "));
    }
    for c in &m.constraints {
        let _ = writeln!(
            s,
            "#[statics(constraint({} = {}))]",
            c.name,
            text(&c.expr, m)
        );
    }
    let fields: Vec<String> = m.params.iter().map(|p| format!("{p}: f64")).collect();
    let _ = write!(s, "struct Random {{ {} }}", fields.join(", "));
    s
}

fn f3(v: [f64; 3]) -> String {
    format!("{:?} {:?} {:?}", v[0], v[1], v[2])
}

/// The oracle's robot from its builder (joints in the shuffled order `perm`), checked against
/// the one parsed from the URDF text that is returned with it.
fn reference(
    m: &Model,
    params: &[f64],
    raw_axes: &[Axis],
    mimic: &[Option<(usize, f64, f64)>],
    perm: Vec<usize>,
) -> (RefRobot, String) {
    let v = |e: &[Expr; 3]| e.clone().map(|x| value(&x, params));
    let mut builder = RefRobot::builder("random").gravity(v(&m.gravity));
    let mut urdf = String::from("<?xml version=\"1.0\"?>\n<robot name=\"random\">\n");
    for l in &m.links {
        let (mass, com) = (value(&l.mass, params), v(&l.com));
        builder = builder.link(&l.name, mass, com);
        let _ = writeln!(
            urdf,
            "  <link name=\"{}\"><inertial><origin xyz=\"{}\" rpy=\"0 0 0\"/><mass value=\"{mass:?}\"/></inertial></link>",
            l.name,
            f3(com)
        );
    }
    for &i in &perm {
        let j = &m.joints[i];
        let ty = match j.kind {
            JointKind::Revolute => JointType::Revolute,
            JointKind::Prismatic => JointType::Prismatic,
            JointKind::Fixed => JointType::Fixed,
        };
        let (parent, child) = (&m.links[j.parent].name, &m.links[j.child].name);
        let origin = statics_reference::pose_xyz_rpy(v(&j.xyz), v(&j.rpy));
        let mut rj = RefJoint::new(&j.name, ty, parent, child, origin, raw_axes[i].0.into());
        let type_name = match j.kind {
            JointKind::Revolute if i % 2 == 0 => "continuous",
            JointKind::Revolute => "revolute",
            JointKind::Prismatic => "prismatic",
            JointKind::Fixed => "fixed",
        };
        let _ = write!(
            urdf,
            "  <joint name=\"{}\" type=\"{type_name}\"><parent link=\"{parent}\"/><child link=\"{child}\"/><origin xyz=\"{}\" rpy=\"{}\"/><axis xyz=\"{}\"/>",
            j.name,
            f3(v(&j.xyz)),
            f3(v(&j.rpy)),
            f3(raw_axes[i].0)
        );
        if let Some((src, k, o)) = mimic[i] {
            rj = rj.with_mimic(&format!("j{src}"), k, o);
            let _ = write!(
                urdf,
                "<mimic joint=\"j{src}\" multiplier=\"{k:?}\" offset=\"{o:?}\"/>"
            );
        }
        urdf.push_str("</joint>\n");
        builder = builder.joint(rj);
    }
    for f in &m.frames {
        let parent = &m.links[f.link].name;
        builder = builder.frame(&f.name, parent, v(&f.xyz), v(&f.rpy));
        let _ = writeln!(
            urdf,
            "  <link name=\"{0}\"/><joint name=\"{0}_joint\" type=\"fixed\"><parent link=\"{parent}\"/><child link=\"{0}\"/><origin xyz=\"{1}\" rpy=\"{2}\"/></joint>",
            f.name,
            f3(v(&f.xyz)),
            f3(v(&f.rpy))
        );
    }
    urdf.push_str("</robot>\n");
    let robot = builder.build().unwrap_or_else(|e| panic!("builder: {e}"));
    (robot, urdf)
}
