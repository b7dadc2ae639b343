//! A guided tour, from a pendulum to the solvers. Every Rust snippet here is a doctest that
//! runs (`cargo test --doc -p constrained-statics`), with its numbers taken from the test suite
//! and the examples.
//!
//! 1. [A pendulum](#1-a-pendulum)
//! 2. [The 2R arm on a wall](#2-the-2r-arm-on-a-wall)
//! 3. [Constraint kinds](#3-constraint-kinds)
//! 4. [Solvers](#4-solvers)
//! 5. [Generic scalars](#5-generic-scalars)
//! 6. [Formulas](#6-formulas)
//! 7. [URDF](#7-urdf)
//! 8. [Springs, stability and counterbalancing](#8-springs-stability-and-counterbalancing)
//! 9. [Payloads and capacity](#9-payloads-and-capacity)
//! 10. [Build settings and `no_std`](#10-build-settings-and-no_std)
//!
//! # 1. A pendulum
//!
//! The lesson's Problem 4: a mass `m` at the end of a massless rod of length `l` that turns
//! about `z`, gravity `g` along −y, the rod's end `tip` held on the vertical rail `x = x0`. The
//! struct's `f64` fields are the parameters; the attributes describe links, joints, frames and
//! constraint rows in terms of them.
//!
//! ```
//! use constrained_statics::nalgebra::Vector1;
//! use constrained_statics::ConstrainedStatics;
//!
//! #[derive(ConstrainedStatics)]
//! #[statics(gravity = [0.0, -g, 0.0])]
//! #[statics(link(base), link(bob, mass = m, com = [l, 0.0, 0.0]))]
//! #[statics(joint(q, revolute, parent = base, child = bob, axis = z))]
//! #[statics(frame(tip, link = bob, xyz = [l, 0.0, 0.0]))]
//! #[statics(constraint(rail = tip.x - x0))]
//! struct Pendulum { l: f64, m: f64, g: f64, x0: f64 }
//!
//! let p = Pendulum { l: 0.8, m: 1.5, g: 9.81, x0: 0.3 };
//! let q = Vector1::new(0.5); // rad
//! let (s, c) = 0.5f64.sin_cos();
//! let mgl = 1.5 * 9.81 * 0.8;
//! assert!((p.potential(&q) - mgl * s).abs() < 1e-12); //               V = m g l sin q
//! assert!((p.gravity_torque(&q)[0] - mgl * c).abs() < 1e-12); //       g = m g l cos q
//! assert!((p.constraints(&q)[0] - (0.8 * c - 0.3)).abs() < 1e-12); //  φ = l cos q − x0
//! assert!((p.constraint_jacobian(&q)[0] + 0.8 * s).abs() < 1e-12); // J_φ = −l sin q
//! // τ_a = g + J_φᵀ λ: λ = 3 N is the tip's force on the rail along +x.
//! let tau = p.actuator_torque(&q, &[], &Vector1::new(3.0));
//! assert!((tau[0] - (mgl * c - 0.8 * s * 3.0)).abs() < 1e-12);
//! assert_eq!(Pendulum::JOINT_NAMES, ["q"]);
//! assert_eq!(Pendulum::FRAME_NAMES, ["base", "bob", "tip"]);
//! assert_eq!(Pendulum::CONSTRAINT_NAMES, ["rail"]);
//! ```
//!
//! Each generated function is an inherent method and also implements
//! [`ConstrainedStatics<N, K, W>`](crate::ConstrainedStatics) (`N` coordinates, `K` constraint
//! rows, `W` wrench sites) for code generic over robots. Coordinates are `SVector<f64, N>` in
//! `JOINT_NAMES` order; frames are looked up once with `Robot::frame("tip")`, a typed
//! [`FrameId`](crate::FrameId).
//!
//! # 2. The 2R arm on a wall
//!
//! The seed example: the planar 2R arm presses its tip on the wall with λ = 50 N while pushing
//! down with 20 N. A `wrench(ee)` item declares a wrench site, so `actuator_torque` takes one
//! [`Wrench`](crate::Wrench) — **exerted by the robot**, at the frame's origin, world axes —
//! per site, and returns `τ_a = g(q) + J_eeᵀ w + J_φᵀ λ`.
//!
//! ```
//! use constrained_statics::nalgebra::{Vector1, Vector2, Vector3};
//! use constrained_statics::{ConstrainedStatics, Wrench};
//!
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
//! let arm = Planar2R { l1: 1.0, l2: 0.7, m1: 2.0, m2: 1.0, g: 9.81, x0: 1.0 };
//! let q = Vector2::new(40f64.to_radians(), 30f64.to_radians());
//! let push = Wrench::force(Vector3::new(0.0, -20.0, 0.0)); // the robot pushes down
//! let tau = arm.actuator_torque(&q, &[push], &Vector1::new(50.0));
//! println!("τ_a = ({:?}, {:?})", tau[0], tau[1]);
//! // prints τ_a = (-68.93367494466963, -36.50319757195747)
//! assert!((tau[0] - (-68.93367494466963)).abs() < 1e-12);
//! assert!((tau[1] - (-36.50319757195747)).abs() < 1e-12);
//!
//! // A load applied *to* the robot is stored with the opposite sign:
//! let load = Wrench::applied_to_robot(Vector3::new(0.0, 20.0, 0.0), Vector3::zeros());
//! assert_eq!(load, push);
//!
//! // One pass for a control loop: everything above at once, sharing the trigonometry.
//! let e = arm.evaluate(&q, &[push], &Vector1::new(50.0));
//! assert!((e.actuator_torque - tau).norm() < 1e-12);
//! assert_eq!(e.gravity_torque, arm.gravity_torque(&q));
//! ```
//!
//! `cargo run --release --example control_loop` runs such a loop at a simulated 1 kHz and
//! times it.
//!
//! # 3. Constraint kinds
//!
//! Every constraint is holonomic, `φ(q) = 0`, and contributes rows to `φ`, `J_φ`, `λ` and
//! `CONSTRAINT_NAMES`.
//!
//! | item | rows |
//! |---|---|
//! | `constraint(NAME = e)` | `φ = e`, any expression of parameters, joint coordinates and frame coordinates `f.x`, `f.y`, `f.z` |
//! | `contact(NAME, frame = F, plane = [nx, ny, nz], offset = d)` | the plane `n̂·x = d` (`n̂` normalised) |
//! | `contact(NAME, frame = F, sphere = [cx, cy, cz], radius = r)` | the sphere `‖x − c‖ = r`, touched from outside (`inside`: from inside) |
//! | `contact(NAME, frame = F, cylinder = [ax, ay, az], through = [px, py, pz], radius = r)` | the cylinder of that axis through `p` (`inside` too) |
//! | `contact(NAME, frame = F, surface = ψ(x, y, z))` | the surface `ψ = 0`, `ψ > 0` on the robot's side; `φ = −ψ/‖∇ψ‖` |
//! | `closure(NAME, frames = [A, B], axes = [x, y, z], align = [x, y, z])` | `NAME_x`… `p_A − p_B` along the listed world axes; `NAME_rx`… orientation rows making `R_A = R_B` about the listed axes |
//! | `distance(NAME, frames = [A, B], length = d)` | `‖p_A − p_B‖ − d` |
//! | `coupling(NAME, joint = J, source = I, ratio = a, offset = b)` | `q_J − (a q_I + b)` (gears, belts) |
//!
//! **Contacts** follow one sign convention. The outward normal `n̂` points from the surface to
//! the robot's side (`Robot::contact_normals(q)`, one column per row). `φ` is the
//! **penetration depth** of the frame's origin along `−n̂`: `φ < 0` separated, `φ = 0`
//! touching, `φ > 0` penetrating, so `J_φ = −n̂ᵀ J_x`. A contact is unilateral
//! (`Robot::UNILATERAL`): **`λ ≥ 0` pushes** — the robot presses on the surface with the force
//! `−n̂ λ` newtons — and a negative `λ` would pull. Add `bilateral` for a contact that may pull
//! (a slot, a magnet).
//!
//! ```
//! use constrained_statics::nalgebra::{Vector1, Vector2, Vector3};
//! use constrained_statics::{ConstrainedStatics, Wrench};
//!
//! /// The seed's wall as a contact: outward normal −x̂ (the robot is at x < x0).
//! #[derive(ConstrainedStatics)]
//! #[statics(gravity = [0.0, -g, 0.0])]
//! #[statics(link(base), link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]),
//!           link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0]))]
//! #[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
//! #[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
//! #[statics(frame(ee, link = fore, xyz = [l2, 0.0, 0.0]), wrench(ee))]
//! #[statics(contact(wall, frame = ee, plane = [-1.0, 0.0, 0.0], offset = -x0))]
//! struct WallArm { l1: f64, l2: f64, m1: f64, m2: f64, g: f64, x0: f64 }
//!
//! let arm = WallArm { l1: 1.0, l2: 0.7, m1: 2.0, m2: 1.0, g: 9.81, x0: 1.0 };
//! let q = Vector2::new(40f64.to_radians(), 30f64.to_radians());
//! let ee = WallArm::frame("ee").unwrap();
//! let x = arm.frame_position(ee, &q).x;
//! assert!((arm.constraints(&q)[0] - (x - 1.0)).abs() < 1e-15); // penetration x − x0
//! assert_eq!(arm.contact_normals(&q).as_slice(), &[-1.0, 0.0, 0.0]);
//! assert_eq!(WallArm::UNILATERAL, [true]);
//! // Pushing the wall with λ = 50 N gives the seed's torques.
//! let push = Wrench::force(Vector3::new(0.0, -20.0, 0.0));
//! let tau = arm.actuator_torque(&q, &[push], &Vector1::new(50.0));
//! assert!((tau[0] - (-68.93367494466963)).abs() < 1e-12);
//! assert!((tau[1] - (-36.50319757195747)).abs() < 1e-12);
//! ```
//!
//! **Closures** close kinematic loops. A four-bar is a tree (crank and coupler from the ground,
//! the rocker from the ground) whose coupler's end is pinned to the rocker's end, and
//! **couplings** tie one joint to another:
//!
//! ```
//! use constrained_statics::nalgebra::Vector3;
//! use constrained_statics::ConstrainedStatics;
//!
//! #[derive(ConstrainedStatics)]
//! #[statics(link(ground), link(crank), link(coupler), link(rocker))]
//! #[statics(joint(q1, revolute, parent = ground, child = crank, axis = z))]
//! #[statics(joint(q2, revolute, parent = crank, child = coupler, axis = z, xyz = [a, 0.0, 0.0]))]
//! #[statics(joint(q3, revolute, parent = ground, child = rocker, axis = z, xyz = [d, 0.0, 0.0]))]
//! #[statics(frame(coupler_end, link = coupler, xyz = [b, 0.0, 0.0]),
//!           frame(rocker_end, link = rocker, xyz = [c, 0.0, 0.0]))]
//! #[statics(closure(pin, frames = [coupler_end, rocker_end], axes = [x, y]))]
//! #[statics(coupling(gear, joint = q3, source = q1, ratio = -2.0, offset = 0.1))]
//! struct Linkage { a: f64, b: f64, c: f64, d: f64 }
//!
//! let l = Linkage { a: 0.3, b: 1.0, c: 0.8, d: 1.1 };
//! let q = Vector3::new(1.0f64, -0.4, 1.6);
//! assert_eq!(Linkage::CONSTRAINT_NAMES, ["pin_x", "pin_y", "gear"]);
//! assert_eq!(Linkage::UNILATERAL, [false; 3]);
//! let phi = l.constraints(&q);
//! let (e, r) = (Linkage::frame("coupler_end").unwrap(), Linkage::frame("rocker_end").unwrap());
//! let gap = l.frame_position(e, &q) - l.frame_position(r, &q);
//! assert!((phi[0] - gap.x).abs() < 1e-14 && (phi[1] - gap.y).abs() < 1e-14);
//! assert!((phi[2] - (1.6 - (-2.0 * 1.0 + 0.1))).abs() < 1e-14); // q3 − (a q1 + b)
//! ```
//!
//! For a closure, `λ` is the force that frame `A`'s body exerts on frame `B`'s body at the pin,
//! in world axes.
//!
//! # 4. Solvers
//!
//! [`crate::solve`] answers the questions of constrained statics on any derived robot, with
//! fixed-size matrices only (no heap, `no_std`), returning a [`SolveError`](crate::SolveError)
//! with figures instead of `NaN`s.
//!
//! **Conventions.** Every solver uses the relation `τ_a = g(q) + Σᵢ Jᵢᵀwᵢ + J_φᵀλ`: `τ_a` the
//! joint torques, `g = ∂V/∂q` (weight and springs), each wrench `wᵢ` **exerted by the robot**
//! (a load on the robot is [`Wrench::applied_to_robot`](crate::Wrench::applied_to_robot)), and
//! `λ` the force the robot exerts on each constraint (a contact pushes when `λᵢ ≥ 0`).
//! Results are fixed-size, so a quantity whose length is a rank is padded; a method of the same
//! name (or an iterator) gives its meaningful part: `sol.singular_values()`,
//! `sol.internal_forces()`, `squeeze.eta()`, `motions.iter()`, `report.eigenvalues()`.
//!
//! | question | function |
//! |---|---|
//! | which `λ` give these torques? all of them? | [`multipliers()`](crate::solve::multipliers()): `λ₀` and the internal forces (`sol.internal_forces()`), `λ = λ₀ + N η` (`sol.lambda_with(&η)`, `η` of length `nullity`) |
//! | no `λ` gives them: the best `λ`, and how far off? (one call) | [`multipliers_least_squares`](crate::solve::multipliers_least_squares), then `sol.fit()`: [`Fit::Exact`](crate::solve::Fit) or `Fit::LeastSquares { residual_norm, .. }` |
//! | which `η` keeps every contact pushing? | [`feasible_internal_force`](crate::solve::feasible_internal_force) |
//! | which motions do the constraints allow? | [`admissible_motions`](crate::solve::admissible_motions): a basis of `ker J_φ`, the dual of the internal forces |
//! | where does it settle under `τ_a`? | [`equilibrium()`](crate::solve::equilibrium()) (Newton on `(q, λ)`, with minimum-norm and Levenberg–Marquardt fallback steps for redundant constraints and singular starts) |
//! | nearest `q` with `φ(q) = 0`? with some joints held? | [`project()`](crate::solve::project()), [`project_holding`](crate::solve::project_holding) |
//! | torques of the driven joints of a mechanism? of the other joints when some carry no torque? | [`driven_torques`](crate::solve::driven_torques): mark the torque-free joints undriven with passive torque 0 |
//! | is an equilibrium stable? | [`stability()`](crate::solve::stability()) (and every [`equilibrium()`](crate::solve::equilibrium()) report) |
//! | which springs balance the weight? | [`balance_linear`](crate::balance::balance_linear), [`balance_nonlinear`](crate::balance::balance_nonlinear) |
//!
//! **Multipliers and their nullspace.** The 2R arm's tip in a corner touching a wall, the floor
//! and a 30° ramp has three contact rows on two joints: one internal force (the three pushes
//! cancelling at the tip) is free. The minimum-norm `λ₀` pulls on the wall; the squeeze that
//! maximises the smallest push makes all three push (`examples/redundant_contacts.rs`):
//!
//! ```
//! use constrained_statics::nalgebra::{Vector2, Vector3};
//! use constrained_statics::solve::{check_unilateral, feasible_internal_force, multipliers};
//! use constrained_statics::ConstrainedStatics;
//!
//! #[derive(ConstrainedStatics)]
//! #[statics(gravity = [0.0, -g, 0.0])]
//! #[statics(link(base), link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]),
//!           link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0]))]
//! #[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
//! #[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
//! #[statics(frame(ee, link = fore, xyz = [l2, 0.0, 0.0]))]
//! #[statics(contact(wall, frame = ee, plane = [-1.0, 0.0, 0.0], offset = -x0),
//!           contact(floor, frame = ee, plane = [0.0, 1.0, 0.0], offset = y0),
//!           contact(ramp, frame = ee, plane = [-sin(alpha), cos(alpha), 0.0], offset = d))]
//! struct CornerArm { l1: f64, l2: f64, m1: f64, m2: f64, g: f64, x0: f64, y0: f64, alpha: f64, d: f64 }
//!
//! let q = Vector2::new((-10f64).to_radians(), (-60f64).to_radians());
//! let alpha = 30f64.to_radians();
//! let mut arm = CornerArm { l1: 1.0, l2: 0.7, m1: 2.0, m2: 1.0, g: 9.81,
//!                           x0: 0.0, y0: 0.0, alpha, d: 0.0 };
//! let tip = arm.frame_position(CornerArm::frame("ee").unwrap(), &q);
//! (arm.x0, arm.y0, arm.d) = (tip.x, tip.y, -alpha.sin() * tip.x + alpha.cos() * tip.y);
//! // Torques that press the wall with 5 N and the floor with 40 N.
//! let tau = arm.actuator_torque(&q, &[], &Vector3::new(5.0, 40.0, 0.0));
//!
//! let sol = multipliers(&arm, &q, &tau, &[]).unwrap();
//! assert_eq!((sol.rank, sol.nullity), (2, 1));
//! assert!((sol.lambda - Vector3::new(-4.285254, 23.917468, 18.570508)).amax() < 1e-6);
//! assert_eq!(check_unilateral(&sol), [true, false, false]); // λ₀ pulls on the wall
//! let squeeze = feasible_internal_force(&sol, 100.0).unwrap(); // |η| ≤ 100 N
//! assert!((squeeze.lambda - Vector3::new(3.333333, 37.113249, 3.333333)).amax() < 1e-6);
//! assert!((squeeze.margin - 3.333333).abs() < 1e-6);
//! // The padded results at their size: 2 singular values, 1 internal force, 1 coordinate η.
//! assert_eq!((sol.singular_values().len(), sol.internal_forces().len()), (2, 1));
//! assert_eq!(sol.lambda_with(squeeze.eta()).unwrap(), squeeze.lambda);
//! assert!(sol.lambda_with(&[1.0, 2.0]).is_err()); // not `nullity` coordinates
//! ```
//!
//! **Equilibrium.** The pendulum with `τ_a = 2 N·m` settles where `l cos q = x0`, at
//! `q = acos(x0/l) = 67.975687°` from a guess above the pivot (`examples/pendulum_rail.rs`):
//!
//! ```
//! # use constrained_statics::ConstrainedStatics;
//! # #[derive(ConstrainedStatics)]
//! # #[statics(gravity = [0.0, -g, 0.0])]
//! # #[statics(link(base), link(bob, mass = m, com = [l, 0.0, 0.0]))]
//! # #[statics(joint(q, revolute, parent = base, child = bob, axis = z))]
//! # #[statics(frame(tip, link = bob, xyz = [l, 0.0, 0.0]))]
//! # #[statics(constraint(rail = tip.x - x0))]
//! # struct Pendulum { l: f64, m: f64, g: f64, x0: f64 }
//! use constrained_statics::nalgebra::Vector1;
//! use constrained_statics::solve::{equilibrium, EquilibriumOptions};
//!
//! let p = Pendulum { l: 0.8, m: 1.5, g: 9.81, x0: 0.3 };
//! let (tau_a, guess, lambda0) = (Vector1::new(2.0), Vector1::new(1.0), Vector1::zeros());
//! let root = equilibrium(&p, &tau_a, &[], &guess, &lambda0, &EquilibriumOptions::default())
//!     .unwrap();
//! assert!((root.q[0] - (0.3f64 / 0.8).acos()).abs() < 1e-9);
//! assert!((root.lambda[0] - 3.255711).abs() < 1e-6); // N, the tip's push on the rail along +x
//! assert!(root.residual_norm < 1e-10);
//! assert_eq!(root.fallback_steps, 0); // every step was a Newton step
//! ```
//!
//! Plain Newton stops where its step does not exist: at a start where the stiffness vanishes
//! along the constraint (a bead on a wire with `λ₀ = 0`), or with redundant constraints (the same
//! wall declared twice). With [`EquilibriumOptions::fallback`](crate::solve::EquilibriumOptions)
//! on (the default) the solver takes a Levenberg–Marquardt step there, and the minimum-norm step
//! for redundant rows (the minimum-norm `λ` when started from `λ₀ = 0`), and counts the damped
//! steps in `fallback_steps`; `fallback: false` restores plain Newton and its
//! [`SolveError::Singular`](crate::SolveError::Singular).
//!
//! **Projection and driven torques.** A four-bar driven at its crank, with a 5 kg payload on
//! the coupler: [`project`](crate::solve::project()) closes the loop from a rough guess (or,
//! with [`project_holding`](crate::solve::project_holding), with the crank held at its angle),
//! and [`driven_torques`](crate::solve::driven_torques) gives the crank torque with the other
//! two joints passive: `driven = [true, false, false]` and passive torques zero say "the coupler
//! and rocker joints carry no torque" (`examples/four_bar.rs`). The same call answers that
//! question on any robot: a 2R arm with its tip on a wall and a free shoulder is
//! `driven = [false, true]`, and the wall holds the shoulder. The four-bar is a mechanism, one
//! admissible motion `z`; without a torque nothing holds it, and by virtual work the crank
//! torque is `τ₁ z₁ = zᵀ(g + Σ Jᵀw)`:
//!
//! ```
//! # use constrained_statics::ConstrainedStatics;
//! # #[derive(ConstrainedStatics)]
//! # #[statics(gravity = [0.0, -9.81, 0.0])]
//! # #[statics(link(ground), link(crank, mass = m1, com = [a / 2.0, 0.0, 0.0]),
//! #           link(coupler, mass = m2, com = [b / 2.0, 0.0, 0.0]),
//! #           link(rocker, mass = m3, com = [c / 2.0, 0.0, 0.0]))]
//! # #[statics(joint(q1, revolute, parent = ground, child = crank, axis = z))]
//! # #[statics(joint(q2, revolute, parent = crank, child = coupler, axis = z, xyz = [a, 0.0, 0.0]))]
//! # #[statics(joint(q3, revolute, parent = ground, child = rocker, axis = z, xyz = [d, 0.0, 0.0]))]
//! # #[statics(frame(coupler_end, link = coupler, xyz = [b, 0.0, 0.0]),
//! #           frame(rocker_end, link = rocker, xyz = [c, 0.0, 0.0]),
//! #           frame(load, link = coupler, xyz = [u, v, 0.0]), wrench(load))]
//! # #[statics(closure(loop, frames = [coupler_end, rocker_end], axes = [x, y]))]
//! # struct FourBar { a: f64, b: f64, c: f64, d: f64, m1: f64, m2: f64, m3: f64, u: f64, v: f64 }
//! use constrained_statics::nalgebra::Vector3;
//! use constrained_statics::solve::{
//!     admissible_motions, driven_torques, multipliers_least_squares, project, project_holding,
//!     Fit, MultiplierOptions, ProjectionOptions,
//! };
//! use constrained_statics::Wrench;
//!
//! let fb = FourBar { a: 0.3, b: 1.0, c: 0.8, d: 1.1, m1: 1.0, m2: 2.0, m3: 1.5, u: 0.6, v: 0.2 };
//! let guess = Vector3::new(60f64, -20.0, 95.0).map(f64::to_radians);
//! let closed = project(&fb, &guess, &ProjectionOptions::default()).unwrap();
//! assert!(fb.constraints(&closed.q).norm() < 1e-12);
//! // The crank held exactly at 60°: the coupler and rocker close the loop alone.
//! let held = [true, false, false];
//! let at_60 = project_holding(&fb, &guess, held, &ProjectionOptions::default()).unwrap();
//! assert_eq!(at_60.q[0], guess[0]);
//! assert!(fb.constraints(&at_60.q).norm() < 1e-12);
//!
//! let payload = Wrench::applied_to_robot(Vector3::new(0.0, -5.0 * 9.81, 0.0), Vector3::zeros());
//! let passive = Vector3::zeros(); // τ₂ = τ₃ = 0: those joints carry no torque
//! let s = driven_torques(&fb, &closed.q, &[payload], [true, false, false], &passive).unwrap();
//! assert!((s.torques[0] - 6.197682).abs() < 1e-6); // N·m at the crank
//! assert!((s.lambda - Vector3::new(4.436835, -29.967458, 0.0).xy()).amax() < 1e-6); // N
//!
//! // One admissible motion (a mechanism): J_φ z = 0.
//! let options = MultiplierOptions::default();
//! let motions = admissible_motions(&fb, &closed.q, &options).unwrap();
//! assert_eq!((motions.count, motions.rank), (1, 2));
//! let z = motions.iter().next().unwrap();
//! assert!((fb.constraint_jacobian(&closed.q) * z).norm() < 1e-12);
//! // No torque at all: no λ holds it. One call gives the least-squares λ and says so; the
//! // residual is the part of the load along z.
//! let none = Vector3::zeros();
//! let fit = multipliers_least_squares(&fb, &closed.q, &none, &[payload], &options).unwrap();
//! assert!(matches!(fit.fit(), Fit::LeastSquares { .. }));
//! assert!((fit.residual - z * z.dot(&fit.rhs)).norm() < 1e-9);
//! // Virtual work: the crank torque balances the load along z (rhs = −g − Σ Jᵀw here).
//! assert!((s.torques[0] * z[0] + z.dot(&fit.rhs)).abs() < 1e-9);
//! ```
//!
//! # 5. Generic scalars
//!
//! Generated code calls only the scalar functions of [`math`](crate::math), so it runs for any
//! [`Real`](crate::Real) scalar. A struct with `f64` fields takes `q` in any scalar (its
//! parameters are converted): `f32` on a microcontroller. A struct generic over its scalar
//! takes parameters of that scalar too: with dual numbers (here `num-dual`'s `Dual64`, a
//! dependency of your own) one evaluation gives a value and its exact derivative with respect
//! to a parameter.
//!
//! ```
//! use constrained_statics::nalgebra::Vector2;
//! use constrained_statics::ConstrainedStatics;
//! use num_dual::Dual64;
//!
//! #[derive(ConstrainedStatics)]
//! #[statics(gravity = [0.0, -g, 0.0])]
//! #[statics(link(base), link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]),
//!           link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0]))]
//! #[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
//! #[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
//! struct Arm<T> { l1: T, l2: T, m1: T, m2: T, g: T }
//!
//! // f32 throughout.
//! let arm = Arm::<f32> { l1: 1.0, l2: 0.7, m1: 2.0, m2: 1.0, g: 9.81 };
//! let g32 = arm.gravity_torque(&Vector2::new(0.3f32, -0.2));
//!
//! // ∂g/∂m1 = [l1/2 · g · cos q1, 0], by seeding m1 with a unit derivative.
//! let c = Dual64::from;
//! let arm = Arm { l1: c(1.0), l2: c(0.7), m1: Dual64::new(2.0, 1.0), m2: c(1.0), g: c(9.81) };
//! let g = arm.gravity_torque(&Vector2::new(c(0.3), c(-0.2)));
//! assert!((g[0].eps - 0.5 * 9.81 * 0.3f64.cos()).abs() < 1e-14);
//! assert_eq!(g[1].eps, 0.0);
//! assert!((g[0].re - f64::from(g32[0])).abs() < 1e-5);
//! ```
//!
//! **Four configurations per call.** [`F64x4`](crate::F64x4) (four `f64` lanes) and
//! [`F32x8`](crate::F32x8) are `Real` scalars too: pack four configurations into one vector of
//! lanes, call any generated function once, unpack four results. Lane `i` equals the `f64`
//! evaluation of configuration `i`: bit for bit where the `f64` path takes its sines from the
//! SIMD kernel as lanes always do (builds with AVX, robots with a loop form), to rounding where
//! it calls libm (see [`lanes`](crate::lanes) for that, and for what comparisons mean on lanes:
//! use them for generated functions, the solvers on `f64`). On the default x86-64 build an
//! `F64x4` call runs in AVX2 registers where the machine has them, found at run time (the
//! same bits; the Panda's `g` in about 14 ns per configuration on an AMD EPYC).
//!
//! ```
//! use constrained_statics::nalgebra::{SVector, Vector2};
//! use constrained_statics::{ConstrainedStatics, F64x4};
//!
//! #[derive(ConstrainedStatics)]
//! #[statics(gravity = [0.0, -9.81, 0.0])]
//! #[statics(link(base), link(upper, mass = 2.0, com = [0.5, 0.0, 0.0]),
//!           link(fore, mass = 1.0, com = [0.35, 0.0, 0.0]))]
//! #[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
//! #[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [1.0, 0.0, 0.0]))]
//! #[statics(frame(ee, link = fore, xyz = [0.7, 0.0, 0.0]))]
//! struct Arm;
//!
//! let qs = [
//!     Vector2::new(0.1, 0.2),
//!     Vector2::new(-1.0, 0.5),
//!     Vector2::new(2.0, -0.3),
//!     Vector2::new(0.0, 1.5),
//! ];
//! let q: SVector<F64x4, 2> = F64x4::pack(&qs);
//! let g = F64x4::unpack(&Arm.gravity_torque(&q));
//! let ee = Arm::frame("ee").unwrap();
//! let j = F64x4::unpack(&Arm.frame_jacobian(ee, &q));
//! for i in 0..4 {
//!     assert!((g[i] - Arm.gravity_torque(&qs[i])).norm() < 1e-13);
//!     assert!((j[i] - Arm.frame_jacobian(ee, &qs[i])).norm() < 1e-13);
//! }
//! assert_eq!(q[1].lane(2), -0.3); // one lane of one entry
//! ```
//!
//! # 6. Formulas
//!
//! Every robot carries the closed forms it computes, with common subexpressions named, as
//! plain text and as LaTeX (`Robot::FORMULAS_TEXT`, `Robot::FORMULAS_LATEX`, or
//! `Robot::formulas(Notation::Text)`); `cargo run --example formulas` prints them.
//!
//! ```
//! # use constrained_statics::ConstrainedStatics;
//! # #[derive(ConstrainedStatics)]
//! # #[statics(gravity = [0.0, -g, 0.0])]
//! # #[statics(link(base), link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]),
//! #           link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0]))]
//! # #[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
//! # #[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
//! # #[statics(frame(ee, link = fore, xyz = [l2, 0.0, 0.0]), wrench(ee))]
//! # #[statics(constraint(wall = ee.x - x0))]
//! # struct Planar2R { l1: f64, l2: f64, m1: f64, m2: f64, g: f64, x0: f64 }
//! use constrained_statics::Notation;
//!
//! let text = Planar2R::formulas(Notation::Text);
//! assert!(text.contains("phi_wall = l1*cos(q1) - x0 + l2*cos(q1 + q2)"));
//! assert!(text.contains("g_q2 = t1"));
//! assert!(Planar2R::formulas(Notation::Latex).contains(r"\phi_{\mathrm{wall}}"));
//! ```
//!
//! # 7. URDF
//!
//! `#[statics(urdf = "path")]` reads a robot at compile time; the path is relative to the
//! directory of the `Cargo.toml` of the crate being compiled (for this doctest, the
//! repository root). Links become frames by name; `frame`, `wrench`, `constraint` and the other
//! constraint items, and `gravity`, add to it; `urdf_mass` makes link masses parameters.
//!
//! ```
//! use constrained_statics::nalgebra::{SVector, Vector1, Vector3};
//! use constrained_statics::solve::{project, ProjectionOptions};
//! use constrained_statics::{ConstrainedStatics, Wrench};
//!
//! #[derive(ConstrainedStatics)]
//! #[statics(urdf = "tests/robots/panda.urdf", urdf_mass(panda_hand = m_hand))]
//! #[statics(wrench(panda_hand_tcp), constraint(flange_height = panda_link8.z - 0.3))]
//! struct Panda { m_hand: f64 }
//!
//! assert_eq!(Panda::DOF, 8); // 7 arm joints and a finger (the other finger mimics it)
//! assert_eq!(Panda::JOINT_NAMES[0], "panda_joint1");
//! assert_eq!(Panda::CONSTRAINT_NAMES, ["flange_height"]);
//! let panda = Panda { m_hand: 0.73 };
//! let q0 = SVector::<f64, 8>::from([0.0, -0.5, 0.0, -2.0, 0.0, 1.6, 0.8, 0.02]);
//!
//! // Lower the flange to 0.3 m, then hold a 2 kg payload at the tool centre point.
//! let q = project(&panda, &q0, &ProjectionOptions::default()).unwrap().q;
//! let flange = Panda::frame("panda_link8").unwrap();
//! assert!((panda.frame_position(flange, &q).z - 0.3).abs() < 1e-12);
//! let weight = Wrench::applied_to_robot(Vector3::new(0.0, 0.0, -2.0 * 9.81), Vector3::zeros());
//! let tau = panda.actuator_torque(&q, &[weight], &Vector1::zeros());
//! let tcp = Panda::frame("panda_hand_tcp").unwrap();
//! let expected = panda.gravity_torque(&q) + panda.frame_wrench_torque(tcp, &q, &weight);
//! assert!((tau - expected).norm() < 1e-12);
//! assert!(tau[0].abs() < 1e-12); // joint 1 is vertical: gravity never loads it
//! ```
//!
//! # 8. Springs, stability and counterbalancing
//!
//! `spring(...)` adds a term to the potential: on a joint (`½ k (θ − θ0)²`), between two frame
//! origins (`½ k (L − L0)²`, the zero-length spring of gravity balancers with the literal
//! `rest_length = 0.0`), or a constant force along the line between two frames (`F L`, a gas
//! spring). `V`, `g = ∂V/∂q` and `∇²V` then include the springs; `weight_potential`,
//! `weight_torque`, `spring_potential`, `spring_torque` and `spring_stiffness` give each part.
//!
//! An inverted pendulum with a torsion spring stands upright when `k > m g l`:
//! [`stability()`](crate::solve::stability()) reduces the Hessian of the Lagrangian to the
//! directions the constraints allow and reports its smallest eigenvalue (here `k − m g l`):
//!
//! ```
//! use constrained_statics::nalgebra::{SVector, Vector1};
//! use constrained_statics::solve::{stability, StabilityOptions, Verdict};
//! use constrained_statics::ConstrainedStatics;
//!
//! #[derive(ConstrainedStatics)]
//! #[statics(gravity = [0.0, 0.0, -g])]
//! #[statics(link(base), link(rod, mass = m, com = [0.0, 0.0, l]))]
//! #[statics(joint(q, revolute, parent = base, child = rod, axis = y))]
//! #[statics(spring(torsion, joint = q, stiffness = k, rest = 0.0))]
//! struct InvertedPendulum { m: f64, l: f64, g: f64, k: f64 }
//!
//! let upright = Vector1::new(0.0);
//! let mgl = 1.5 * 9.81 * 0.4;
//! for (k, verdict) in [(1.2 * mgl, Verdict::Stable), (0.8 * mgl, Verdict::Unstable), (mgl, Verdict::Critical)] {
//!     let p = InvertedPendulum { m: 1.5, l: 0.4, g: 9.81, k };
//!     assert_eq!(p.gravity_torque(&upright)[0], 0.0); // balanced: an equilibrium
//!     let s = stability(&p, &upright, &[], &SVector::zeros(), &StabilityOptions::default()).unwrap();
//!     assert_eq!(s.verdict, verdict);
//!     assert!((s.smallest_eigenvalue.unwrap() - (k - mgl)).abs() < 1e-12);
//! }
//! ```
//!
//! A pendulum with a zero-length spring from `a` above its pivot to `b` along the rod is
//! weightless at every angle when `k a b = m g l`;
//! [`balance_linear`](crate::balance::balance_linear) finds that `k` from the torques at a few
//! poses (the torque is affine in `k`; [`balance_nonlinear`](crate::balance::balance_nonlinear)
//! takes parameters that are not, such as attachment points, with the exact Jacobian from dual
//! numbers, as `examples/spring_balancer.rs` does for the Panda's shoulder):
//!
//! ```
//! use constrained_statics::balance::{balance_linear, LinearBalanceOptions};
//! use constrained_statics::nalgebra::Vector1;
//! use constrained_statics::ConstrainedStatics;
//!
//! #[derive(ConstrainedStatics)]
//! #[statics(gravity = [0.0, 0.0, -9.81])]
//! #[statics(link(base), link(rod, mass = 2.0, com = [0.0, 0.0, 0.5]))]
//! #[statics(joint(q, revolute, parent = base, child = rod, axis = y))]
//! #[statics(frame(anchor, link = base, xyz = [0.0, 0.0, 0.3]),
//!           frame(eye, link = rod, xyz = [0.0, 0.0, 0.2]))]
//! #[statics(spring(balancer, between = [anchor, eye], stiffness = k, rest_length = 0.0))]
//! struct Balanced { k: f64 }
//!
//! let poses: Vec<Vector1<f64>> = (0..=20).map(|i| Vector1::new(-3.0 + 0.3 * i as f64)).collect();
//! let design = balance_linear(
//!     &poses,
//!     |k: &Vector1<f64>, q: &Vector1<f64>| Balanced { k: k[0] }.gravity_torque(q),
//!     &LinearBalanceOptions::default(),
//! )
//! .unwrap();
//! let k = design.theta[0];
//! assert!((k - 2.0 * 9.81 * 0.5 / (0.3 * 0.2)).abs() < 1e-9); // 163.5 N/m
//! assert!(design.rms_after < 1e-12 * design.rms_before);
//! let q = Vector1::new(1.0_f64);
//! let arm = Balanced { k };
//! assert!((arm.weight_torque(&q)[0] + arm.spring_torque(&q)[0]).abs() < 1e-12);
//! ```
//!
//! # 9. Payloads and capacity
//!
//! **The gravity regressor.** The weight torque is linear in the links' inertial parameters
//! `π = (m, m·cx, m·cy, m·cz)` (per link, in its own frame): `g_weight(q) = Y(q) π` and
//! `V_weight = y(q)·π`, generated as `gravity_regressor` and `potential_regressor`, with
//! `inertial_parameters()` the robot's own `π`. Only combinations of `π` affect the torque;
//! the derive finds them at compile time (`BASE_PARAMETERS`, the base regressor
//! `base_regressor` and the map `base_parameter_map()` with `Y π = Y_b (M π)`). The lesson's 2R
//! arm has four, the textbook ones (`m1 l1/2 + m2 l1` first):
//!
//! ```
//! use constrained_statics::nalgebra::{SVector, Vector2};
//! use constrained_statics::ConstrainedStatics;
//!
//! #[derive(ConstrainedStatics)]
//! #[statics(gravity = [0.0, -9.81, 0.0])]
//! #[statics(link(base), link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]),
//!           link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0]))]
//! #[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
//! #[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
//! struct Arm { l1: f64, l2: f64, m1: f64, m2: f64 }
//!
//! let arm = Arm { l1: 1.0, l2: 0.7, m1: 2.0, m2: 1.0 };
//! assert_eq!(Arm::BASE_PARAMETERS, ["upper.mx", "upper.my", "fore.mx", "fore.my"]);
//! let pi: SVector<f64, 12> = arm.inertial_parameters();
//! let base = arm.base_parameter_map() * pi;
//! assert!((base[0] - (2.0 * 0.5 + 1.0 * 1.0)).abs() < 1e-12); // m1 l1/2 + m2 l1
//! let q = Vector2::new(0.4_f64, -1.1);
//! assert!((arm.base_regressor(&q) * base - arm.weight_torque(&q)).norm() < 1e-12);
//! ```
//!
//! **Identification.** [`identify`](crate::identify::identify()) fits the base parameters to
//! torques measured at static poses (weighted least squares, with standard deviations and the
//! condition number, or an error naming a parameter the poses do not excite);
//! [`select_poses`](crate::identify::select_poses) picks well-conditioned poses from
//! candidates; [`identify_payload`](crate::identify::identify_payload) finds an unknown
//! payload's mass and centre of mass at a frame (`tests/regressor.rs` does both on the Panda).
//! The 2R arm's four base parameters from its torques at six poses:
//!
//! ```
//! # use constrained_statics::nalgebra::{SVector, Vector2};
//! # use constrained_statics::ConstrainedStatics;
//! # #[derive(ConstrainedStatics)]
//! # #[statics(gravity = [0.0, -9.81, 0.0])]
//! # #[statics(link(base), link(upper, mass = m1, com = [l1 / 2.0, 0.0, 0.0]),
//! #           link(fore, mass = m2, com = [l2 / 2.0, 0.0, 0.0]))]
//! # #[statics(joint(q1, revolute, parent = base, child = upper, axis = z))]
//! # #[statics(joint(q2, revolute, parent = upper, child = fore, axis = z, xyz = [l1, 0.0, 0.0]))]
//! # struct Arm { l1: f64, l2: f64, m1: f64, m2: f64 }
//! use constrained_statics::identify::{identify, IdentifyOptions};
//!
//! let arm = Arm { l1: 1.0, l2: 0.7, m1: 2.0, m2: 1.0 };
//! // "Measured" torques: the arm's own weight torque at six static poses.
//! let samples: Vec<(Vector2<f64>, Vector2<f64>)> = (0..6)
//!     .map(|i| Vector2::new(0.5 * i as f64, 1.0 - 0.4 * i as f64))
//!     .map(|q| (q, arm.weight_torque(&q)))
//!     .collect();
//! let fit = identify(&samples, |q| arm.base_regressor(q), &IdentifyOptions::default()).unwrap();
//! let pi: SVector<f64, 12> = arm.inertial_parameters();
//! let truth = arm.base_parameter_map() * pi;
//! assert!((fit.parameters - truth).amax() < 1e-12);
//! assert!(fit.condition_number < 10.0);
//! ```
//!
//! **Capacity.** [`capacity`](crate::capacity) compares the torques with the joints' effort
//! limits (`JOINT_LIMITS`): [`effort_margin`](crate::capacity::effort_margin), the heaviest
//! payload or largest force at a frame (closed-form intervals, with the joint that limits
//! them), and 2-D or 3-D slices of the polytope of wrenches the robot can exert.
//! [`map::evaluate`](crate::map::evaluate) evaluates any of them over many configurations, on
//! every core with the `rayon` feature (`examples/panda_capacity.rs` draws the Panda's payload
//! across its workspace):
//!
//! ```
//! use constrained_statics::capacity::{payload_capacity, CapacityOptions};
//! use constrained_statics::nalgebra::{SVector, Vector3};
//! use constrained_statics::{map, ConstrainedStatics};
//!
//! #[derive(ConstrainedStatics)]
//! #[statics(urdf = "tests/robots/panda.urdf")]
//! struct Panda;
//!
//! let tcp = Panda::frame("panda_hand_tcp").unwrap();
//! let gravity = Vector3::new(0.0, 0.0, -9.81);
//! let poses: Vec<SVector<f64, 8>> = (0..100)
//!     .map(|i| SVector::from([0.0, -0.5 + 0.01 * i as f64, 0.0, -2.0, 0.0, 1.6, 0.8, 0.0]))
//!     .collect();
//! let mut payload = vec![0.0; poses.len()];
//! map::evaluate(&poses, &mut payload, |q| {
//!     payload_capacity(&Panda, tcp, q, &gravity, &Vector3::zeros(), &CapacityOptions::default())
//!         .map_or(0.0, |c| c.max)
//! })
//! .unwrap();
//! assert!(payload.iter().all(|&m| m > 3.0)); // more than the rated 3 kg, statically
//! ```
//!
//! # 10. Build settings and `no_std`
//!
//! The derive does its algebra while your crate compiles; build it optimised even in debug
//! builds (profiles of dependencies are ignored, so this goes in your own `Cargo.toml`):
//!
//! ```toml
//! [profile.dev.package.statics-macros]
//! opt-level = 3
//! ```
//!
//! Without the standard library (a microcontroller), turn off the default `std` feature and
//! take the math functions from `libm`:
//!
//! ```toml
//! [dependencies]
//! constrained-statics = { version = "0.1", default-features = false, features = ["libm"] }
//! ```
//!
//! Derived robots and the solvers then build against `core` only; the workspace's
//! `statics-nostd-check` crate is built that way in CI, for `thumbv7em-none-eabihf`.
