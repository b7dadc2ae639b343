//! # constrained-statics
//!
//! Closed-form, allocation-free static equilibrium of robots, computed symbolically at compile
//! time. Describe a robot on a struct whose named `f64` fields are its parameters, derive
//! [`ConstrainedStatics`], and call exact functions the macro wrote for it.
//!
//! ```
//! use constrained_statics::{ConstrainedStatics, Wrench};
//! use constrained_statics::nalgebra::{SVector, Vector2, Vector3};
//!
//! /// The planar 2R arm of the lesson, pressing its tip on the wall `x = x0`.
//! #[derive(ConstrainedStatics)]
//! #[statics(gravity = [0.0, -g, 0.0])]
//! #[statics(link(base), link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]),
//!           link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0]))]
//! #[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
//! #[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
//! #[statics(frame(ee, link = fore, xyz = [l2, 0.0, 0.0]), wrench(ee))]
//! #[statics(constraint(wall = ee.x - x0))]
//! struct Planar2R { l1: f64, l2: f64, m1: f64, m2: f64, g: f64, x0: f64 }
//!
//! let arm = Planar2R { l1: 1.0, l2: 0.7, m1: 2.0, m2: 1.0, g: 9.81, x0: 0.0 };
//! let q = Vector2::new(40f64.to_radians(), 30f64.to_radians());
//! let push = Wrench::force(Vector3::new(0.0, -20.0, 0.0)); // exerted by the robot
//! let tau = arm.actuator_torque(&q, &[push], &SVector::from([50.0]));
//! assert!((tau[0] - (-68.93367494466963)).abs() < 1e-12);
//! assert!((tau[1] - (-36.50319757195747)).abs() < 1e-12);
//! ```
//!
//! ## Conventions
//!
//! | quantity | convention |
//! |---|---|
//! | equilibrium | `τ_a = g(q) + Σ Jᵢᵀ wᵢ + J_φᵀ λ` |
//! | wrench `w = [f; m]` | **exerted by the robot** on its environment, at a frame origin, world axes; use [`Wrench::applied_to_robot`] for loads applied to it |
//! | multiplier `λ` | the generalized reaction along `∇φ`: `J_φᵀ λ` is the torque the actuators supply against the constraint |
//! | frame Jacobian | `6 × n`, rows 0–2 linear velocity of the origin, rows 3–5 angular velocity, world axes |
//! | joint order | declaration order of the non-fixed joints (`JOINT_NAMES`); from URDF, depth-first from the root; from MJCF, MuJoCo's order (its `qpos`) |
//! | rotations | `rpy = [r, p, y]` means `R = Rz(y)·Ry(p)·Rx(r)` (URDF) |
//! | potential | `V(q) = V_weight(q) + V_springs(q)`; `g = ∂V/∂q` (`gravity_torque`) and `∇²V` (`gravity_stiffness`) include the springs; `weight_*` and `spring_*` give each part |
//! | spring torque | `spring_torque = ∂V_springs/∂q`: what the actuators supply to hold the springs stretched (the springs push the other way) |
//! | inertial parameters `π` | per link `(m, m·cx, m·cy, m·cz)`, the first moments in the link's own frame (after fixed-joint merging), in `INERTIAL_PARAMETERS` order; `g_weight(q) = Y(q) π` (`gravity_regressor`), `V_weight = y(q)·π` |
//! | base parameters | `π_b = M π` (`base_parameter_map()`), `Y π = Y_b π_b` (`base_regressor`). The derive picks the columns of `Y` in order, keeping each that is independent of the kept ones on `Y` sampled at 8 seeded configurations with generic parameter values (Gram–Schmidt, relative tolerance 1e-8): deterministic, the same on every machine. `M` depends on the lengths, so it is computed for the struct at run time |
//! | units | SI: metres, radians, kilograms, newtons, newton-metres |
//!
//! ## Attribute grammar
//!
//! All settings live in `#[statics(...)]` attributes on the struct (any number of them, each a
//! comma-separated list of items; on a field one is an error):
//!
//! | item | meaning |
//! |---|---|
//! | `gravity = [gx, gy, gz]` | gravity acceleration vector (default `[0, 0, -9.81]`) |
//! | `link(NAME, mass = e, com = [x, y, z])` | a rigid body; massless and with the COM at its origin by default. **The first link declared is the base, fixed to the world** (`MODEL_REPORT` names it); the joints hang every other link from it, and a tree whose root is another link (as from swapping `parent` and `child`) is a compile error |
//! | `joint(NAME, revolute \| prismatic \| fixed, parent = LINK, child = LINK, axis = z, xyz = [..], rpy = [..])` | a joint; its name is its coordinate, and `parent` is the link nearer the base. `axis` is `x`, `y`, `z`, `-x`, `-y`, `-z` or a constant vector (normalised) |
//! | `joint(..., limits = [lower, upper], effort = e, velocity = v)` | the coordinate's [`JointLimits`] in `JOINT_LIMITS` (numbers; each absent one is infinite) |
//! | `frame(NAME, link = LINK, xyz = [..], rpy = [..])` | a frame rigidly attached to a link (tool tip, contact point) |
//! | `frames = [A, B, ...]` | only these frames (and the wrench sites and friction contacts' frames) get frame functions (`FRAME_NAMES`, `frame()`, poses, Jacobians): less code and a faster build for a long chain. Constraints and springs may still name any frame |
//! | `form = recursive` / `form = straight` | how `gravity_torque` and a fixed base's frame functions are written: loops over `const` tables of the robot's numbers ([`recursive`], small code whatever the size) or straight-line code (fastest while it fits the instruction cache). Without it the derive chooses per function from the operations of both forms: a loop when it needs at most 0.6 of the straight-line operations (a dense chain's `g`), or fewer when the straight-line body would exceed 4 000 (a dense 32-joint chain's Jacobians); real arms like the Panda keep straight-line code. `recursive` needs numbers: a mass, an origin or gravity read from a field, or a spring, is a compile error |
//! | `wrench(FRAME)` | a wrench site: `actuator_torque` takes one [`Wrench`] per site, in declaration order |
//! | `constraint(NAME = e)` | a holonomic constraint row `φ = e`. It must name a joint coordinate or a coordinate of a frame that a joint moves: a row of parameters and numbers only, or of frames fixed to the base, constrains nothing (its Jacobian row would be zero) and is a compile error, as is a contact, closure or distance whose frames no joint moves. (Only names count: `q1 - q1` is accepted.) |
//! | `contact(NAME, frame = F, plane = [nx, ny, nz], offset = d)` | a unilateral contact of frame `F`'s origin with the plane `n̂·x = d` (`n̂` points to the robot's side): `φ` is the penetration depth, `λ ≥ 0` pushes |
//! | `contact(NAME, frame = F, sphere = [cx, cy, cz], radius = r)`, `cylinder = [ax, ay, az], through = [..], radius = r` | the same on a sphere or an infinite cylinder, from outside, or from inside with `inside` |
//! | `contact(NAME, frame = F, surface = ψ)` | the same on the surface `ψ(x, y, z) = 0`, `ψ > 0` on the robot's side (`φ = −ψ/‖∇ψ‖`, derived symbolically) |
//! | `contact(..., bilateral)` | a contact that may pull as well as push (not listed in `UNILATERAL`) |
//! | `contact(..., friction = μ)` | Coulomb friction (`‖f_t‖ ≤ μ f_n`; `μ ≥ 0`, a number or an expression of fields) on a unilateral contact: `contact_friction()` gives `μ` per row, `FRICTION_FRAMES` the touching frame, `contact_normals` the normal, which build the [`contact::PointContact`]s of the run-time force distribution |
//! | `closure(NAME, frames = [A, B], axes = [x, y, z], align = [x, y, z])` | a loop closure: rows `NAME_x`, ... for `p_A = p_B` along the listed world axes (all three by default) and `NAME_rx`, ... aligning the orientations about them |
//! | `distance(NAME, frames = [A, B], length = d)` | a rod between two frames: `φ = ‖p_A − p_B‖ − d` |
//! | `coupling(NAME, joint = J, source = I, ratio = a, offset = b)` | a gear or linkage: `φ = q_J − (a·q_I + b)` (`ratio` 1, `offset` 0 by default) |
//! | `spring(NAME, joint = J, stiffness = k, rest = θ0)` | a torsion (revolute) or linear (prismatic) spring on joint `J`: `V = ½ k (θ − θ0)²`, `θ` the joint's value (a mimic joint's `a·q + b`) |
//! | `spring(NAME, between = [A, B], stiffness = k, rest_length = L0)` | a spring between two frame origins: `V = ½ k (‖p_A − p_B‖ − L0)²`; with the literal `rest_length = 0.0` a zero-length spring, `V = ½ k ‖p_A − p_B‖²` (no square root: smooth where the frames meet) |
//! | `spring(NAME, between = [A, B], force = F)` | a constant-force (gas) spring: `V = F ‖p_A − p_B‖`; `F > 0` pulls the frames together, `F < 0` pushes them apart. Its gradient is undefined where the frames meet (so is that of a spring with `L0 > 0`) |
//! | `base = floating` | the root link is free: the robot also implements [`FloatingBase`], whose `floating_*` functions take the base pose (see [Floating base](#floating-base)); works with `urdf = ...` too (`base = fixed` is the default) |
//! | `joint(NAME, floating, child = ROOT)` | the same, naming the joint; `ROOT` must be the first link declared, and the joint has no parent, axis, origin or limits |
//! | `crate = "path"` | where the facade is when it is renamed in `Cargo.toml` (`crate = "statics"`) |
//!
//! Every value is an expression of struct fields and numbers, with `+ - * /`, `sin`, `cos`,
//! `sqrt` and `powi(e, n)`, and the constants of `f64::consts` (`PI`, `TAU`, `E`,
//! `FRAC_PI_2`, …), bare or with their path (`std::f64::consts::PI`, `core::f64::consts::PI`,
//! `f64::consts::PI`; a field or joint of the same name takes precedence over a bare one).
//! Fields are named bare (`m`, not `self.m`). Constraints may also use joint coordinates and
//! the world coordinates of frame origins, `ee.x`, `ee.y`, `ee.z`; a frame's orientation has
//! no coordinate, it is held by aligning two frames, `closure(NAME, frames = [ee, target],
//! axes = [], align = [z])`. Springs may be added to a robot read
//! from a URDF file (naming its joints and links), and their parameters may be struct fields
//! (stiffness `≥ 0` and rest length `≥ 0` are checked when they are numbers).
//!
//! ### Frames and offsets
//!
//! `xyz` and `rpy` are optional everywhere (zero by default), as are `mass` and `com`. A
//! link's frame sits at the joint that carries it: the child link's frame is the parent's
//! frame moved by the joint's `xyz`, turned by its `rpy`, then by the joint's motion about
//! (or along) its `axis`, given in that frame. A link's `com` and its frames' `xyz` are in
//! the link's frame.
//!
//! ### Contacts: what `φ` is and which way `λ` pushes
//!
//! A contact row is the penetration depth of the frame's origin `p` along the unit normal
//! `n̂`, which points to the robot's side, and `contact_normals(q)` returns that `n̂`:
//!
//! | surface | `φ` | `n̂` |
//! |---|---|---|
//! | `plane = n, offset = d` | `d − n̂·p` (`n̂ = n/‖n‖`) | `n̂` |
//! | `sphere = c, radius = r` | `r − ‖p − c‖` (from outside); `‖p − c‖ − r` (`inside`) | `(p − c)/‖p − c‖`; its opposite inside |
//! | `cylinder = a, through = o, radius = r` | the same with `p − c` replaced by the part of `p − o` across the axis `a` | likewise |
//! | `surface = ψ` | `−ψ/‖∇ψ‖` | `∇ψ/‖∇ψ‖` |
//!
//! So `J_φ = −n̂ᵀ J_p` and, in `τ_a = g + Σ Jᵀw + J_φᵀλ`, a multiplier `λ ≥ 0` is the push of
//! the surface on the robot, in newtons, along `+n̂` (the robot presses on the surface with
//! `−λ n̂`). A floor and a wall side by side, on a foot moved by two sliders:
//!
//! ```
//! use constrained_statics::ConstrainedStatics;
//! use constrained_statics::nalgebra::{Vector2, SVector};
//!
//! #[derive(ConstrainedStatics)]
//! #[statics(gravity = [0.0, 0.0, -9.81])]
//! #[statics(link(ground), link(carriage), link(foot, mass = 2.0))]
//! #[statics(joint(x, prismatic, parent = ground, child = carriage, axis = x))]
//! #[statics(joint(z, prismatic, parent = carriage, child = foot, axis = z))]
//! #[statics(frame(sole, link = foot))]
//! // The floor z = 0 below the foot: n̂ = +z, φ = −z.
//! #[statics(contact(floor, frame = sole, plane = [0.0, 0.0, 1.0], offset = 0.0))]
//! // A wall at x = 0.5 with the foot on its −x side: n̂ = −x, φ = x − 0.5.
//! #[statics(contact(wall, frame = sole, plane = [-1.0, 0.0, 0.0], offset = -0.5))]
//! struct Foot;
//!
//! let q = Vector2::new(0.5, 0.0); // on the floor, against the wall
//! assert_eq!(Foot.constraints(&q), Vector2::new(0.0, 0.0));
//! let n = Foot.contact_normals(&q);
//! assert_eq!((n.column(0).z, n.column(1).x), (1.0, -1.0));
//! // The floor carries the weight (λ = 19.62 N up), the wall pushes 5 N towards −x:
//! // the z slider needs no force, the x slider pushes +5 N to hold the foot there.
//! let tau = Foot.actuator_torque(&q, &[], &Vector2::new(19.62, 5.0));
//! assert!((tau - Vector2::new(5.0, 0.0)).norm() < 1e-12);
//! # let _ = SVector::<f64, 2>::zeros();
//! ```
//!
//! ## URDF
//!
//! A robot can be read from a URDF file at compile time, with frames, wrench sites,
//! constraints and gravity added on top by the usual items:
//!
//! ```
//! use constrained_statics::ConstrainedStatics;
//! use constrained_statics::nalgebra::SVector;
//!
//! #[derive(ConstrainedStatics)]
//! #[statics(urdf = "tests/robots/panda.urdf", urdf_mass(panda_hand = m_hand))]
//! #[statics(wrench(panda_hand_tcp), constraint(flange_height = panda_link8.z - 0.3))]
//! struct Panda { m_hand: f64 }
//!
//! assert_eq!(Panda::JOINT_NAMES[7], "panda_finger_joint1"); // 7 arm joints, 1 finger
//! let tau = Panda { m_hand: 0.73 }.gravity_torque(&SVector::<f64, 8>::zeros());
//! assert!(tau[0].abs() < 1e-12); // joint 1 is vertical
//! ```
//!
//! | item | meaning |
//! |---|---|
//! | `urdf = "path"` | the file, relative to the directory of the crate's `Cargo.toml`; Cargo rebuilds when it changes. `link(...)` and `joint(...)` cannot be added |
//! | `urdf_mass(LINK = e, "link-name" = e)` | link masses as expressions of struct fields instead of the file's numbers (the centre of mass stays the file's) |
//! | `urdf_mimic = substitute \| constraint` | how `<mimic>` joints are modelled (see below; default `substitute`) |
//!
//! - Read: `<link>` with `<inertial>` (`<mass value>`, `<origin xyz>` = centre of mass; no
//!   `<inertial>` = massless, a zero mass is allowed) and `<joint>` with `type`, `<parent>`,
//!   `<child>`, `<origin xyz rpy>`, `<axis xyz>` (default `1 0 0`) and `<mimic>`. A non-unit
//!   axis is normalised, as Pinocchio does (urdfdom keeps it as written). Numbers may have
//!   signs, exponents and any whitespace (`" 15e-1 "`, `"+0"`, values across lines).
//! - Joint limits: `<limit lower upper effort velocity>` becomes the coordinate's entry of
//!   `JOINT_LIMITS` ([`JointLimits`]): a `continuous` joint's range is unbounded, an absent
//!   `effort` or `velocity` is infinite, an absent `lower` or `upper` inside `<limit>` is 0 (as
//!   urdfdom reads it), and a joint without `<limit>` is unbounded.
//! - Ignored, as the established libraries do for statics: `<material>`, visuals, collisions,
//!   inertia tensors, `<safety_controller>`, `<calibration>`, `<dynamics>`,
//!   `<transmission>`, `<gazebo>` and any other element. A root link named `world` is a
//!   link like any other (massless; its fixed joint places the robot).
//! - xacro: a file is refused only when xacro markup is left outside comments, an element or
//!   attribute in the xacro namespace or a `${…}` / `$(…)` substitution in a value (the error
//!   names it with `file:line:col`); the namespace declaration and the comments that xacro
//!   leaves in its output are plain URDF.
//! - Joint types: `revolute`; `continuous` (a revolute joint without limits: its coordinate is
//!   the angle itself, not wrapped); `prismatic`; `fixed`. `floating` and `planar` are a compile
//!   error ("not supported yet").
//! - Mimic joints: by default no coordinate; their value `multiplier · q_source + offset` is
//!   substituted into every formula (chains compose). With `urdf_mimic = constraint` each is a
//!   coordinate of its own and a constraint row `<joint>_mimic = q_joint − (multiplier ·
//!   q_source + offset)` ties it to its source. `<mimic>` on a fixed joint is ignored (the
//!   joint does not move), as urdfdom and Pinocchio do.
//! - The root link of the file's tree is the base, fixed to the world (`MODEL_REPORT` names it).
//! - Coordinates (`JOINT_NAMES`): the moving, non-mimic joints in depth-first order from the
//!   root link, children in document order; their names must be Rust identifiers. Every link is
//!   a frame by its name (`FRAME_NAMES`: the links in document order, then declared frames).
//! - Fixed joints: the constant masses of a rigid group (a link and its fixed-joint
//!   descendants) are merged at compile time into one body, so the potential has fewer terms;
//!   every link stays a frame.
//! - Constant rotation entries from `rpy` within `1e-14` of 0 or ±1 (`cos(π/2)` written as
//!   `1.5707963267948966`) are snapped to exact values.
//! - Gravity is `[0, 0, -9.81]` unless `gravity = [...]` is given.
//! - A malformed file is a compile error on the path literal naming `file:line:col` and the
//!   fix. Files over 16 MiB and files with a DTD (hence entity declarations) are rejected.
//!
//! ## MJCF (MuJoCo XML)
//!
//! `#[statics(mjcf = "path")]` reads a MuJoCo model (and the files it `<include>`s) at
//! compile time, as MuJoCo 3's compiler reads it; `frame`, `wrench` and constraint items add
//! to it (`link`, `joint`, `gravity` and the `urdf` items cannot):
//!
//! ```
//! use constrained_statics::ConstrainedStatics;
//! use constrained_statics::nalgebra::SVector;
//!
//! #[derive(ConstrainedStatics)]
//! #[statics(mjcf = "tests/robots/mjcf/dm_control/acrobot.xml")]
//! struct Acrobot;
//!
//! assert_eq!(Acrobot::JOINT_NAMES, ["shoulder", "elbow"]); // MuJoCo's joint order
//! let tip = Acrobot::frame("tip").expect("a site is a frame");
//! let upright = SVector::<f64, 2>::zeros(); // qpos = ref: the pose the file draws
//! assert!((Acrobot.frame_position(tip, &upright).z - 4.0).abs() < 1e-12);
//! ```
//!
//! - Coordinates are MuJoCo's `qpos` of the `hinge` and `slide` joints, in MuJoCo's order
//!   (bodies depth-first in document order, each body's joints in document order): a hinge
//!   turns its body by `q − ref` about its `axis` through its `pos`, a slide moves it by
//!   `(q − ref)·axis`, both in the body frame as the joints before it left it. So `q = ref`
//!   (MuJoCo's `qpos0`) is the pose the file draws, and `JOINT_LIMITS` are the `range` as
//!   written (radians for hinges): `limited="true"`, or `"auto"` with a `range` under `compiler
//!   autolimits` (the default); unlimited joints are unbounded; effort and velocity infinite.
//! - Frames (`FRAME_NAMES`): `world`, every body by its name, every site by its name
//!   (unnamed ones `body<id>`, `site<id>` with MuJoCo's ids), and for a body with several
//!   joints a massless frame per joint but the last (named after the joint, at its anchor).
//!   A site placed by `fromto` sits at the middle with its z axis along `from − to`, as in
//!   MuJoCo.
//!   Bodies without joints are welded to their parent, their masses merged at compile time.
//! - Orientations: `quat` (w x y z), `axisangle`, `euler` with `compiler eulerseq`
//!   (lower case: axes that move with the frame), `xyaxes`, `zaxis`; angles in `compiler
//!   angle` (degrees unless `radian`).
//! - Masses: `<inertial mass pos>`, or, without one (or with `compiler inertiafromgeom="true"`),
//!   the geoms' as MuJoCo infers them: `mass`, else `density` (default 1000) × volume of
//!   spheres, capsules, cylinders, ellipsoids and boxes (`size` or `fromto`), at their centres,
//!   for the geoms in `compiler inertiagrouprange`; then `boundmass` and `settotalmass`.
//! - Gravity: `<option gravity>` (default `0 0 -9.81`), zero under `<flag gravity="disable"/>`.
//! - `default` classes (nested, `class`, `childclass`); `include` (looked for in the main
//!   file's directory, then the including file's).
//! - `<equality>`: `connect` is three rows `NAME_x/_y/_z` (the anchor on body1 and the same
//!   point of body2 at `qpos0` coincide, as MuJoCo's residual), `weld` those and three
//!   orientation rows `NAME_rx/_ry/_rz` (formed as `closure(..., align = ...)` forms them; a
//!   weld's position rows equal MuJoCo's residual), both also between sites; `joint` one row
//!   `NAME = q1 − ref1 − (c0 + c1·(q2 − ref2))`. Unnamed constraints are `equality<id>`.
//! - Refused with `file:line:col` and the fix: `ball` and `free` joints, a mesh (or plane,
//!   hfield, sdf) geom that would give a body its mass (add `<inertial>`), `<frame>`,
//!   `<replicate>`, `<attach>`, `<composite>`, `<flexcomp>`, other equality kinds, a nonlinear
//!   `polycoef`, unknown classes, missing includes and include cycles, malformed values.
//! - Read past and counted in `MODEL_REPORT`: assets, visual settings, actuators, sensors,
//!   tendons, contacts, cameras, lights, the world's geoms, inactive equalities, joint
//!   `stiffness` and body `gravcomp` (MuJoCo's passive forces, `qfrc_passive`: not in `V`;
//!   `qfrc_bias` leaves them out too). Several `<worldbody>` elements are one world, as in
//!   MuJoCo.
//! - Checked on 7 models as `gymnasium` 1.4.0 and `dm_control` 1.0.53 ship them and 2 of our
//!   own (`tests/robots/mjcf/`): `g(q)` against MuJoCo 3.17's `qfrc_bias`, potential
//!   differences, poses and `mj_jacBody`/`mj_jacSite` Jacobians, to 3e-14.
//!
//! ## Floating base
//!
//! A legged robot, a humanoid, a satellite: the root link is free in space. Write
//! `base = floating` (or `joint(NAME, floating, child = ROOT)` with attributes; a URDF file may
//! say it with a `floating` joint whose parent is a massless root link, the world). Every
//! function of [`ConstrainedStatics`] is still generated, for the robot with its base held at
//! the world origin (the base frame is the world); besides, the robot implements
//! [`FloatingBase`] with `V = 6 + N` velocities:
//!
//! | quantity | convention |
//! |---|---|
//! | base pose `X_b` | an [`Isometry3`](nalgebra::Isometry3): the base link's frame in world coordinates (world ← base); a rotation, never Euler angles |
//! | velocities `ν` | `[v_b; ω_b; q̇]`: the base twist in **base axes** at the base origin (`ṗ_b = R_b v_b`, `Ṙ_b = R_b [ω_b]×`, Pinocchio's free-flyer convention), then the joint rates; [`floating::base_twist_to_world`] converts |
//! | frame Jacobian | `6 × V`: rows 0–2 linear velocity of the origin, rows 3–5 angular velocity, **world axes** (as for a fixed base); columns in the order of `ν` |
//! | gravity torque | `g = ∂V/∂ν`: rows 0–2 the force the supports must supply (`−M R_bᵀ g⃗`, base axes), rows 3–5 the moment about the base origin (base axes), then the joints |
//! | balance | `τ = g + Σ Jᵢᵀ wᵢ + J_φᵀ λ` (`floating_actuator_torque`): rows 0–5 are what is left unbalanced at the base (zero in equilibrium), then the joint torques |
//! | contacts with the world | `floating_constraints` and `floating_constraint_jacobian` read the base pose (`K × V`) |
//!
//! Not generated for a floating base: the stiffness matrices with base rows (`∇²V` in `ν`)
//! and the regressors with base rows (the fixed-base ones are there).
//!
//! ```
//! use constrained_statics::nalgebra::{Isometry3, SVector, Vector3};
//! use constrained_statics::{ConstrainedStatics, FloatingBase};
//!
//! #[derive(ConstrainedStatics)]
//! #[statics(base = floating)]
//! #[statics(link(torso, mass = 10.0, com = [0.0, 0.0, 0.1]), link(leg, mass = 2.0, com = [0.0, 0.0, -0.2]))]
//! #[statics(joint(hip, revolute, parent = torso, child = leg, axis = y), frame(foot, link = leg, xyz = [0.0, 0.0, -0.4]))]
//! struct Hopper;
//!
//! let base = Isometry3::new(Vector3::new(0.0, 0.0, 0.5), Vector3::new(0.0, 0.3, 0.0));
//! let q = SVector::<f64, 1>::new(-0.3);
//! let g: SVector<f64, 7> = Hopper.floating_gravity_torque(&base, &q);
//! // The supports carry the weight: in world axes, 12 kg · 9.81 m/s² upwards.
//! let up = base.rotation * Vector3::new(g[0], g[1], g[2]);
//! assert!((up - Vector3::new(0.0, 0.0, 12.0 * 9.81)).norm() < 1e-12);
//! let foot = Hopper::frame("foot").unwrap();
//! let j = Hopper.floating_frame_jacobian(foot, &base, &q); // 6 × 7, world axes
//! assert_eq!((j.nrows(), j.ncols()), (6, 7));
//! ```
//!
//! ## What did it do with my file?
//!
//! Every derived robot has `MODEL_REPORT`, a text saying what the derive made of its
//! description: the base link (fixed to the world), the coordinates in `q` order with their joint types, axes (in the joint
//! frame) and limits, the fixed joints, the masses merged across them, the mimic joints and
//! what became of each, the constraint rows, and for a robot file every element it read past,
//! with counts. `cargo run --example panda_gravity -- --report` prints the Panda's:
//!
//! ```text
//! Panda, from URDF file `tests/robots/panda.urdf`: 8 coordinates, 13 frames, 0 constraint rows, 0 wrench sites
//! base link, fixed to the world: panda_link0 (the root of the file's tree)
//!
//! coordinates, in the order of q:
//!    0 panda_joint1         revolute   axis [0, 0, 1]           limits [-2.8973, 2.8973], effort 87, velocity 2.175
//!    …
//!    7 panda_finger_joint1  prismatic  axis [0, 1, 0]           limits [0, 0.04], effort 100, velocity 0.2
//!
//! fixed joints (3): panda_joint8, panda_hand_joint, panda_hand_tcp_joint
//!
//! masses merged across fixed joints:
//!   panda_link7 carries 0.735522 kg, its own and that of panda_link8, panda_hand_tcp
//!
//! mimic joints:
//!   panda_finger_joint2 = 1 · panda_finger_joint1 + 0: substituted (no coordinate)
//!
//! read past (not used for statics):
//!   11 × <inertia> in <inertial>
//! ```
//!
//! ```
//! use constrained_statics::ConstrainedStatics;
//!
//! #[derive(ConstrainedStatics)]
//! #[statics(urdf = "tests/robots/corpus/ur5_robot.urdf")]
//! struct Ur5;
//!
//! assert!(Ur5::MODEL_REPORT.contains("6 coordinates"));
//! assert!(Ur5::MODEL_REPORT.contains("base link, fixed to the world: world"));
//! assert!(Ur5::MODEL_REPORT.contains("× <transmission> in <robot>"));
//! ```
//!
//! ## Build settings
//!
//! The derive does its algebra while your crate compiles. Build it optimised, even in debug
//! builds, by adding to your `Cargo.toml`:
//!
//! ```toml
//! [profile.dev.package.statics-macros]
//! opt-level = 3
//! ```
#![cfg_attr(not(feature = "std"), no_std)]
#![warn(missing_docs)]

pub use statics_macros::ConstrainedStatics;
pub use statics_runtime::*;

pub mod guide;

/// Items the generated code refers to. Not a public API.
#[doc(hidden)]
pub mod __private {
    pub use statics_runtime::math;
    pub use statics_runtime::nalgebra;
    pub use statics_runtime::recursive;
    pub use statics_runtime::regressor;
    pub use statics_runtime::{
        ConstrainedStatics, Evaluation, FloatingBase, FrameId, JointLimits, Notation,
        OperationCount, Real, Wrench,
    };

    /// An entry of the generated `OPERATION_COUNTS` from the counts in the field order of
    /// [`OperationCount`] (see [`OperationCount::from_array`]): one short line per function.
    pub const fn count(function: &'static str, c: [u32; 8]) -> (&'static str, OperationCount) {
        (function, OperationCount::from_array(c))
    }
}
