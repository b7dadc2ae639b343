//! The generated methods, each described once: name, arguments, output type, doc line and the
//! expressions it returns. The inherent impl, the `ConstrainedStatics` trait impl and the
//! placeholder impl written after an error are all rendered from [`METHODS`]; a new quantity
//! is one entry here (and, when the trait should offer it, one method in the runtime's trait).

use crate::statics::Symbolic;
use crate::sym::Id;
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

/// An argument after `&self`, in the order a method takes them.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Arg {
    /// `f: FrameId<Self>`.
    Frame,
    /// `q: &SVector<T, N>`.
    Q,
    /// `wrenches: &[Wrench<T>; W]`.
    Wrenches,
    /// `lambda: &SVector<T, K>`.
    Lambda,
    /// `base: &Isometry3<T>`, the pose of a floating base.
    Base,
}

/// A dimension of an output.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Dim {
    /// The number of joint coordinates.
    N,
    /// The number of constraint rows.
    K,
    /// The number of inertial parameters (4 per link).
    P,
    /// The number of base parameters.
    B,
    /// The number of generalized velocities of a floating base, `6 + N`.
    V,
    /// A fixed number.
    Fixed(usize),
}

/// What a method returns.
#[derive(Clone, Copy)]
pub enum Output {
    Scalar,
    /// `SVector<T, d>`.
    Vector(Dim),
    /// `SMatrix<T, rows, cols>`.
    Matrix(Dim, Dim),
    /// `Vector3<T>`.
    Vector3,
    /// `Matrix3<T>`.
    Matrix3,
    /// `Evaluation<T, N, K, W>`.
    Evaluation,
}

/// The part of a frame's pose or motion a frame method returns.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum FramePart {
    Position,
    Rotation,
    Jacobian,
}

/// How a method's body is made.
#[derive(Clone, Copy)]
pub enum Value {
    /// One block computing these expressions (row-major for a matrix), shaped as the output.
    Expressions(fn(&Symbolic) -> Vec<Id>),
    /// Several quantities from one block (`evaluate`).
    Evaluation,
    /// A `match` on the frame, calling that frame's own function.
    Frame(FramePart),
    /// The same for the world pose and `6 × (6 + n)` Jacobian of a floating base's frame.
    FloatingFrame(FramePart),
}

/// One generated method.
pub struct Method {
    pub name: &'static str,
    /// The doc line of the inherent method.
    pub doc: &'static str,
    pub args: &'static [Arg],
    pub output: Output,
    pub value: Value,
    /// Whether the `ConstrainedStatics` trait has the method (the regressors' sizes are not
    /// among the trait's parameters, so they are inherent only).
    pub in_trait: bool,
}

impl Method {
    /// Whether the method reads the multipliers.
    pub fn reads_multipliers(&self) -> bool {
        self.args.contains(&Arg::Lambda)
    }

    /// Whether the method reads the wrenches.
    pub fn reads_wrenches(&self) -> bool {
        self.args.contains(&Arg::Wrenches)
    }

    /// Whether the method reads a floating base's pose.
    pub fn reads_base(&self) -> bool {
        self.args.contains(&Arg::Base)
    }
}

use Arg::{Base, Frame, Lambda, Wrenches, Q};
use Dim::{Fixed, B, K, N, P, V};

/// Every generated method, in the order the impls list them.
pub const METHODS: [Method; 27] = [
    Method {
        name: "potential",
        doc: "Potential energy `V(q)` (the links' weight and the springs), joules.",
        args: &[Q],
        output: Output::Scalar,
        value: Value::Expressions(|s| vec![s.potential]),
        in_trait: true,
    },
    Method {
        name: "gravity_torque",
        doc: "Gravity torque `g(q) = ∂V/∂q` (weight and springs): the torque that holds the robot still.",
        args: &[Q],
        output: Output::Vector(N),
        value: Value::Expressions(|s| s.gravity_torque.clone()),
        in_trait: true,
    },
    Method {
        name: "gravity_stiffness",
        doc: "Gravity stiffness `∂g/∂q = ∇²V` (weight and springs).",
        args: &[Q],
        output: Output::Matrix(N, N),
        value: Value::Expressions(|s| s.gravity_stiffness.concat()),
        in_trait: true,
    },
    Method {
        name: "weight_potential",
        doc: "The part of `V(q)` due to the links' weight, joules.",
        args: &[Q],
        output: Output::Scalar,
        value: Value::Expressions(|s| vec![s.weight_potential]),
        in_trait: true,
    },
    Method {
        name: "weight_torque",
        doc: "The part of `g(q)` due to the links' weight: `∂V_weight/∂q`.",
        args: &[Q],
        output: Output::Vector(N),
        value: Value::Expressions(|s| s.weight_torque.clone()),
        in_trait: true,
    },
    Method {
        name: "spring_potential",
        doc: "The part of `V(q)` stored in the springs, joules (0 without springs).",
        args: &[Q],
        output: Output::Scalar,
        value: Value::Expressions(|s| vec![s.spring_potential]),
        in_trait: true,
    },
    Method {
        name: "spring_torque",
        doc: "The part of `g(q)` due to the springs: `∂V_springs/∂q` (the torque that holds them stretched).",
        args: &[Q],
        output: Output::Vector(N),
        value: Value::Expressions(|s| s.spring_torque.clone()),
        in_trait: true,
    },
    Method {
        name: "spring_stiffness",
        doc: "The part of `∂g/∂q` due to the springs: `∇²V_springs`.",
        args: &[Q],
        output: Output::Matrix(N, N),
        value: Value::Expressions(|s| s.spring_stiffness.concat()),
        in_trait: true,
    },
    Method {
        name: "frame_position",
        doc: "Origin of frame `f` in world coordinates.",
        args: &[Frame, Q],
        output: Output::Vector3,
        value: Value::Frame(FramePart::Position),
        in_trait: true,
    },
    Method {
        name: "frame_rotation",
        doc: "Orientation of frame `f` (columns are its axes in world coordinates).",
        args: &[Frame, Q],
        output: Output::Matrix3,
        value: Value::Frame(FramePart::Rotation),
        in_trait: true,
    },
    Method {
        name: "frame_jacobian",
        doc: "Geometric Jacobian of frame `f`: rows 0–2 linear, rows 3–5 angular velocity, world axes.",
        args: &[Frame, Q],
        output: Output::Matrix(Fixed(6), N),
        value: Value::Frame(FramePart::Jacobian),
        in_trait: true,
    },
    Method {
        name: "constraints",
        doc: "Constraint values `φ(q)`.",
        args: &[Q],
        output: Output::Vector(K),
        value: Value::Expressions(|s| s.constraints.clone()),
        in_trait: true,
    },
    Method {
        name: "contact_normals",
        doc: "Outward unit normal of each contact row (columns; zero for other rows).",
        args: &[Q],
        output: Output::Matrix(Fixed(3), K),
        value: Value::Expressions(|s| {
            (0..3)
                .flat_map(|r| s.contact_normals.iter().map(move |n| n[r]))
                .collect()
        }),
        in_trait: true,
    },
    Method {
        name: "constraint_jacobian",
        doc: "Constraint Jacobian `J_φ = ∂φ/∂q`.",
        args: &[Q],
        output: Output::Matrix(K, N),
        value: Value::Expressions(|s| s.constraint_jacobian.concat()),
        in_trait: true,
    },
    Method {
        name: "constraint_curvature",
        doc: "`Σᵢ λᵢ ∇²φᵢ`.",
        args: &[Q, Lambda],
        output: Output::Matrix(N, N),
        value: Value::Expressions(|s| s.constraint_curvature.concat()),
        in_trait: true,
    },
    Method {
        name: "wrench_torque",
        doc: "`Σᵢ Jᵢᵀ wᵢ` over the declared wrench sites (wrenches exerted by the robot).",
        args: &[Q, Wrenches],
        output: Output::Vector(N),
        value: Value::Expressions(|s| s.wrench_torque.clone()),
        in_trait: true,
    },
    Method {
        name: "wrench_stiffness",
        doc: "`∂(Σᵢ Jᵢᵀ wᵢ)/∂q` for wrenches fixed in world axes.",
        args: &[Q, Wrenches],
        output: Output::Matrix(N, N),
        value: Value::Expressions(|s| s.wrench_stiffness.concat()),
        in_trait: true,
    },
    Method {
        name: "evaluate",
        doc: "Potential, gravity torque, constraints, constraint Jacobian, wrench-site
              Jacobians and actuator torque at one `q`, in one pass sharing trigonometry and
              common subexpressions (cheaper than the calls one by one).",
        args: &[Q, Wrenches, Lambda],
        output: Output::Evaluation,
        value: Value::Evaluation,
        in_trait: true,
    },
    Method {
        name: "actuator_torque",
        doc: "Required actuator torques `τ_a = g(q) + Σᵢ Jᵢᵀ wᵢ + J_φᵀ λ` (wrenches exerted by the robot).",
        args: &[Q, Wrenches, Lambda],
        output: Output::Vector(N),
        value: Value::Expressions(|s| s.actuator_torque.clone()),
        in_trait: true,
    },
    Method {
        name: "total_mass",
        doc: "The robot's total mass `M = Σ mᵢ` (the base link's included).",
        args: &[],
        output: Output::Scalar,
        value: Value::Expressions(|s| vec![s.total_mass]),
        in_trait: false,
    },
    Method {
        name: "center_of_mass",
        doc: "The whole robot's centre of mass `c(q) = Σ mᵢ cᵢ(q) / M` in world coordinates (NaN for a robot\nwith no mass); `V_weight = −M gᵀc`.",
        args: &[Q],
        output: Output::Vector3,
        value: Value::Expressions(|s| s.center_of_mass.clone()),
        in_trait: false,
    },
    Method {
        name: "center_of_mass_jacobian",
        doc: "The Jacobian `∂c/∂q` (3 × n, world axes) of the centre of mass: `g_weight = −M J_cᵀ g`.",
        args: &[Q],
        output: Output::Matrix(Fixed(3), N),
        value: Value::Expressions(|s| s.center_of_mass_jacobian.concat()),
        in_trait: false,
    },
    Method {
        name: "inertial_parameters",
        doc: "The inertial parameters `π` of the robot's links, `(m, m·cx, m·cy, m·cz)` per link in its\nown frame, in the order of `INERTIAL_PARAMETERS` (with `gravity_regressor`, `g_weight = Y(q) π`).",
        args: &[],
        output: Output::Vector(P),
        value: Value::Expressions(|s| s.inertial.clone()),
        in_trait: false,
    },
    Method {
        name: "potential_regressor",
        doc: "The potential regressor `y(q)`: `V_weight = y(q) · π` for every `π`.",
        args: &[Q],
        output: Output::Matrix(Fixed(1), P),
        value: Value::Expressions(|s| s.regressor.potential.clone()),
        in_trait: false,
    },
    Method {
        name: "gravity_regressor",
        doc: "The gravity regressor `Y(q) = ∂y/∂q`: `g_weight(q) = Y(q) π` for every `π`.",
        args: &[Q],
        output: Output::Matrix(N, P),
        value: Value::Expressions(|s| s.regressor.gravity.concat()),
        in_trait: false,
    },
    Method {
        name: "base_regressor",
        doc: "The base regressor `Y_b(q)`, the columns `BASE_PARAMETERS` of `Y(q)`: `Y(q) π = Y_b(q) (M π)`\nwith `M = base_parameter_map()`.",
        args: &[Q],
        output: Output::Matrix(N, B),
        value: Value::Expressions(|s| {
            let r = &s.regressor;
            r.gravity
                .iter()
                .flat_map(|row| r.base.iter().map(|&c| row[c]))
                .collect()
        }),
        in_trait: false,
    },
    Method {
        name: "contact_friction",
        doc: "The Coulomb friction coefficient `μ` of each contact row declared with `friction = μ` (0 for\nother rows): with `FRICTION_FRAMES` and `contact_normals`, the robot's friction contacts.",
        args: &[],
        output: Output::Vector(K),
        value: Value::Expressions(|s| s.friction.clone()),
        in_trait: false,
    },
];

/// The quantities of a floating base with its six base rows or columns first (generated, and
/// in the `FloatingBase` trait, only for a robot whose base floats). The base pose is
/// `base: &Isometry3<T>` (world ← base link); velocities are `ν = [v_b; ω_b; q̇]`, the base
/// twist in base axes.
pub const FLOATING_METHODS: [Method; 12] = [
    Method {
        name: "floating_potential",
        doc: "Potential energy `V(X_b, q)` with the base at pose `base` (world ← base link), joules.",
        args: &[Base, Q],
        output: Output::Scalar,
        value: Value::Expressions(|s| floating(s, |f| vec![f.potential])),
        in_trait: true,
    },
    Method {
        name: "floating_gravity_torque",
        doc: "Gravity torque `g = ∂V/∂ν` of the floating robot, `6 + n` rows: the force (rows 0–2) and the
moment about the base origin (rows 3–5) the supports must supply, in base axes, then the
joints' holding torques.",
        args: &[Base, Q],
        output: Output::Vector(V),
        value: Value::Expressions(|s| floating(s, |f| f.gravity_torque.clone())),
        in_trait: true,
    },
    Method {
        name: "floating_frame_position",
        doc: "Origin of frame `f` in world coordinates, the base at pose `base`.",
        args: &[Frame, Base, Q],
        output: Output::Vector3,
        value: Value::FloatingFrame(FramePart::Position),
        in_trait: true,
    },
    Method {
        name: "floating_frame_rotation",
        doc: "Orientation of frame `f` (columns are its axes in world coordinates), the base at pose `base`.",
        args: &[Frame, Base, Q],
        output: Output::Matrix3,
        value: Value::FloatingFrame(FramePart::Rotation),
        in_trait: true,
    },
    Method {
        name: "floating_frame_jacobian",
        doc: "Geometric Jacobian of frame `f`, `6 × (6 + n)`: rows 0–2 linear, rows 3–5 angular velocity, world
axes; columns the base twist `(v_b, ω_b)` in base axes, then the joints.",
        args: &[Frame, Base, Q],
        output: Output::Matrix(Fixed(6), V),
        value: Value::FloatingFrame(FramePart::Jacobian),
        in_trait: true,
    },
    Method {
        name: "floating_center_of_mass",
        doc: "The whole robot's centre of mass in world coordinates, the base at pose `base`.",
        args: &[Base, Q],
        output: Output::Vector3,
        value: Value::Expressions(|s| floating(s, |f| f.center_of_mass.clone())),
        in_trait: true,
    },
    Method {
        name: "floating_center_of_mass_jacobian",
        doc: "The Jacobian of the centre of mass, `3 × (6 + n)`, world axes, columns as `ν`.",
        args: &[Base, Q],
        output: Output::Matrix(Fixed(3), V),
        value: Value::Expressions(|s| floating(s, |f| f.center_of_mass_jacobian.concat())),
        in_trait: true,
    },
    Method {
        name: "floating_constraints",
        doc: "Constraint values `φ(X_b, q)` (contacts with the world read the base pose).",
        args: &[Base, Q],
        output: Output::Vector(K),
        value: Value::Expressions(|s| floating(s, |f| f.constraints.clone())),
        in_trait: true,
    },
    Method {
        name: "floating_contact_normals",
        doc: "Outward unit normal of each contact row in world axes (columns; zero for other rows).",
        args: &[Base, Q],
        output: Output::Matrix(Fixed(3), K),
        value: Value::Expressions(|s| {
            floating(s, |f| {
                (0..3)
                    .flat_map(|r| f.contact_normals.iter().map(move |n| n[r]))
                    .collect()
            })
        }),
        in_trait: true,
    },
    Method {
        name: "floating_constraint_jacobian",
        doc: "Constraint Jacobian `J_φ = ∂φ/∂ν`, `K × (6 + n)`.",
        args: &[Base, Q],
        output: Output::Matrix(K, V),
        value: Value::Expressions(|s| floating(s, |f| f.constraint_jacobian.concat())),
        in_trait: true,
    },
    Method {
        name: "floating_wrench_torque",
        doc: "`Σᵢ Jᵢᵀ wᵢ` over the declared wrench sites (wrenches exerted by the robot, world axes), `6 + n` rows.",
        args: &[Base, Q, Wrenches],
        output: Output::Vector(V),
        value: Value::Expressions(|s| floating(s, |f| f.wrench_torque.clone())),
        in_trait: true,
    },
    Method {
        name: "floating_actuator_torque",
        doc: "`τ = g + Σᵢ Jᵢᵀ wᵢ + J_φᵀ λ`, `6 + n` rows: rows 0–5 are what the contacts and wrenches leave
unbalanced at the base (zero in equilibrium: the base has no actuator), then the joint torques.",
        args: &[Base, Q, Wrenches, Lambda],
        output: Output::Vector(V),
        value: Value::Expressions(|s| floating(s, |f| f.actuator_torque.clone())),
        in_trait: true,
    },
];

/// A floating-base quantity's expressions (none for a fixed base, whose code never asks).
fn floating(s: &Symbolic, f: impl Fn(&crate::statics::FloatingSym) -> Vec<Id>) -> Vec<Id> {
    s.floating.as_ref().map(f).unwrap_or_default()
}

/// How the types of a signature are written: the path of the facade's private module, the
/// scalar, and the three dimensions (numbers, or the dummy's const parameters).
pub struct Types {
    /// `__cs`, or the facade's `::constrained_statics::__private` outside the generated block.
    pub private: TokenStream,
    pub scalar: TokenStream,
    pub n: TokenStream,
    pub k: TokenStream,
    pub w: TokenStream,
    /// The numbers of inertial and of base parameters.
    pub p: TokenStream,
    pub b: TokenStream,
    /// `6 + N` (a floating base's velocities).
    pub v: TokenStream,
}

impl Types {
    fn dim(&self, d: Dim) -> TokenStream {
        match d {
            Dim::N => self.n.clone(),
            Dim::K => self.k.clone(),
            Dim::P => self.p.clone(),
            Dim::B => self.b.clone(),
            Dim::V => self.v.clone(),
            Dim::Fixed(v) => {
                let v = Literal::usize_unsuffixed(v);
                quote!(#v)
            }
        }
    }

    /// The output type.
    pub fn output(&self, o: Output) -> TokenStream {
        let (p, t) = (&self.private, &self.scalar);
        match o {
            Output::Scalar => quote!(#t),
            Output::Vector(d) => {
                let d = self.dim(d);
                quote!(#p::nalgebra::SVector<#t, #d>)
            }
            Output::Matrix(r, c) => {
                let (r, c) = (self.dim(r), self.dim(c));
                quote!(#p::nalgebra::SMatrix<#t, #r, #c>)
            }
            Output::Vector3 => quote!(#p::nalgebra::Vector3<#t>),
            Output::Matrix3 => quote!(#p::nalgebra::Matrix3<#t>),
            Output::Evaluation => {
                let (n, k, w) = (&self.n, &self.k, &self.w);
                quote!(#p::Evaluation<#t, #n, #k, #w>)
            }
        }
    }

    /// `name: Type` of an argument.
    pub fn arg(&self, a: Arg) -> TokenStream {
        let (p, t, n, k, w) = (&self.private, &self.scalar, &self.n, &self.k, &self.w);
        match a {
            Arg::Frame => quote!(f: #p::FrameId<Self>),
            Arg::Q => quote!(q: &#p::nalgebra::SVector<#t, #n>),
            Arg::Wrenches => quote!(wrenches: &[#p::Wrench<#t>; #w]),
            Arg::Lambda => quote!(lambda: &#p::nalgebra::SVector<#t, #k>),
            Arg::Base => quote!(base: &#p::nalgebra::Isometry3<#t>),
        }
    }

    /// `(&self, args) -> Output` of `m`.
    pub fn signature(&self, m: &Method) -> TokenStream {
        let args = m.args.iter().map(|&a| self.arg(a));
        let out = self.output(m.output);
        quote!((&self, #(#args),*) -> #out)
    }
}

/// The name of an argument, as the trait impl forwards it.
fn arg_name(a: Arg) -> TokenStream {
    match a {
        Arg::Frame => quote!(f),
        Arg::Q => quote!(q),
        Arg::Wrenches => quote!(wrenches),
        Arg::Lambda => quote!(lambda),
        Arg::Base => quote!(base),
    }
}

/// The doc attributes `///` writes for `text`, one per line (a raw string with one leading
/// space; the lines' indentation in the table is dropped).
pub fn doc(text: &str) -> TokenStream {
    let lines = text.split('\n').map(|line| {
        let lit: Literal = format!("r\" {}\"", line.trim_start())
            .parse()
            .unwrap_or_else(|_| Literal::string(line));
        quote!(#[doc = #lit])
    });
    quote!(#(#lines)*)
}

/// The inherent method `m` with its body, wrapped by [`widest`].
pub fn inherent(
    m: &Method,
    types: &Types,
    generics: &TokenStream,
    body: &TokenStream,
) -> TokenStream {
    let name = format_ident!("{}", m.name);
    let doc = doc(m.doc);
    let sig = types.signature(m);
    // The frame methods only match on the frame: the frame's own function is wrapped.
    let body = match m.value {
        Value::Frame(_) | Value::FloatingFrame(_) => body.clone(),
        Value::Expressions(_) | Value::Evaluation => widest(&types.scalar, body),
    };
    quote! {
        #doc
        #[inline]
        pub fn #name #generics #sig { #body }
    }
}

/// `body` as the closure the runtime runs as it is, or, for a lane scalar whose registers can be
/// widened at run time, compiled a second time for them (`Real::in_widest_registers`).
/// `inline(always)` in release builds, so that either copy is the whole function, with no call
/// to the closure; not in debug builds, where inlining the body through the wrappers made
/// `tests/random_robots.rs` compile 40% longer.
pub fn widest(t: &impl quote::ToTokens, body: &TokenStream) -> TokenStream {
    quote! {
        #t::in_widest_registers(
            #[cfg_attr(not(debug_assertions), inline(always))]
            move || { #body }
        )
    }
}

/// The trait method `m`, forwarding to the inherent one of `path`.
pub fn forward(m: &Method, types: &Types, path: &TokenStream) -> TokenStream {
    let name = format_ident!("{}", m.name);
    let sig = types.signature(m);
    let args = m.args.iter().map(|&a| arg_name(a));
    quote! {
        #[inline]
        fn #name #sig { #path::#name(self, #(#args),*) }
    }
}

/// The const generics a placeholder method needs: `N`, and `K`, `W` when its signature
/// mentions them.
pub fn dummy_generics(m: &Method, private: &TokenStream) -> TokenStream {
    let k = m.args.contains(&Arg::Lambda)
        || match m.output {
            Output::Vector(d) => d == Dim::K,
            Output::Matrix(r, c) => r == Dim::K || c == Dim::K,
            Output::Evaluation => true,
            Output::Scalar | Output::Vector3 | Output::Matrix3 => false,
        };
    let w = m.args.contains(&Arg::Wrenches) || matches!(m.output, Output::Evaluation);
    let k = k.then(|| quote!(, const __K: usize));
    let w = w.then(|| quote!(, const __W: usize));
    quote!(<__T: #private::Real, const __N: usize #k #w>)
}
